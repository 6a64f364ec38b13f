// mannequin demo [--out DIR]: the whole pipeline on the built-in fixtures, as one batch job
// (the workflow is workflows/demo.h), then a short summary with the paths of what it made.
#include "workflows/demo.h"

#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "app/heap_reserve.h"
#include "app/option_flags.h"
#include "io/render/draw_plugin.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {
namespace {

// Each step's fork grows its heap once by ~64 MB of address space advised as huge pages
// (app/heap_reserve.h), so its arrays fault a 2 MB page at a time: the demo's steps fault 4-25 MB
// each, 14,000 small-page faults in all (~7 us each in the VM). Any size works: a step that
// needs more extends the heap past it in small pages as before; untouched address space costs
// nothing.
constexpr std::uintmax_t kStepHeapReserve = std::uintmax_t{24} << 20;

// Each step's outcome, the fit's RMS, and where the demo's files are.
void PrintDemo(const DemoResult& r) {
  const JobOutcome& job = r.summary.jobs.at(0);
  const BatchJobOutputs& made = r.job.outputs;  // the planner's names for them
  std::cout << "mannequin demo: " << JobStatusName(job.status)
            << (job.skipped ? " (unchanged since the last run)" : "") << "\n";
  for (const StepOutcome& s : job.steps) {
    std::cout << "  " << s.name << ": "
              << (s.exit_code == 0 ? "ok" : "exit " + std::to_string(s.exit_code)) << " ("
              << s.time_s << " s)" << (s.message.empty() ? "" : " - " + s.message) << "\n";
  }
  if (job.rms) std::cout << "  alignment RMS: " << *job.rms * 1000.0 << " mm\n";
  std::string reports;
  for (const std::string& report : made.reports) {
    reports += (reports.empty() ? "" : ", ") + report;
  }
  std::cout << "outputs in " << job.folder << "/\n"
            << "  calibrated model  " << made.model << "\n"
            << "  control points    " << made.motion << "\n"
            << "  aligned mannequin " << made.aligned << "/\n"
            << "  patches           " << made.patches << "/\n"
            << "  animation (.glb)  " << r.animation_glb << "\n"
            << "  contact sheet     " << made.preview << "\n"
            << "  residual chart    " << made.residual_chart << "\n"
            << "  logs              " << JobLogFolder(r.job) << "/\n"
            << "report: " << r.report_markdown << ", " << r.report_json << "; per step: " << reports
            << "\n";
}

}  // namespace

void AddDemoCommand(CLI::App& root, const std::string& name, int& exit_code) {
  const auto [cmd, options] = AddCommand<DemoRequest>(
      root, name,
      "The full pipeline on the built-in fixtures: calibrate -> fk -> align -> patches -> "
      "animate (.glb) -> contact sheet, with a report");
  options->fixtures = std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures";
  cmd->add_option("--out", options->out, "Output folder")->capture_default_str();
  cmd->add_option("--fixtures", options->fixtures, "The project's fixtures folder")
      ->capture_default_str()
      ->check(ExistingDirectoryCheck());
  AddOptionFlag(cmd, ForceFields<DemoRequest>(), "force", *options, {" (every step)"});
  OnRun(cmd, options, exit_code, [](DemoRequest& request) {
    request.executable = std::filesystem::read_symlink("/proc/self/exe").string();
    request.tool_version = MANNEQUIN_VERSION;
    // Each step is the CLI in a fork of this process: loaded, relocated and set up once.
    request.run_in_fork = [executable = request.executable](const std::vector<std::string>& args) {
      std::vector<std::string> storage{executable};
      storage.insert(storage.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (std::string& a : storage) argv.push_back(a.data());
      argv.push_back(nullptr);
      ReserveHeapForInput(kStepHeapReserve);
      return RunCommandLine(static_cast<int>(storage.size()), argv.data());
    };
    // The render step's drawing plugin (OpenCV), loaded while calibrate runs on one core.
    request.warm_up = [] { LoadDrawPlugin(); };
    const DemoResult result = RunDemo(request, StderrLog());
    PrintDemo(result);
    return result.exit_code;
  });
}

}  // namespace mannequin::app
