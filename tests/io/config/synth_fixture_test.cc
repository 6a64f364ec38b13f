// The committed fixture mannequin (fixtures/mannequin, written by `mannequin synth`):
// its edge centroids against the sidecar's joint centres, and that it still equals what the
// generator produces (so nobody edits it by hand and generator changes are re-committed).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "body/body_model.h"
#include "body/edge_loops.h"
#include "body/synth_mannequin.h"
#include "io/config/joint_centres_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// Node coordinates are printed with %16.8f; an edge centroid recomputed from the file can
// differ from the generator's by that rounding at most (in fact the generator rounds every
// node to the 1e-8 grid first, so the numbers are equal to the last bit).
constexpr double kFileRounding = 1e-8;

std::string Dir() { return testing::FixturePath("mannequin"); }

// The loop of `segment` whose centroid is nearest `point`.
const EdgeLoop& NearestLoop(const EdgeLoopResult& loops, const Eigen::Vector3d& point) {
  const EdgeLoop* best = nullptr;
  for (const EdgeLoop& l : loops.loops) {
    if (best == nullptr || (l.centroid - point).norm() < (best->centroid - point).norm()) best = &l;
  }
  EXPECT_NE(best, nullptr);
  return *best;
}

TEST(SynthFixture, EdgeCentroidsEqualSidecarJointCentres) {
  const MannequinSegments segments = ReadMannequinDirectory(Dir());
  const MannequinJoints joints = ReadJointCentresFile(Dir() + "/joints.yaml");
  for (int j = 0; j < kJointCount; ++j) {
    const std::string_view name = kJoints[j].name;
    const Eigen::Vector3d& centre = joints.joint_centres[j];
    for (std::string_view segment : {kJoints[j].proximal_segment, kJoints[j].distal_segment}) {
      const Mesh mesh = segments[*SegmentIndex(segment)].WorldMesh();
      const EdgeLoopResult loops = FindEdgeLoops(mesh);
      ASSERT_TRUE(loops.diagnostics.Clean()) << segment;
      const EdgeLoop& loop = NearestLoop(loops, joints.edge_centroids[j]);
      // Every centroid the files give is the one the sidecar records.
      EXPECT_LT((loop.centroid - joints.edge_centroids[j]).norm(), kFileRounding)
          << name << " on " << segment;
      if (name == "neck" || name == "pelvis_torso") {
        // The spine runs 3 cm behind the section centre (preamble geometry).
        EXPECT_LT((loop.centroid - (centre + Eigen::Vector3d(0.030, 0, 0))).norm(), kFileRounding)
            << name;
      } else if (kJoints[j].plane == EdgePlane::kHip) {
        // Hip edges are not round: half of the loop lies in the tilted front plane and dips
        // towards the crotch, so the centroid sits nearer the median plane and lower than the
        // true centre (SPEC 3). Frontal is exact by the loop's front/back symmetry; the lateral
        // and vertical offsets are each under 3 cm for a thigh of radius 7.5 cm.
        const Eigen::Vector3d offset = loop.centroid - centre;
        EXPECT_LT(std::abs(offset.x()), kFileRounding) << name;
        EXPECT_LT(std::abs(loop.centroid.y()), std::abs(centre.y())) << name;
        EXPECT_LT(std::abs(offset.y()), 0.03) << name;
        EXPECT_LT(offset.z(), 0.0) << name;
        EXPECT_GT(offset.z(), -0.03) << name;
      } else {
        EXPECT_LT((loop.centroid - centre).norm(), kFileRounding) << name << " on " << segment;
      }
    }
  }
  // Control points 1-14 are the true joint centres (SPEC 3).
  const ControlPointSeries cp = ReadDataFile(Dir() + "/control_points.dat", kControlPointCount);
  ASSERT_EQ(cp.StepCount(), 1);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LT((cp.At(0, j + 1) - joints.joint_centres[j]).norm(), 1e-9) << kJoints[j].name;
  }
}

TEST(SynthFixture, EqualsWhatTheGeneratorProducesNow) {
  const SyntheticMannequin m = GenerateSyntheticMannequin();
  for (int s = 0; s < kSegmentCount; ++s) {
    const std::string path = MannequinSegmentPath(Dir(), s);
    EXPECT_EQ(ReadTextFile(path), FormatSegmentFile(m.segments[s]))
        << path << " differs from GenerateSyntheticMannequin(); regenerate with "
        << "`mannequin synth --out fixtures/mannequin`";
  }
  EXPECT_EQ(ReadTextFile(Dir() + "/joints.yaml"), FormatJointCentresFile(m.joints));
  ControlPointSeries neutral;
  neutral.point_count = kControlPointCount;
  neutral.AppendStep(
      {m.joints.neutral_control_points.begin(), m.joints.neutral_control_points.end()});
  EXPECT_EQ(ReadTextFile(Dir() + "/control_points.dat"), FormatDataFile(neutral));
}

}  // namespace
}  // namespace mannequin
