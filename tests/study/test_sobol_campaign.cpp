// SPDX-License-Identifier: MIT
// Small sobol campaigns through the `crater` executable and the analytic `command` model
// (tests/study/models): the real store and dispatch path, failed runs, SIGKILL then resume.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <thread>

#include "support.hpp"

using namespace crater::test;
using nlohmann::json;
namespace fs = std::filesystem;
using Catch::Detail::Approx;

namespace {

// V ~ U(300, 3100), W ~ U(1.5, 2.5); outputs q = 1.5 V^1.2 W^0.3 and linear = 3 V + 2 W.
json sobolDesign(std::size_t samples, const json& model_switches = json::object()) {
  json model = {{"c", 1.5}, {"a", 1.2}, {"b", 0.3}};
  model.update(model_switches);
  return {{"kind", "sobol"},
          {"name", "sobol-analytic"},
          {"model", {{"type", "command"}, {"argv", {CRATER_ANALYTIC_MODEL}}}},
          {"base_document", {{"inputs", {{"V", 1000.0}, {"W", 2.0}}}, {"model", model}}},
          {"parameters", {{{"name", "velocity"}, {"label", "V"}, {"pointer", "/inputs/V"},
                           {"distribution", {{"type", "uniform"}, {"min", 300}, {"max", 3100}}}},
                          {{"name", "thickness"}, {"label", "W"}, {"pointer", "/inputs/W"},
                           {"distribution", {{"type", "uniform"}, {"min", 1.5}, {"max", 2.5}}}}}},
          {"samples", samples},
          {"bootstrap", {{"resamples", 200}}},
          {"outputs", {{{"metric", "q"}, {"label", "Q"}}, "linear"}}};
}

const json& indices(const json& report, const std::string& metric, const std::string& parameter) {
  return report.at("base_points").at(0).at("outputs").at(metric).at("parameters").at(parameter);
}

bool waitForRecords(const fs::path& out, int count, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (countRecords(out) >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST_CASE("a sobol campaign through the command model: store, report, tables and plot", "[study][sobol][campaign]") {
  const fs::path dir = scratch("sobol-command");
  const fs::path design = writeDesign(dir, sobolDesign(32));
  REQUIRE(runCrater("study run " + quoted(design.string()) + " --out " + quoted((dir / "out").string()), dir / "run.log") == 0);
  const json report = readJson(dir / "out/report.json");
  CHECK(report["kind"] == "sobol");
  CHECK(report["runs"]["unique"] == 32 * 4 + 5);
  CHECK(report["runs"]["completed"] == 32 * 4 + 5);
  // linear = 3 V + 2 W: S_V = 9 Var V / (9 Var V + 4 Var W), the same for S1 and ST.
  const double var_v = 2800.0 * 2800.0 / 12, var_w = 1.0 / 12;
  const double exact_w = 4 * var_w / (9 * var_v + 4 * var_w);
  CHECK(indices(report, "linear", "velocity")["S1"].get<double>() == Approx(1 - exact_w).margin(0.02));
  CHECK(indices(report, "linear", "velocity")["ST"].get<double>() == Approx(1 - exact_w).margin(0.02));
  CHECK(indices(report, "linear", "thickness")["ST"].get<double>() == Approx(exact_w).margin(1e-6));
  CHECK(indices(report, "linear", "velocity")["S1_interval"][0].get<double>() <= 1 - exact_w);
  CHECK(1 - exact_w <= indices(report, "linear", "velocity")["S1_interval"][1].get<double>());
  // q = 1.5 V^1.2 W^0.3 is dominated by V over these ranges; the local EI at the midpoint is near the exponent.
  CHECK(indices(report, "q", "velocity")["ST"].get<double>() > 0.9);
  CHECK(indices(report, "q", "velocity")["local"]["EI"].get<double>() == Approx(1.2).epsilon(2e-3));
  const std::string log = readText(dir / "run.log");
  CHECK(log.find("[133/133]") != std::string::npos);
  CHECK(log.find("Sobol indices S1, ST (N = 32") != std::string::npos);
  CHECK(log.find("Per output") != std::string::npos);
  if (fs::exists("/usr/bin/python3")) {
    // The campaign draws the report with plot/plot_sobol.py (a failure there would only be a warning).
    INFO(log);
    CHECK(log.find("plot_sobol.py") != std::string::npos);
    CHECK(fs::exists(dir / "out/sobol.png"));
  }
  // A run's folder is the same as for oat: input.json, run.json, params.json, results.json, log.
  const std::string hash = report["base_points"][0]["local_runs"]["base"].get<std::string>();
  CHECK(readJson(dir / "out/runs" / hash / "params.json")["parameters"]["velocity"].get<double>() == 1700);
}

TEST_CASE("failed runs: the sobol indices are null with the reason, or estimated from complete rows on request", "[study][sobol][campaign]") {
  const fs::path dir = scratch("sobol-failures");
  json design = sobolDesign(16, {{"fail_above_V", 2900}});
  REQUIRE(runCrater("study run " + quoted(writeDesign(dir, design).string()) + " --out " + quoted((dir / "null").string()) + " --no-plot",
                    dir / "null.log") == 0);
  const json nulled = readJson(dir / "null/report.json");
  CHECK(nulled["runs"]["failed"].get<int>() > 0);
  const json& output = nulled["base_points"][0]["outputs"]["q"];
  CHECK(output["rows"]["incomplete"].get<int>() > 0);
  CHECK(indices(nulled, "q", "velocity")["S1"].is_null());
  CHECK(output["reasons"]["S1"].get<std::string>().find("rows have a failed or missing run") != std::string::npos);
  CHECK(output["reasons"]["S1"].get<std::string>().find("exited with code 1") != std::string::npos);
  // The midpoint (1700 m/s) runs did not fail: the local indices are there.
  CHECK(indices(nulled, "q", "velocity")["local"]["PC"].is_number());

  design["missing"] = "drop_rows";
  const fs::path dropped_dir = dir / "dropped";
  fs::create_directories(dropped_dir);
  REQUIRE(runCrater("study run " + quoted(writeDesign(dropped_dir, design).string()) + " --out " + quoted((dir / "drop").string()) +
                        " --no-plot",
                    dir / "drop.log") == 0);
  const json dropped = readJson(dir / "drop/report.json");
  const json& kept = dropped["base_points"][0]["outputs"]["q"];
  CHECK(kept["flags"] == json({"dropped_rows"}));
  CHECK(kept["rows"]["used"].get<int>() == 16 - output["rows"]["incomplete"].get<int>());
  CHECK(indices(dropped, "q", "velocity")["S1"].is_number());
}

TEST_CASE("a sobol campaign killed with SIGKILL and resumed gives the uninterrupted report", "[study][sobol][campaign][resume]") {
  const fs::path dir = scratch("sobol-sigkill");
  const fs::path design = writeDesign(dir, sobolDesign(8, {{"sleep_ms", 30}}));
  REQUIRE(runStudy(design, dir / "whole", dir / "whole.log") == 0);
  const pid_t pid = spawnCrater({"study", "run", design.string(), "--out", (dir / "killed").string(), "--no-plot"}, dir / "killed.log");
  REQUIRE(waitForRecords(dir / "killed", 10, 30));
  kill(pid, SIGKILL);
  CHECK(waitExit(pid) == 128 + SIGKILL);
  const int recorded = countRecords(dir / "killed");
  CHECK(recorded < 37);
  REQUIRE(runCrater("study resume " + quoted((dir / "killed").string()) + " --no-plot", dir / "resume.log") == 0);
  CHECK(readText(dir / "resume.log").find(std::to_string(recorded) + " already recorded") != std::string::npos);
  const json whole = readJson(dir / "whole/report.json"), resumed = readJson(dir / "killed/report.json");
  CHECK(resumed["base_points"] == whole["base_points"]);
  CHECK(resumed["design"] == whole["design"]);
  CHECK(resumed["runs"] == whole["runs"]);
}
