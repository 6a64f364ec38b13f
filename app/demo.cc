// mannequin demo [--out DIR]: the whole pipeline on the built-in fixtures, as one batch job
// (batch/demo.h), then a short summary with the paths of what it made.
#include "batch/demo.h"

#include <filesystem>
#include <iostream>
#include <thread>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "batch/plan.h"
#include "batch/runner.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/batch/summary_file.h"

namespace mannequin::app {
namespace {

namespace fs = std::filesystem;

// The first file under `folder` with extension `ext`, or "" (the animate step names its files).
std::string FirstWithExtension(const fs::path& folder, const std::string& ext) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return "";
  for (const auto& entry : fs::recursive_directory_iterator(folder, ec)) {
    if (entry.path().extension() == ext) return entry.path().string();
  }
  return "";
}

}  // namespace

void AddDemoCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string out = "out/demo";
    std::string fixtures = std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures";
    bool force = false;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, "demo",
      "The full pipeline on the built-in fixtures: calibrate -> fk -> align -> patches -> "
      "animate (.glb) -> contact sheet, with a report");
  cmd->add_option("--out", options->out, "Output folder")->capture_default_str();
  cmd->add_option("--fixtures", options->fixtures, "The project's fixtures folder")
      ->capture_default_str()
      ->check(ExistingDirectoryCheck());
  cmd->add_flag("--force", options->force, "Rerun every step even when its inputs are unchanged");
  OnRun(cmd, options, exit_code, [](Options& o) {
    const BatchManifest manifest = DemoManifest(o.fixtures, o.out);
    const std::vector<BatchJob> jobs = PlanBatch(manifest);
    BatchRunOptions run;
    run.executable = fs::read_symlink("/proc/self/exe").string();
    run.tool_version = MANNEQUIN_VERSION;
    run.force = o.force;
    UseJobRecords(run);
    BatchSummary summary;
    summary.tool_version = MANNEQUIN_VERSION;
    summary.manifest = manifest.path;
    summary.jobs = RunBatch(jobs, run);
    for (auto& j : summary.jobs) ReadAlignMetrics(j);
    const fs::path out(o.out);
    WriteStringAtomically((out / "report.json").string(), SummaryJson(summary));
    WriteStringAtomically((out / "report.md").string(), SummaryMarkdown(summary));

    const JobOutcome& job = summary.jobs.at(0);
    const BatchJobOutputs& made = jobs.at(0).outputs;  // the planner's names for them
    std::cout << "mannequin demo: " << JobStatusName(job.status)
              << (job.skipped ? " (unchanged since the last run)" : "") << "\n";
    for (const StepOutcome& s : job.steps) {
      std::cout << "  " << s.name << ": "
                << (s.exit_code == 0 ? "ok" : "exit " + std::to_string(s.exit_code)) << " ("
                << s.time_s << " s)" << (s.message.empty() ? "" : " - " + s.message) << "\n";
    }
    if (job.rms) std::cout << "  alignment RMS: " << *job.rms * 1000.0 << " mm\n";
    std::string reports;
    for (const std::string& r : made.reports) reports += (reports.empty() ? "" : ", ") + r;
    std::cout << "outputs in " << job.folder << "/\n"
              << "  calibrated model  " << made.model << "\n"
              << "  control points    " << made.motion << "\n"
              << "  aligned mannequin " << made.aligned << "/\n"
              << "  patches           " << made.patches << "/\n"
              << "  animation (.glb)  " << FirstWithExtension(made.animation, ".glb") << "\n"
              << "  contact sheet     " << made.preview << "\n"
              << "  residual chart    " << made.residual_chart << "\n"
              << "  logs              " << JobLogFolder(jobs.at(0)) << "/\n"
              << "report: " << (out / "report.md").string() << ", "
              << (out / "report.json").string() << "; per step: " << reports << "\n";
    return BatchExitCode(summary.jobs);
  });
}

}  // namespace mannequin::app
