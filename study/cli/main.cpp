// SPDX-License-Identifier: MIT
// crater: parse the command line, run the chosen subcommand, map failures to exit codes.
#include <exception>
#include <filesystem>
#include <iostream>

#include "crater/errors.hpp"
#include "crater/version.hpp"
#include "study/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"crater: 2-D SPH impact of a disc on a thin plate, and sensitivity studies over it"};
  app.set_version_flag("--version", std::string("crater ") + crater::kVersion + " (" + crater::kRevision + ")");
  app.require_subcommand(1);
  crater::cli::Action action;
  crater::cli::addSimulateCommand(app, action);
  crater::cli::addStudyCommand(app, action);
  crater::cli::addSummaryCommand(app, action);
  crater::cli::addPlotCommand(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : crater::kExitInputError;
  }
  try {
    return action ? action() : 0;
  } catch (const crater::InputError& e) {
    std::cerr << "crater: error: " << e.what() << "\n";
    return crater::kExitInputError;
  } catch (const crater::OutputError& e) {  // full disk, unwritable folder: what was written stays
    std::cerr << "crater: error: " << e.what() << "\n";
    return crater::kExitOutputError;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "crater: error: " << e.what() << "\n";
    return crater::kExitOutputError;
  } catch (const std::exception& e) {
    std::cerr << "crater: error: " << e.what() << "\n";
    return 1;
  }
}
