// SPDX-License-Identifier: MIT
// After the report: plot/plot_study.py draws it when /usr/bin/python3 is there (warnings only).
// The plot folder is found, in order: $CRATER_PLOT_DIR; plot/ in the first ancestor of the design
// file, of the working directory or of the crater executable that has plot/plot_study.py; the
// source tree crater was built from.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

#include "crater/study/campaign.hpp"

namespace crater::study {
namespace fs = std::filesystem;

namespace {

constexpr const char* kPython = "/usr/bin/python3";
constexpr const char* kScript = "plot_study.py";

// The repository root holding plot/plot_study.py above `start`, or empty.
fs::path repositoryAbove(fs::path start) {
  std::error_code ignored;
  start = fs::absolute(start, ignored);
  for (fs::path dir = start; !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / "plot" / kScript, ignored)) return dir;
    if (dir == dir.parent_path()) break;
  }
  return {};
}

fs::path findRepository(const fs::path& design_file) {
  std::error_code ignored;
  for (const fs::path& start : {design_file.parent_path(), fs::current_path(ignored), fs::read_symlink("/proc/self/exe", ignored).parent_path(),
                                fs::path(__FILE__).parent_path()})
    if (!start.empty())
      if (fs::path root = repositoryAbove(start); !root.empty()) return root;
  return {};
}

}  // namespace

void plotReport(const fs::path& report, const fs::path& design_file, const fs::path& out, std::ostream& messages) {
  if (!fs::exists(kPython)) {
    messages << "crater: note: " << kPython << " not found; no plots (run plot/plot_study.py by hand)\n";
    return;
  }
  fs::path script;
  fs::path root = findRepository(design_file);
  if (const char* dir = std::getenv("CRATER_PLOT_DIR"); dir != nullptr && *dir != '\0') script = fs::path(dir) / kScript;
  else if (!root.empty()) script = root / "plot" / kScript;
  if (script.empty() || !fs::exists(script)) {
    messages << "crater: warning: plot/" << kScript << " not found (set CRATER_PLOT_DIR); no plots\n";
    return;
  }
  std::vector<std::string> args = {kPython, script.string(), report.string()};
  if (!root.empty() && fs::exists(root / "results/reference/paper2012.json"))
    args.insert(args.end(), {"--reference", (root / "results/reference/paper2012.json").string()});
  args.insert(args.end(), {"--out", out.string()});
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(kPython, argv.data());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    messages << "crater: warning: " << script.string() << " failed (exit status " << status << "); the report is unaffected\n";
  else
    messages << "crater: plots written by " << script.string() << " into " << out.string() << "\n";
}

}  // namespace crater::study
