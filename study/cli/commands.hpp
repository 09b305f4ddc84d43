// SPDX-License-Identifier: MIT
// Each subcommand of `crater` registers itself on the app and sets the action to run after parsing.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace crater::cli {

using Action = std::function<int()>;  // returns the process exit code

void addSimulateCommand(CLI::App& app, Action& action);
void addStudyCommand(CLI::App& app, Action& action);
void addSummaryCommand(CLI::App& app, Action& action);
void addPlotCommand(CLI::App& app, Action& action);

}  // namespace crater::cli
