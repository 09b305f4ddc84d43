// SPDX-License-Identifier: MIT
// run.json step_wall_s (RunOptions::record_step_times, `crater simulate --step-times`), which
// crater_bench's block-minima estimator reads: one entry per step, only when asked.
#include <catch2/catch.hpp>
#include <filesystem>

#include "crater/scene.hpp"
#include "crater/simulate.hpp"

using namespace crater;

TEST_CASE("step wall times: one per step when asked, none otherwise", "[regression]") {
  const Scene scene = loadScene(std::filesystem::path(CRATER_SOURCE_DIR) / "designs/scenes/sphere-plate.json",
                                {parseOverride("/resolution/spacing/value=0.4"), parseOverride("/end_time/value=0.3"),
                                 parseOverride("/output/snapshots/value=[0, 0.3]")});
  RunOptions options;
  options.threads = 1;
  options.progress = false;
  options.write_snapshots = false;
  const auto out = std::filesystem::temp_directory_path() / "crater-regression-step-times";
  const RunResult plain = simulate(scene, out, options);
  REQUIRE(plain.ok);
  CHECK_FALSE(plain.record.contains("step_wall_s"));

  options.record_step_times = true;
  const RunResult timed = simulate(scene, out, options);
  REQUIRE(timed.ok);
  const auto steps = timed.record["step_wall_s"].get<std::vector<double>>();
  REQUIRE(static_cast<long>(steps.size()) == timed.record["steps"].get<long>());
  double sum = 0;
  for (const double seconds : steps) {
    CHECK(seconds > 0);
    sum += seconds;
  }
  const double setup = timed.record["setup_wall_s"].get<double>();
  CHECK(setup > 0);
  CHECK(setup + sum <= timed.record["wall_time_s"].get<double>());
  // Recording the times changes nothing else.
  CHECK(timed.record["metrics"] == plain.record["metrics"]);
  CHECK(timed.record["diagnostics"]["energy_error_rel"] == plain.record["diagnostics"]["energy_error_rel"]);
}
