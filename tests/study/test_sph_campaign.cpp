// SPDX-License-Identifier: MIT
// A tiny campaign with the in-process sph model (coarse, 1 us): the whole chain from scene to report.
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace crater::test;
using nlohmann::json;
namespace fs = std::filesystem;

TEST_CASE("an sph campaign runs our solver in-process and reports finite indices", "[study][campaign][sph]") {
  const fs::path dir = scratch("sph");
  const json design = {
      {"kind", "oat"},
      {"name", "tiny-sph"},
      {"model", {{"type", "sph"}}},
      {"base_scene", std::string(CRATER_SOURCE_DIR) + "/designs/scenes/sphere-plate.json"},
      {"set", {{"/resolution/spacing/value", 0.5}, {"/end_time/value", 1}, {"/output/snapshots/value", {1}}}},
      {"parameters", {{{"name", "velocity"}, {"label", "V"}, {"pointer", "/bodies/0/velocity/value/0"}}}},
      {"outputs", {"penetration_mm", "crater_diameter_mm", "longitudinal_diameter_mm"}}};
  writeJson(dir / "design.json", design);
  REQUIRE(runCrater("study run " + quoted((dir / "design.json").string()) + " --out " + quoted((dir / "out").string()) +
                        " --threads 1 --no-plot",
                    dir / "run.log") == 0);
  const json report = readJson(dir / "out/report.json");
  CHECK(report["runs"]["completed"] == 3);
  const json& penetration = report["base_points"][0]["outputs"]["penetration_mm"];
  REQUIRE(penetration["Q0"].is_number());
  CHECK(penetration["Q0"].get<double>() > 0);
  const json& velocity = penetration["parameters"]["velocity"];
  REQUIRE(velocity["EI"].is_number());
  CHECK(std::isfinite(velocity["EI"].get<double>()));
  CHECK(velocity["PC"].get<double>() == Catch::Detail::Approx(100));  // the only parameter takes all the variance
  CHECK(velocity["PL"].get<double>() == Catch::Detail::Approx(0.95 * 3100));
  // The run's record is simulate()'s run.json, sealed by the store.
  const std::string hash = report["base_points"][0]["runs"]["base"].get<std::string>();
  const json record = readJson(dir / "out/runs" / hash / "run.json");
  CHECK(record.contains("seal"));
  CHECK(record["status"] == "completed");
  CHECK(record["metrics"]["penetration_mm"].get<double>() == penetration["Q0"].get<double>());
}
