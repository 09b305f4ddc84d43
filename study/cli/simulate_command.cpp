// SPDX-License-Identifier: MIT
// `crater simulate SCENE [--set POINTER=VALUE]... --out DIR [--threads N]`
#include <iostream>

#include "crater/errors.hpp"
#include "crater/scene.hpp"
#include "crater/simulate.hpp"
#include "study/cli/commands.hpp"

namespace crater::cli {

void addSimulateCommand(CLI::App& app, Action& action) {
  struct Options {
    std::string scene;
    std::vector<std::string> overrides;
    std::string out;
    int threads = 0;
    bool quiet = false;
    bool no_snapshots = false;
    double wall_limit = 0;
    bool step_times = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("simulate", "Run one SPH impact simulation of a scene");
  command->add_option("scene", options->scene, "Scene file (JSON, units on every number)")->required();
  command->add_option("--set", options->overrides,
                      "Override a value by JSON pointer before validation, e.g. /bodies/0/velocity/value/0=1000 "
                      "or /bodies/0/material=lead (repeatable)")
      ->allow_extra_args(false);
  command->add_option("--out", options->out, "Output folder for run.json, snapshots.h5, snapshots.xdmf")->required();
  command->add_option("--threads", options->threads, "OpenMP threads for this run (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--quiet", options->quiet, "No progress line on stderr");
  command->add_flag("--no-snapshots", options->no_snapshots, "Write run.json only");
  command->add_option("--wall-time-limit", options->wall_limit, "Fail the run after this many seconds (0: none)");
  command->add_flag("--step-times", options->step_times,
                    "Also write each step's wall time to run.json (step_wall_s, setup_wall_s), as crater_bench does");
  command->callback([options, &action] {
    action = [options] {
      std::vector<Override> overrides;
      for (const auto& text : options->overrides) overrides.push_back(parseOverride(text));
      const Scene scene = loadScene(options->scene, overrides);  // exit 2 on bad input, before any output
      RunOptions run;
      run.threads = options->threads;
      run.progress = !options->quiet;
      run.write_snapshots = !options->no_snapshots;
      run.wall_time_limit_s = options->wall_limit;
      run.record_step_times = options->step_times;
      const RunResult result = simulate(scene, options->out, run);
      const auto& m = result.record["metrics"];
      const auto show = [](const nlohmann::json& v) { return v.is_null() ? std::string("n/a") : std::to_string(v.get<double>()); };
      std::cout << "scene " << scene.name << " (" << result.record["particles"]["total"] << " particles, "
                << result.record["steps"] << " steps, " << result.record["wall_time_s"].get<double>() << " s wall)\n"
                << "  crater diameter        " << show(m["crater_diameter_mm"]) << " mm\n"
                << "  longitudinal diameter  " << show(m["longitudinal_diameter_mm"]) << " mm\n"
                << "  penetration            " << show(m["penetration_mm"]) << " mm\n"
                << "  energy error (rel)     " << result.record["diagnostics"]["energy_error_rel"] << "\n"
                << "  momentum error (rel)   " << result.record["diagnostics"]["momentum_error_rel"] << "\n"
                << "  wrote " << options->out << "/run.json\n";
      if (!result.ok) {
        std::cerr << "crater: error: " << result.failure << " (last state kept in " << options->out << ")\n";
        return result.exit_code != 0 ? result.exit_code : 1;
      }
      return 0;
    };
  });
}

}  // namespace crater::cli
