#include "batch/plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "batch/runner.h"
#include "core/error.h"

namespace mannequin {
namespace {

BatchManifest ThreeByTwo() {
  BatchManifest m;
  m.path = "manifest.yaml";
  m.output = "/tmp/out";
  m.steps = {"calibrate", "control-points", "align", "animate"};
  for (const char* name : {"carol", "alice", "bob"}) {
    BatchSubject s;
    s.name = name;
    s.mannequin = std::string("/data/") + name;
    s.model = "/data/full_body.yaml";
    m.subjects.push_back(s);
  }
  BatchMotion walk{"walk", MotionKind::kAngles, "/data/walk.angles", "", {}};
  BatchMotion run{
      "run", MotionKind::kMocap, "/data/run.c3d", "/data/pig.yaml", {"--gaps", "fill:5"}};
  m.motions = {walk, run};
  m.gates.max_rms = 0.01;
  return m;
}

TEST(PlanBatch, OneJobPerSubjectAndMotionSortedById) {
  const auto jobs = PlanBatch(ThreeByTwo());
  ASSERT_EQ(jobs.size(), 6u);
  std::vector<std::string> ids;
  for (const auto& j : jobs) ids.push_back(j.id);
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  EXPECT_EQ(ids.front(), "alice/run");
  EXPECT_EQ(jobs.front().folder, "/tmp/out/alice/run");
}

TEST(PlanBatch, StepsFollowTheFixedOrderAndChainOutputs) {
  const auto jobs = PlanBatch(ThreeByTwo());
  const BatchJob& walk = jobs[1];  // alice/walk
  ASSERT_EQ(walk.id, "alice/walk");
  std::vector<std::string> names;
  for (const auto& s : walk.steps) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"calibrate", "control-points", "align", "animate"}));
  // control-points uses the calibrated model; align the control points; animate the aligned.
  const auto& cp = walk.steps[1].args;
  EXPECT_EQ(cp[0], "fk");
  EXPECT_NE(std::find(cp.begin(), cp.end(), "/tmp/out/alice/walk/model.yaml"), cp.end());
  const auto& align = walk.steps[2].args;
  EXPECT_TRUE(walk.steps[2].gate);
  EXPECT_NE(std::find(align.begin(), align.end(), "--max-rms"), align.end());
  EXPECT_NE(std::find(align.begin(), align.end(), "/tmp/out/alice/walk/motion.dat"), align.end());
  const auto& animate = walk.steps[3].args;
  EXPECT_NE(std::find(animate.begin(), animate.end(), "/tmp/out/alice/walk/aligned"),
            animate.end());
}

// What the job writes is named once, in outputs, and those are the paths the steps are given.
TEST(PlanBatch, OutputsAreThePathsTheStepsWrite) {
  const auto jobs = PlanBatch(ThreeByTwo());
  const BatchJob& walk = jobs[1];  // alice/walk
  const BatchJobOutputs& out = walk.outputs;
  EXPECT_EQ(out.mannequin, "/data/alice");
  EXPECT_EQ(out.model, "/tmp/out/alice/walk/model.yaml");
  EXPECT_EQ(out.motion, "/tmp/out/alice/walk/motion.dat");
  EXPECT_EQ(out.aligned, "/tmp/out/alice/walk/aligned");
  EXPECT_EQ(out.animation, "/tmp/out/alice/walk/animation");
  EXPECT_TRUE(out.patches.empty());  // not planned
  EXPECT_TRUE(out.preview.empty());
  EXPECT_EQ(out.reports, (std::vector<std::string>{"/tmp/out/alice/walk/calibrate.json",
                                                   "/tmp/out/alice/walk/align.json"}));
  const auto has = [](const BatchStep& step, const std::string& arg) {
    return std::find(step.args.begin(), step.args.end(), arg) != step.args.end();
  };
  EXPECT_TRUE(has(walk.steps[0], out.model));
  EXPECT_TRUE(has(walk.steps[1], out.motion));
  EXPECT_TRUE(has(walk.steps[2], out.aligned));
  EXPECT_TRUE(has(walk.steps[2], out.reports[1]));
  EXPECT_TRUE(has(walk.steps[3], out.animation));
  EXPECT_EQ(JobLogFolder(walk), "/tmp/out/alice/walk/logs");
  // A mocap motion keeps no model; its data come from control-points.
  EXPECT_TRUE(jobs[0].outputs.model.empty());
  EXPECT_EQ(jobs[0].outputs.motion, "/tmp/out/alice/run/motion.dat");
}

TEST(PlanBatch, MocapMotionsSkipCalibrationAndPassTheirFlags) {
  const auto jobs = PlanBatch(ThreeByTwo());
  const BatchJob& run = jobs[0];    // alice/run
  ASSERT_EQ(run.steps.size(), 3u);  // no calibrate for mocap
  const auto& cp = run.steps[0].args;
  EXPECT_EQ(cp[0], "control-points");
  EXPECT_EQ(cp.back(), "fill:5");
  EXPECT_NE(std::find(cp.begin(), cp.end(), "--mocap"), cp.end());
}

