// SPDX-License-Identifier: MIT
// The same campaign under mpiexec -np 2 and on one rank: identical reports, and both ranks compute.
#include <catch2/catch.hpp>

#include "../study/support.hpp"

using namespace crater::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
const std::string kLauncher = std::string(CRATER_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2";
}

TEST_CASE("an analytic campaign on 2 ranks gives the report of 1 rank", "[mpi]") {
  const fs::path dir = scratch("mpi-analytic");
  writeJson(dir / "design.json", analyticDesign({300.0, 1000.0, 2000.0, 3100.0}, 1.2, 0.3, {{"sleep_ms", 30}}));
  const std::string design = quoted((dir / "design.json").string());
  REQUIRE(runCrater("study run " + design + " --out " + quoted((dir / "np2").string()) + " --no-plot", dir / "np2.log", kLauncher) == 0);
  REQUIRE(runCrater("study run " + design + " --out " + quoted((dir / "np1").string()) + " --no-plot", dir / "np1.log") == 0);
  const json two = readJson(dir / "np2/report.json"), one = readJson(dir / "np1/report.json");
  CHECK(two["provenance"]["ranks"] == 2);
  CHECK(one["provenance"]["ranks"] == 1);
  CHECK(two["base_points"] == one["base_points"]);
  const std::string log = readText(dir / "np2.log");
  CHECK(log.find("on rank 0") != std::string::npos);
  CHECK(log.find("on rank 1") != std::string::npos);  // the dynamic queue gives work to every rank
  CHECK(log.find("[20/20]") != std::string::npos);
}

TEST_CASE("an sph campaign on 2 ranks gives the report of 1 rank", "[mpi]") {
  const fs::path dir = scratch("mpi-sph");
  const json design = {
      {"kind", "oat"},
      {"name", "tiny-sph"},
      {"model", {{"type", "sph"}}},
      {"base_scene", std::string(CRATER_SOURCE_DIR) + "/designs/scenes/sphere-plate.json"},
      {"set", {{"/resolution/spacing/value", 0.5}, {"/end_time/value", 1}, {"/output/snapshots/value", {1}}}},
      {"factors", {{{"name", "material"}, {"pointers", {"/bodies/0/material", "/bodies/1/material"}}, {"levels", {"aluminium", "lead"}}}}},
      {"parameters", {{{"name", "velocity"}, {"label", "V"}, {"pointer", "/bodies/0/velocity/value/0"}},
                      {{"name", "thickness"}, {"label", "W"}, {"pointer", "/bodies/1/shape/max/value/0"}}}},
      {"outputs", {"penetration_mm", "crater_diameter_mm"}}};
  writeJson(dir / "design.json", design);
  const std::string file = quoted((dir / "design.json").string());
  REQUIRE(runCrater("study run " + file + " --out " + quoted((dir / "np2").string()) + " --no-plot", dir / "np2.log", kLauncher) == 0);
  REQUIRE(runCrater("study run " + file + " --out " + quoted((dir / "np1").string()) + " --no-plot --threads 2", dir / "np1.log") == 0);
  CHECK(readJson(dir / "np2/report.json")["base_points"] == readJson(dir / "np1/report.json")["base_points"]);
}
