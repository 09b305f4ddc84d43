// SPDX-License-Identifier: MIT
// `crater study run | status | resume | diff`. MPI is initialised only by run and resume.
#include <mpi.h>

#include <iostream>
#include <memory>

#include "crater/errors.hpp"
#include "crater/study/campaign.hpp"
#include "crater/study/design.hpp"
#include "crater/study/dispatch.hpp"
#include "crater/study/plan.hpp"
#include "crater/study/report.hpp"
#include "study/cli/commands.hpp"

namespace crater::cli {

namespace {

int underMpi(const study::CampaignOptions& options) {
  // A bad design is reported before MPI starts (starting it costs about half a second); the
  // campaign reads and checks the design again under MPI, on rank 0, before touching any folder.
  if (!options.resume) {
    try {
      (void)study::expandDesign(study::loadDesign(options.design_file));
    } catch (const InputError& error) {
      std::cerr << "crater: error: " << error.what() << "\n";
      return kExitInputError;
    }
  }
  int provided = 0;
  // FUNNELED: only the main thread calls MPI (OpenMP threads inside a run never do).
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  study::installStopHandlers();
  int code = 1;
  try {
    code = study::runCampaign(options);
  } catch (const std::exception& error) {
    std::cerr << "crater: error: " << error.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return code;
}

}  // namespace

void addStudyCommand(CLI::App& app, Action& action) {
  CLI::App* study_app = app.add_subcommand("study", "Campaigns of runs: local sensitivity studies (run, status, resume, diff)");
  study_app->require_subcommand(1);

  auto run_options = std::make_shared<study::CampaignOptions>();
  run_options->design_file = "designs/campaigns/quick.json";
  CLI::App* run = study_app->add_subcommand(
      "run", "Run a campaign (under mpirun/srun: a dynamic work queue over all ranks). Exit 0 report written "
             "(failed runs are listed in it); 2 bad input or folder in use; 128+signal when stopped (resumable)");
  run->add_option("design", run_options->design_file, "Campaign design (default designs/campaigns/quick.json)");
  run->add_option("--out", run_options->out, "Campaign folder (default results/<design name>)");
  run->add_option("--threads", run_options->threads, "OpenMP threads per rank (default: cores per node / ranks per node)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--force", run_options->force, "Replace the design of an existing campaign folder that holds another design");
  run->add_flag("--retry-failed", run_options->retry_failed, "Rerun runs recorded as failed");
  run->add_flag("--no-plot", [run_options](std::int64_t) { run_options->plot = false; }, "Do not run plot/plot_study.py");
  run->callback([&action, run_options] { action = [run_options] { return underMpi(*run_options); }; });

  auto resume_options = std::make_shared<study::CampaignOptions>();
  resume_options->resume = true;
  CLI::App* resume = study_app->add_subcommand(
      "resume", "Continue a campaign after a crash, a kill or a wall-clock limit: reruns only runs without a complete record");
  resume->add_option("dir", resume_options->out, "Campaign folder")->required();
  resume->add_option("--threads", resume_options->threads, "OpenMP threads per rank")->check(CLI::NonNegativeNumber);
  resume->add_flag("--retry-failed", resume_options->retry_failed, "Also rerun runs recorded as failed");
  resume->add_flag("--force", resume_options->force, "Continue with the stored design even if the design file changed since");
  resume->add_flag("--no-plot", [resume_options](std::int64_t) { resume_options->plot = false; }, "Do not run plot/plot_study.py");
  resume->callback([&action, resume_options] { action = [resume_options] { return underMpi(*resume_options); }; });

  auto status_dir = std::make_shared<std::string>();
  CLI::App* status = study_app->add_subcommand("status", "Show done / running / failed / pending runs of a campaign");
  status->add_option("dir", *status_dir, "Campaign folder")->required();
  status->callback([&action, status_dir] { action = [status_dir] { return study::printStatus(*status_dir, std::cout); }; });

  struct DiffArguments {
    std::string report, reference;
    study::DiffOptions options;
  };
  auto diff_arguments = std::make_shared<DiffArguments>();
  CLI::App* diff = study_app->add_subcommand(
      "diff", "Compare a report with a reference (e.g. results/reference/paper2012.json). Exit 0 all pass, 1 some fail, "
              "2 unreadable or mismatched inputs");
  diff->add_option("report", diff_arguments->report, "report.json of a campaign")->required();
  diff->add_option("reference", diff_arguments->reference, "Reference in the report schema")->required();
  diff->add_option("--rtol", diff_arguments->options.rtol, "Relative tolerance (default 1e-6)")->check(CLI::NonNegativeNumber);
  diff->add_option("--atol", diff_arguments->options.atol, "Absolute tolerance (default 0)")->check(CLI::NonNegativeNumber);
  diff->callback([&action, diff_arguments] {
    action = [diff_arguments] {
      return study::diffReports(diff_arguments->report, diff_arguments->reference, diff_arguments->options, std::cout);
    };
  });
}

}  // namespace crater::cli