TEST(PlanBatch, AnglesWithoutModelIsAnError) {
  BatchManifest m = ThreeByTwo();
  m.subjects[0].model.clear();
  try {
    PlanBatch(m);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("subjects.carol.model"), std::string::npos) << e.what();
  }
}

TEST(PlanBatch, MeshSubjectNeedsSegmentStep) {
  BatchManifest m = ThreeByTwo();
  m.subjects[0].mannequin.clear();
  m.subjects[0].mesh = "/data/body.obj";
  m.subjects[0].landmarks = "/data/body.mhskel";
  EXPECT_THROW(PlanBatch(m), Error);
  m.steps.insert(m.steps.begin(), "segment");
  const auto jobs = PlanBatch(m);
  const auto carol = std::find_if(jobs.begin(), jobs.end(),
                                  [](const BatchJob& j) { return j.id == "carol/walk"; });
  ASSERT_NE(carol, jobs.end());
  EXPECT_EQ(carol->steps.front().name, "segment");
}

TEST(SelectShard, ShardsPartitionTheJobs) {
  BatchManifest m = ThreeByTwo();
  const auto jobs = PlanBatch(m);
  for (int count = 1; count <= 8; ++count) {
    std::multiset<std::string> seen;
    for (int index = 0; index < count; ++index) {
      for (const auto& j : SelectShard(jobs, index, count)) seen.insert(j.id);
    }
    ASSERT_EQ(seen.size(), jobs.size()) << count;
    for (const auto& j : jobs) EXPECT_EQ(seen.count(j.id), 1u) << count << " " << j.id;
  }
}

TEST(SelectShard, IsDeterministic) {
  const auto jobs = PlanBatch(ThreeByTwo());
  const auto a = SelectShard(jobs, 1, 4);
  const auto b = SelectShard(PlanBatch(ThreeByTwo()), 1, 4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].id, b[i].id);
}

// One motion retargeted to every subject (docs/batch_manifest.md): the retarget step runs the
// whole chain per subject, replacing control-points and align; later steps use its outputs.
TEST(PlanBatch, RetargetStepRunsTheWholeChainPerSubject) {
  BatchManifest m = ThreeByTwo();
  m.steps = {"calibrate", "retarget", "control-points", "align", "animate"};
  m.step_flags["retarget"] = {"--feet", "free"};
  const auto jobs = PlanBatch(m);
  const BatchJob& run = jobs[0];  // alice/run
  ASSERT_EQ(run.id, "alice/run");
  std::vector<std::string> names;
  for (const auto& s : run.steps) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"retarget", "animate"}));
  EXPECT_EQ(run.steps[0].args,
            (std::vector<std::string>{"retarget", "--mocap", "/data/run.c3d", "--map",
                                      "/data/pig.yaml", "--mannequin", "/data/alice", "--out",
                                      "/tmp/out/alice/run/retarget", "--model",
                                      "/data/full_body.yaml", "--feet", "free"}));
  EXPECT_EQ(run.outputs.motion, "/tmp/out/alice/run/retarget/target.dat");
  EXPECT_EQ(run.outputs.aligned, "/tmp/out/alice/run/retarget/aligned");
  EXPECT_EQ(run.outputs.reports,
            (std::vector<std::string>{"/tmp/out/alice/run/retarget/report.json"}));
  const auto& animate = run.steps[1].args;
  EXPECT_NE(std::find(animate.begin(), animate.end(), run.outputs.aligned), animate.end());
  EXPECT_NE(std::find(animate.begin(), animate.end(), run.outputs.motion), animate.end());
  // A joint-angle history: the motion part alone on the calibrated model, then align.
  const BatchJob& walk = jobs[1];
  names.clear();
  for (const auto& s : walk.steps) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"calibrate", "retarget", "align", "animate"}));
  EXPECT_EQ(walk.steps[1].args,
            (std::vector<std::string>{"retarget", "--angles", "/data/walk.angles", "--model",
                                      "/tmp/out/alice/walk/model.yaml", "--out",
                                      "/tmp/out/alice/walk/motion.dat", "--feet", "free"}));
}

TEST(PlanBatch, RetargetingAHistoryNeedsTheCalibrateStep) {
  BatchManifest m = ThreeByTwo();
  m.steps = {"retarget", "animate"};
  try {
    PlanBatch(m);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("calibrate"), std::string::npos) << e.what();
  }
}

// What runs at once in a job (batch/runner.h): animate and render both read the patches and
// write apart, so they wait for the same steps and not for each other.
TEST(StepPrerequisites, TheDemosAnimateAndRenderRunTogetherAfterThePatches) {
  BatchManifest m = ThreeByTwo();
  m.steps = {"calibrate", "control-points", "align", "patches", "animate", "render"};
  const std::vector<BatchJob> jobs = PlanBatch(m);
  const BatchJob& walk = jobs.at(1);
  ASSERT_EQ(walk.id, "alice/walk");
  ASSERT_EQ(walk.steps.size(), 6u);
  EXPECT_EQ(StepPrerequisites(walk),
            (std::vector<std::vector<std::size_t>>{{}, {0}, {1}, {1, 2}, {1, 2, 3}, {1, 2, 3}}));
}

}  // namespace
}  // namespace mannequin
