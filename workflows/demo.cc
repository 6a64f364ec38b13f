#include "workflows/demo.h"

#include <filesystem>

#include "io/atomic_file.h"
#include "workflows/batch.h"

namespace mannequin {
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

BatchManifest DemoManifest(const std::string& fixtures, const std::string& output) {
  const fs::path root(fixtures);
  BatchManifest m;
  m.path = "(built-in demo)";
  m.output = output;
  m.steps = {"calibrate", "control-points", "align", "patches", "animate", "render"};
  BatchSubject subject;
  subject.name = "fixture";
  subject.mannequin = (root / "mannequin").string();
  subject.model = (root / "dh" / "full_body.yaml").string();
  subject.stature = 1.75;
  m.subjects.push_back(subject);
  BatchMotion walk;
  walk.name = "walk";
  walk.kind = MotionKind::kAngles;
  walk.path = (root / "dh" / "walking.angles").string();
  m.motions.push_back(walk);
  // The fixture is exact, so a centimetre is a generous gate that still catches a broken fit.
  m.gates.max_rms = 0.01;
  m.animate_format = "gltf";
  return m;
}

DemoResult RunDemo(const DemoRequest& request, const WorkflowLog&) {
  const BatchManifest manifest = DemoManifest(request.fixtures, request.out);
  const std::vector<BatchJob> jobs = PlanBatch(manifest);
  BatchRunOptions run;
  run.executable = request.executable;
  run.tool_version = request.tool_version;
  run.force = request.force;
  run.parallel_steps = request.parallel_steps;
  run.run_in_fork = request.run_in_fork;
  run.warm_up = request.warm_up;
  DemoResult result;
  result.summary.tool_version = request.tool_version;
  result.summary.manifest = manifest.path;
  result.summary.jobs = RunJobs(jobs, run);
  const fs::path out(request.out);
  result.report_json = (out / "report.json").string();
  result.report_markdown = (out / "report.md").string();
  WriteStringAtomically(result.report_json, SummaryJson(result.summary));
  WriteStringAtomically(result.report_markdown, SummaryMarkdown(result.summary));
  result.job = jobs.at(0);
  result.animation_glb = FirstWithExtension(result.job.outputs.animation, ".glb");
  result.exit_code = BatchExitCode(result.summary.jobs);
  return result;
}

std::vector<WorkflowOutput> DemoOutputs(const DemoRequest& request) {
  const fs::path out(request.out);
  const BatchJobOutputs made = PlanBatch(DemoManifest(request.fixtures, request.out)).at(0).outputs;
  return NonEmptyOutputs({{"report", (out / "report.json").string()},
                          {"markdown", (out / "report.md").string()},
                          {"model", made.model},
                          {"data", made.motion},
                          {"mannequin", made.aligned},
                          {"patches", made.patches},
                          {"animation", made.animation},
                          {"contact sheet", made.preview},
                          {"residual chart", made.residual_chart}});
}

}  // namespace mannequin
