// SPDX-License-Identifier: MIT
// `crater plot RUN_DIR [options]`: pictures of a run's snapshots, drawn by plot/plot_snapshots.py
// (Debian's /usr/bin/python3 with matplotlib and h5py); every option is passed on to the script.
#include <filesystem>
#include <iostream>

#include "crater/errors.hpp"
#include "crater/study/campaign.hpp"
#include "study/cli/commands.hpp"

namespace crater::cli {

void addPlotCommand(CLI::App& app, Action& action) {
  auto run_dir = std::make_shared<std::string>();
  auto* command = app.add_subcommand(
      "plot", "Draw PNGs of a run's snapshots (plot/plot_snapshots.py; options such as --field pressure, "
              "--sheet, --upper-half, --time 2 4, --ylim -15 15 are passed on; see plot/plot_snapshots.py --help)");
  command->add_option("run_dir", *run_dir, "Run folder holding snapshots.h5")->required();
  command->allow_extras();
  command->callback([command, run_dir, &action] {
    const std::vector<std::string> extras = command->remaining();
    action = [run_dir, extras] {
      if (!std::filesystem::exists(std::filesystem::path(*run_dir) / "snapshots.h5"))
        throw InputError(*run_dir, "", "no snapshots.h5 in this folder");
      if (!std::filesystem::exists(study::kPython))
        throw std::runtime_error(std::string(study::kPython) + " not found: apt-get install python3-matplotlib python3-h5py");
      const auto script = study::findPlotScript("plot_snapshots.py", std::filesystem::absolute(*run_dir) / "x");
      if (script.empty() || !std::filesystem::exists(script))
        throw std::runtime_error("plot/plot_snapshots.py not found (set CRATER_PLOT_DIR to the repository's plot folder)");
      std::vector<std::string> args{script.string(), *run_dir};
      args.insert(args.end(), extras.begin(), extras.end());
      return study::runPython(args);
    };
  });
}

}  // namespace crater::cli
