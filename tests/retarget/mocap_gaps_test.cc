#include "retarget/mocap_gaps.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace mannequin {
namespace {

// Label 0 follows a cubic in time; label 1 is constant. Gaps are punched into label 0.
MocapRecording CubicRecording(int frames, const std::vector<int>& missing_frames) {
  MocapRecording rec;
  rec.source = "cubic.c3d";
  rec.labels = {"CUBIC", "STILL"};
  rec.Allocate(frames);
  for (int f = 0; f < frames; ++f) {
    const double t = f;
    rec.positions[rec.Index(f, 0)] =
        Eigen::Vector3d(1 + 2 * t - 0.5 * t * t + 0.03 * t * t * t, -t, 0.25 * t * t);
    rec.positions[rec.Index(f, 1)] = Eigen::Vector3d(1, 2, 3);
  }
  for (int f : missing_frames) rec.missing[rec.Index(f, 0)] = 1;
  return rec;
}

TEST(MocapGaps, FindsRunsPerLabel) {
  const MocapRecording rec = CubicRecording(20, {3, 4, 5, 9, 15, 16});
  const auto gaps = FindGaps(rec, {0, 1});
  ASSERT_EQ(gaps.size(), 3u);
  EXPECT_EQ(gaps[0].first_frame, 3);
  EXPECT_EQ(gaps[0].last_frame, 5);
  EXPECT_EQ(gaps[1].Length(), 1);
  EXPECT_EQ(gaps[2].last_frame, 16);
  EXPECT_EQ(DescribeGaps(rec, gaps), "'CUBIC' frames 3-5, 9, 15-16");
}

TEST(MocapGaps, FailIsTheDefaultAndNamesPointAndFrames) {
  const MocapRecording rec = CubicRecording(20, {3, 4, 5, 9});
  try {
    ApplyGapPolicy(rec, {0, 1}, GapPolicy{});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cubic.c3d"), std::string::npos) << what;
    EXPECT_NE(what.find("'CUBIC' frames 3-5, 9"), std::string::npos) << what;
  }
  // No gap in the used labels: no error, statistics still filled.
  const GapResult clean = ApplyGapPolicy(rec, {1}, GapPolicy{});
  EXPECT_EQ(clean.statistics.frames, 20);
  EXPECT_EQ(clean.statistics.missing_samples, 0);
}

TEST(MocapGaps, FillReproducesACubicExactly) {
  const MocapRecording truth = CubicRecording(20, {});
  const MocapRecording rec = CubicRecording(20, {3, 4, 5, 9});
  const GapResult result = ApplyGapPolicy(rec, {0, 1}, GapPolicy{GapPolicyKind::kFill, 3});
  EXPECT_EQ(result.statistics.filled_gaps, 2);
  EXPECT_EQ(result.statistics.filled_samples, 4);
  EXPECT_EQ(result.statistics.missing_samples, 4);
  EXPECT_EQ(result.statistics.LongestGap(), 3);
  for (int f : {3, 4, 5, 9}) {
    EXPECT_FALSE(result.recording.IsMissing(f, 0));
    // A cubic through four samples of a cubic is the cubic: rounding only.
    EXPECT_LT((result.recording.At(f, 0) - truth.At(f, 0)).norm(), 1e-9) << f;
  }
}

TEST(MocapGaps, FillRefusesLongGapsAndGapsAtTheEnds) {
  EXPECT_THROW(
      ApplyGapPolicy(CubicRecording(20, {3, 4, 5}), {0}, GapPolicy{GapPolicyKind::kFill, 2}),
      Error);
  EXPECT_THROW(ApplyGapPolicy(CubicRecording(20, {0, 1}), {0}, GapPolicy{GapPolicyKind::kFill, 5}),
               Error);
  EXPECT_THROW(ApplyGapPolicy(CubicRecording(20, {19}), {0}, GapPolicy{GapPolicyKind::kFill, 5}),
               Error);
  EXPECT_THROW((GapPolicy{GapPolicyKind::kFill, 0}.Check()), Error);
}

TEST(MocapGaps, DropRemovesAffectedFramesAndKeepsTheMapping) {
  const MocapRecording rec = CubicRecording(10, {0, 4, 5});
  const GapResult result = ApplyGapPolicy(rec, {0, 1}, GapPolicy{GapPolicyKind::kDrop, 0});
  EXPECT_EQ(result.recording.frame_count, 7);
  EXPECT_EQ(result.statistics.dropped_frames, (std::vector<int>{0, 4, 5}));
  EXPECT_EQ(result.kept_frames, (std::vector<int>{1, 2, 3, 6, 7, 8, 9}));
  EXPECT_EQ(result.recording.At(3, 0), rec.At(6, 0));
  EXPECT_THROW(ApplyGapPolicy(CubicRecording(2, {0, 1}), {0}, GapPolicy{GapPolicyKind::kDrop, 0}),
               Error);
}

}  // namespace
}  // namespace mannequin
