// SPDX-License-Identifier: MIT
// The `command` model: params.json in, run the design's argv in the run's folder, results.json out.
// A non-zero exit, a signal, a time-out, or a missing or malformed results.json is a failed run.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "crater/atomic_file.hpp"
#include "crater/study/design.hpp"
#include "crater/study/model.hpp"
#include "crater/study/plan.hpp"

namespace crater::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

// Stops a child: SIGTERM, a grace period, then SIGKILL; returns its wait status.
int terminateChild(pid_t pid) {
  kill(pid, SIGTERM);
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  while (Clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return status;
}

class CommandModel final : public Model {
 public:
  CommandModel(std::vector<std::string> argv, bool base_is_scene) : argv_(std::move(argv)), base_is_scene_(base_is_scene) {}

  RunOutcome run(const PlannedRun& planned, const fs::path& dir, const ModelContext& context) const override {
    json params = {{"parameters", planned.parameters}, {"factors", planned.factors}, {"hash", planned.hash}};
    params[base_is_scene_ ? "scene" : "document"] = planned.document;
    writeFileAtomic(dir / "params.json", params.dump(2) + "\n");
    std::error_code ignored;
    fs::remove(dir / "results.json", ignored);  // never read a previous attempt's answer

    std::vector<char*> c_argv;
    for (const std::string& arg : argv_) c_argv.push_back(const_cast<char*>(arg.c_str()));
    c_argv.push_back(nullptr);
    const std::string dir_text = dir.string();
    const std::string log_text = (dir / "log").string();
    const pid_t parent = getpid();

    const auto start = Clock::now();
    const pid_t pid = fork();
    if (pid < 0) return failed("fork failed: " + std::string(std::strerror(errno)));
    if (pid == 0) {
      // Child: die with the campaign (a SIGKILLed campaign must not leave models writing behind it).
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(126);
      setpgid(0, 0);  // a terminal's Ctrl-C reaches the campaign, which then stops the model itself
      if (chdir(dir_text.c_str()) != 0) _exit(126);
      const int log_fd = open(log_text.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      const int null_fd = open("/dev/null", O_RDONLY);
      if (log_fd >= 0) {
        dup2(log_fd, STDOUT_FILENO);
        dup2(log_fd, STDERR_FILENO);
      }
      if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
      execvp(c_argv[0], c_argv.data());
      const char* message = "crater: cannot execute the model program\n";
      [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, message, std::strlen(message));
      _exit(127);
    }

    int status = 0;
    while (true) {
      const pid_t done = waitpid(pid, &status, WNOHANG);
      if (done == pid) break;
      if (done < 0 && errno != EINTR) return failed("waitpid failed: " + std::string(std::strerror(errno)));
      if (context.stop != nullptr && context.stop->load()) {
        terminateChild(pid);
        RunOutcome outcome;
        outcome.status = RunStatus::interrupted;
        return outcome;
      }
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      if (context.time_limit_s > 0 && elapsed > context.time_limit_s) {
        terminateChild(pid);
        return failed("time limit of " + std::to_string(context.time_limit_s) + " s exceeded");
      }
      if (context.poll) context.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();

    if (WIFSIGNALED(status)) {
      // mpirun, Slurm and a terminal signal the whole job: a model stopped with us is interrupted, not failed.
      const int signal_number = WTERMSIG(status);
      if (context.stop != nullptr && (signal_number == SIGTERM || signal_number == SIGINT || signal_number == SIGHUP)) {
        const auto deadline = Clock::now() + std::chrono::milliseconds(500);
        while (!context.stop->load() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (context.stop->load()) {
          RunOutcome outcome;
          outcome.status = RunStatus::interrupted;
          return outcome;
        }
      }
      return failed("model killed by signal " + std::to_string(signal_number), wall);
    }
    if (context.stop != nullptr && context.stop->load() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
      RunOutcome outcome;  // a model that gave up because the campaign is stopping
      outcome.status = RunStatus::interrupted;
      return outcome;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
      const int code = WEXITSTATUS(status);
      return failed("model exited with code " + std::to_string(code) +
                        (code == 127 ? " (program not found or not executable: " + argv_[0] + ")" : "") + "; see log",
                    wall, code);
    }
    std::ifstream in(dir / "results.json");
    if (!in) return failed("model wrote no results.json", wall);
    std::ostringstream text;
    text << in.rdbuf();
    const json results = json::parse(text.str(), nullptr, false);
    if (results.is_discarded()) return failed("results.json is not valid JSON", wall);
    if (!results.is_object() || !results.contains("metrics") || !results["metrics"].is_object())
      return failed("results.json has no \"metrics\" object", wall);

    RunOutcome outcome;
    outcome.status = RunStatus::completed;
    outcome.record = {{"status", "completed"}, {"metrics", results["metrics"]}, {"failure", nullptr},
                      {"model", "command"}, {"exit_code", 0}, {"wall_time_s", wall}};
    return outcome;
  }

 private:
  static RunOutcome failed(const std::string& reason, double wall = 0, int exit_code = -1) {
    RunOutcome outcome;
    outcome.status = RunStatus::failed;
    outcome.failure = reason;
    outcome.record = {{"status", "failed"}, {"failure", reason}, {"metrics", json::object()},
                      {"model", "command"}, {"exit_code", exit_code}, {"wall_time_s", wall}};
    return outcome;
  }

  std::vector<std::string> argv_;
  bool base_is_scene_;
};

}  // namespace

std::unique_ptr<Model> makeCommandModel(const Design& design) {
  return std::make_unique<CommandModel>(design.model.argv, design.base_is_scene);
}

}  // namespace crater::study
