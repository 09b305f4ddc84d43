// SPDX-License-Identifier: MIT
// The campaign driver: set up the store, dispatch the runs over MPI, write and print the report.
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace crater::study {

struct CampaignOptions {
  std::filesystem::path design_file;  // `run` only
  std::filesystem::path out;          // empty: results/<design name>
  int threads = 0;                    // per rank; 0 = cores on this node / ranks on this node
  bool resume = false;
  bool force = false;                 // run: replace a different design; resume: ignore a changed design file
  bool retry_failed = false;
  bool plot = true;                   // run plot/plot_study.py after the report
};

// Runs or resumes a campaign on every rank of MPI_COMM_WORLD (MPI already initialised).
// Returns the exit code: 0 when the report is written (failed runs are in it, with a warning),
// 2 (bad input, lock held, design mismatch), 1 (engine error), 128 + signal when stopped by
// SIGTERM / SIGINT (resumable).
int runCampaign(const CampaignOptions& options);

// `crater study status DIR`: done / running / failed / pending counts and the failed runs.
int printStatus(const std::filesystem::path& out, std::ostream& stream);

inline constexpr const char* kPython = "/usr/bin/python3";
// The plot script `script` (e.g. "plot_snapshots.py"): $CRATER_PLOT_DIR, else plot/ in the first
// ancestor of `hint`, the working directory or the executable that has it; empty when not found.
std::filesystem::path findPlotScript(const std::string& script, const std::filesystem::path& hint);
// Runs /usr/bin/python3 with `args`; returns its exit status (-1 when it could not be waited for).
int runPython(std::vector<std::string> args);

// Runs plot/plot_study.py on the report when Python is present; warnings only.
void plotReport(const std::filesystem::path& report, const std::filesystem::path& design_file,
                const std::filesystem::path& out, std::ostream& messages);

}  // namespace crater::study
