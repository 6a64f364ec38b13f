// The CLI (through the workflows' declared outputs) and batch name a command's files the same
// way: a render step the planner builds writes the residual chart where the planner expects
// it, segment and patches steps their folders and reports, animate declares the .glb where
// animate writes it, and the demo names its job's files as the planner does.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "batch/plan.h"
#include "workflows/animate.h"
#include "workflows/demo.h"
#include "workflows/patches.h"
#include "workflows/render.h"
#include "workflows/retarget.h"
#include "workflows/segment.h"

namespace mannequin {
namespace {

std::string OutputOf(const std::vector<WorkflowOutput>& outputs, const std::string& role) {
  const auto it = std::find_if(outputs.begin(), outputs.end(),
                               [&](const WorkflowOutput& o) { return o.role == role; });
  return it == outputs.end() ? "" : it->path;
}

// The value after `flag` in a step's arguments.
std::string ArgAfter(const BatchStep& step, const std::string& flag) {
  const auto it = std::find(step.args.begin(), step.args.end(), flag);
  return it == step.args.end() || it + 1 == step.args.end() ? "" : *(it + 1);
}

TEST(WorkflowOutputs, RenderNamesTheResidualChartWhereTheBatchPlannerExpectsIt) {
  BatchManifest m;
  m.path = "manifest.yaml";
  m.output = "/tmp/out";
  m.steps = {"align", "render"};
  m.subjects = {BatchSubject{}};
  m.subjects[0].name = "fixture";
  m.subjects[0].mannequin = "/data/mannequin";
  m.motions = {BatchMotion{"still", MotionKind::kData, "/data/still.dat", "", {}}};
  const std::vector<BatchJob> jobs = PlanBatch(m);
  ASSERT_EQ(jobs.size(), 1u);
  const BatchJob& job = jobs[0];
  const auto render = std::find_if(job.steps.begin(), job.steps.end(),
                                   [](const BatchStep& s) { return s.name == "render"; });
  ASSERT_NE(render, job.steps.end());
  RenderRequest request;
  request.mannequin = ArgAfter(*render, "--mannequin");
  request.data = ArgAfter(*render, "--data");
  request.out = ArgAfter(*render, "--out");
  request.residuals = ArgAfter(*render, "--residuals");
  request.sheet = 6;
  const std::vector<WorkflowOutput> outputs = RenderOutputs(request);
  EXPECT_EQ(OutputOf(outputs, "contact sheet"), job.outputs.preview);
  EXPECT_EQ(OutputOf(outputs, "residual chart"), job.outputs.residual_chart);
  EXPECT_FALSE(job.outputs.residual_chart.empty());
}

TEST(WorkflowOutputs, ChartsAloneGoToOutAndBesideAMannequinGetASuffix) {
  RenderRequest alone;
  alone.residuals = "align.json";
  alone.out = "dir/chart.png";
  EXPECT_EQ(OutputOf(RenderOutputs(alone), "residual chart"), "dir/chart.png");
  RenderRequest both = alone;
  both.torques = "t.json";
  EXPECT_EQ(OutputOf(RenderOutputs(both), "torque chart"), "dir/chart_torques.png");
  both.mannequin = "mannequin";
  EXPECT_EQ(OutputOf(RenderOutputs(both), "residual chart"), "dir/chart_residuals.png");
}

TEST(WorkflowOutputs, AnimateDeclaresTheGlbItWrites) {
  AnimateRequest request;
  request.out = "out/animation";
  EXPECT_EQ(OutputOf(AnimateOutputs(request), "animation"), "out/animation/mannequin.glb");
  request.out = "out/walk.glb";
  EXPECT_EQ(OutputOf(AnimateOutputs(request), "animation"), "out/walk.glb");
  request.format = AnimationFormat::kObj;
  request.out = "out/frames";
  request.velocities = true;
  EXPECT_EQ(OutputOf(AnimateOutputs(request), "animation"), "out/frames");
  EXPECT_EQ(OutputOf(AnimateOutputs(request), "node rates"), "out/frames");
}

TEST(WorkflowOutputs, DemoDeclaresItsReportsAndThePlannersNamesOfTheJobsFiles) {
  DemoRequest request;
  request.out = "/tmp/demo";
  request.fixtures = "/src/fixtures";
  const BatchJob job = PlanBatch(DemoManifest(request.fixtures, request.out)).at(0);
  const std::vector<WorkflowOutput> outputs = DemoOutputs(request);
  EXPECT_EQ(OutputOf(outputs, "report"), "/tmp/demo/report.json");
  EXPECT_EQ(OutputOf(outputs, "markdown"), "/tmp/demo/report.md");
  EXPECT_EQ(OutputOf(outputs, "mannequin"), job.outputs.aligned);
  EXPECT_EQ(OutputOf(outputs, "contact sheet"), job.outputs.preview);
  EXPECT_FALSE(job.outputs.residual_chart.empty());
  EXPECT_EQ(OutputOf(outputs, "residual chart"), job.outputs.residual_chart);
}

// The step of `job` named `name` (a test failure when there is none).
const BatchStep& StepNamed(const BatchJob& job, const std::string& name) {
  const auto it = std::find_if(job.steps.begin(), job.steps.end(),
                               [&](const BatchStep& s) { return s.name == name; });
  EXPECT_NE(it, job.steps.end()) << name;
  return *it;
}

TEST(WorkflowOutputs, SegmentAndPatchesStepsWriteWhereTheBatchPlannerExpects) {
  BatchManifest m;
  m.path = "manifest.yaml";
  m.output = "/tmp/out";
  m.steps = {"segment", "patches", "animate"};
  BatchSubject subject;
  subject.name = "scan";
  subject.mesh = "/data/body.obj";
  subject.landmarks = "/data/body.yaml";
  m.subjects = {subject};
  m.motions = {BatchMotion{"walk", MotionKind::kData, "/data/walk.dat", "", {}}};
  const BatchJob job = PlanBatch(m).at(0);
  const BatchStep& cut = StepNamed(job, "segment");
  SegmentRequest segment;
  segment.out = ArgAfter(cut, "--out");
  segment.report = ArgAfter(cut, "--report");
  EXPECT_EQ(OutputOf(SegmentOutputs(segment), "mannequin"), job.outputs.mannequin);
  EXPECT_EQ(OutputOf(SegmentOutputs(segment), "report"), job.outputs.reports.at(0));
  const BatchStep& fit = StepNamed(job, "patches");
  PatchesRequest patches;
  patches.out = ArgAfter(fit, "--out");
  patches.report = ArgAfter(fit, "--report");
  EXPECT_EQ(OutputOf(PatchesOutputs(patches), "patches"), job.outputs.patches);
  EXPECT_FALSE(job.outputs.patches.empty());
}

// A mocap motion's retarget step: the data, aligned mannequin and report the later steps read
// are the ones the workflow declares (batch/cli_outputs.h names them for both).
TEST(WorkflowOutputs, RetargetStepWritesWhereTheBatchPlannerExpects) {
  BatchManifest m;
  m.path = "manifest.yaml";
  m.output = "/tmp/out";
  m.steps = {"retarget", "animate"};
  BatchSubject subject;
  subject.name = "body";
  subject.mannequin = "/data/body";
  m.subjects = {subject};
  m.motions = {BatchMotion{"walk", MotionKind::kMocap, "/data/walk.bvh", "cmu", {}}};
  const BatchJob job = PlanBatch(m).at(0);
  RetargetRequest retarget;
  retarget.mocap = ArgAfter(StepNamed(job, "retarget"), "--mocap");
  retarget.out = ArgAfter(StepNamed(job, "retarget"), "--out");
  const auto outputs = RetargetOutputs(retarget);
  EXPECT_EQ(OutputOf(outputs, "data"), job.outputs.motion);
  EXPECT_EQ(OutputOf(outputs, "mannequin"), job.outputs.aligned);
  EXPECT_EQ(OutputOf(outputs, "report"), job.outputs.reports.at(0));
  EXPECT_EQ(ArgAfter(StepNamed(job, "animate"), "--mannequin"), job.outputs.aligned);
}

}  // namespace
}  // namespace mannequin
