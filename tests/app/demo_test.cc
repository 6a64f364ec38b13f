// `mannequin demo`: the README's main command runs the whole pipeline on the fixtures.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/batch/summary_file.h"
#include "io/text_reader.h"
#include "tests/support/glb_poses.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

TEST(DemoCli, RunsThePipelineAndPrintsWhereTheOutputsAre) {
  const fs::path out = fs::path(testing::TempDir("demo")) / "demo";
  const auto run = testing::RunCli({"demo", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const fs::path job = out / "fixture" / "walk";
  for (const char* file : {"model.yaml", "motion.dat", "align.json", "patches.json", "preview.png",
                           "preview_residuals.png", "animation/mannequin.glb"}) {
    EXPECT_TRUE(fs::exists(job / file)) << file;
    EXPECT_NE(run.out.find((job / file).string()), std::string::npos) << "not printed: " << file;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(job / "aligned"), fs::directory_iterator{}), 15);
  // 12 spheres and 4 ellipsoids (SPEC 6.6 with the pelvis_torso pair).
  EXPECT_EQ(std::distance(fs::directory_iterator(job / "patches"), fs::directory_iterator{}), 16);
  const BatchSummary summary =
      ParseSummaryJson("report.json", ReadTextFile((out / "report.json").string()));
  ASSERT_EQ(summary.jobs.size(), 1u);
  ASSERT_TRUE(summary.jobs[0].rms.has_value());
  // Calibrated model, its own walking history and the exact fixture: the fit is sub-millimetre;
  // 5 mm is the end-to-end bound.
  EXPECT_LT(*summary.jobs[0].rms, 0.005);
  // The animation stands on the ground (issue 28: the lowest sole within 5 mm of y = 0).
  const tinygltf::Model glb = testing::LoadGlb((job / "animation/mannequin.glb").string());
  EXPECT_NEAR(testing::LowestYOverClip(glb, {"right_foot", "left_foot"}), 0.0, 0.005);

  // A second run finds nothing changed and only reports.
  const auto again = testing::RunCli({"demo", "--out", out.string()});
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("unchanged since the last run"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace mannequin
