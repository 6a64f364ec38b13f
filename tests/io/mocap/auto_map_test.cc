// `--map auto` (io/mocap/auto_map.h): humanoid BVH skeletons of several naming conventions
// map themselves. The fixtures of fixtures/motion/ are CMU 131_01's first frames relabelled
// (fixtures/motion/make_motion_fixtures.py), so their joint control points must be the CMU
// map's on that trial; the real files must give a plausible human.
#include "io/mocap/auto_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "io/mocap/bvh_reader.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/map_lookup.h"
#include "io/mocap/map_table.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::testing::HasSubstr;

std::string Fixture(const std::string& name) {
  return std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/motion/" + name;
}

Eigen::Vector3d Point(const MocapControlPoints& points, int step, const char* name) {
  return points.series.points[static_cast<std::size_t>(step) * kControlPointCount +
                              (*ControlPointNumber(name) - 1)];
}

// The figures a plausible adult's frame shows (issue 24): neck 1.2-1.75 m above the lowest
// ankle, each thigh and shank 0.33-0.55 m.
void ExpectPlausibleHuman(const MocapControlPoints& points, int step) {
  const double ankle_z =
      std::min(Point(points, step, "right_ankle").z(), Point(points, step, "left_ankle").z());
  const double neck_height = Point(points, step, "neck").z() - ankle_z;
  EXPECT_GE(neck_height, 1.2);
  EXPECT_LE(neck_height, 1.75);
  for (const std::string side : {"right_", "left_"}) {
    for (const auto& [a, b] : {std::pair{"hip", "knee"}, std::pair{"knee", "ankle"}}) {
      const double length =
          (Point(points, step, (side + a).c_str()) - Point(points, step, (side + b).c_str()))
              .norm();
      EXPECT_GE(length, 0.33) << side << a;
      EXPECT_LE(length, 0.55) << side << a;
    }
  }
}

TEST(AutoJointMap, RelabelledSkeletonsGiveTheCmuMapsJoints) {
  const std::string cmu_path = testing::SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(cmu_path);
  const MocapRecording cmu = SliceFrames(ReadBvhFile(cmu_path), 0, 3);
  const MocapJointMap cmu_map =
      ReadJointMap(std::string(MANNEQUIN_SOURCE_DIR) + "/data/maps/cmu_bvh.yaml");
  const MocapControlPoints expected = ComputeMocapControlPoints(cmu, cmu_map, {0, 1, 2});
  // The fixtures' values are printed to 6 decimals in their units and chained over up to 8
  // joints.
  const double tolerance_m = 2e-5;
  for (const char* name :
       {"mixamo_cm_joint_positions.bvh", "vrm_m_root_offset.bvh", "unreal_in.bvh"}) {
    SCOPED_TRACE(name);
    const MocapRecording rec = ReadBvhFile(Fixture(name));
    std::vector<std::string> warnings;
    const MocapJointMap map = AutoJointMap(rec, &warnings);
    ASSERT_EQ(warnings.size(), 1u);  // the unit guess
    EXPECT_THAT(warnings[0], HasSubstr("guessed"));
    EXPECT_TRUE(MissingLabels(map, rec).empty());
    const MocapControlPoints points = ComputeMocapControlPoints(rec, map, {0, 1, 2});
    EXPECT_TRUE(points.orientation.warnings.empty());
    for (int step = 0; step < 3; ++step) {
      // The neck is not the CMU map's: CMU's Neck joint stands at the shoulders, and auto
      // takes the head joint above it (NeckJoint).
      for (int n = 2; n <= kJointCount; ++n) {
        const double error = (points.series.points[step * kControlPointCount + n - 1] -
                              expected.series.points[step * kControlPointCount + n - 1])
                                 .norm();
        EXPECT_LT(error, tolerance_m) << ControlPointName(n) << " step " << step;
      }
      ExpectPlausibleHuman(points, step);
    }
  }
}

// The offset points (15-24) lie 0.10 m across their group's line from its middle, fixed in
// the joint that rotates the group: so at every frame (the torso bends, so not its point).
TEST(AutoJointMap, OffsetPointsStayOffTheirGroupsLine) {
  const MocapRecording rec = ReadBvhFile(Fixture("mixamo_cm_joint_positions.bvh"));
  const MocapJointMap map = AutoJointMap(rec);
  const MocapControlPoints points = ComputeMocapControlPoints(rec, map, {0, 1, 2});
  const double tolerance_m = 1e-9;
  struct Group {
    const char* a;
    const char* b;
    const char* offset;
  };
  for (int step = 0; step < 3; ++step) {
    for (const Group& g : {Group{"right_hip", "left_hip", "pelvis"},
                           Group{"left_hip", "left_knee", "left_upper_leg"},
                           Group{"right_knee", "right_ankle", "right_lower_leg"},
                           Group{"left_shoulder", "left_elbow", "left_upper_arm"},
                           Group{"right_elbow", "right_wrist", "right_lower_arm"}}) {
      const Eigen::Vector3d a = Point(points, step, g.a), b = Point(points, step, g.b);
      const Eigen::Vector3d p = Point(points, step, g.offset);
      EXPECT_NEAR((p - 0.5 * (a + b)).norm(), 0.10, tolerance_m) << g.offset;
      EXPECT_NEAR((p - 0.5 * (a + b)).dot((b - a).normalized()), 0.0, tolerance_m) << g.offset;
    }
  }
  // The table names what each point reads; nothing is missing.
  const std::string table = MapTableText(map, rec);
  EXPECT_THAT(table, HasSubstr("left_knee        <- mixamorig:LeftLeg"));
  EXPECT_THAT(table, HasSubstr("missing: none"));
}

// Every humanoid BVH there is here (CMU's two skeletons, Assimp's test models, the fixtures)
// gives a plausible adult with its units guessed.
TEST(AutoJointMap, EveryKnownBvhIsAPlausibleHuman) {
  std::vector<std::string> paths = {Fixture("mixamo_cm_joint_positions.bvh"),
                                    Fixture("vrm_m_root_offset.bvh"), Fixture("unreal_in.bvh"),
                                    testing::SharedDataPath("cmu/131_01.bvh")};
  const char* const assimp = "/usr/share/assimp/models/BVH";
  if (std::filesystem::is_directory(assimp)) {
    for (const auto& entry : std::filesystem::directory_iterator(assimp)) {
      if (entry.path().extension() == ".bvh") paths.push_back(entry.path().string());
    }
  }
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    if (!std::filesystem::exists(path)) continue;  // shared data absent: the fixtures still run
    const MocapRecording rec = SliceFrames(ReadBvhFile(path), 0, 1);
    const MocapJointMap map = AutoJointMap(rec);
    const MocapControlPoints points = ComputeMocapControlPoints(rec, map, {0});
    ExpectPlausibleHuman(points, 0);
  }
}

TEST(AutoJointMap, NonHumanSkeletonsAndOtherFormatsAreRefused) {
  const MocapRecording bones = ReadBvhFile(Fixture("three_bones.bvh"));
  try {
    AutoJointMap(bones);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a humanoid skeleton"));
    EXPECT_THAT(e.what(), HasSubstr("left knee (a joint named like LeftLeg"));
    EXPECT_THAT(e.what(), HasSubstr("Bone.001"));
  }
  MocapRecording markers = bones;
  markers.format = "trc";
  markers.parents.clear();
  EXPECT_THROW(AutoJointMap(markers), Error);
}

TEST(AutoJointMap, UnitsGuessedFromTheLegsAndTrunk) {
  const double adult_m = 1.45;  // shank + thigh + hips-to-head joint of a 1.75 m adult
  for (const auto& [name, metres] : std::vector<std::pair<std::string, double>>{
           {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"CMU", 0.05644}}) {
    for (double stature_factor : {0.72, 1.0, 1.3}) {  // 1.25 m to 2.25 m tall
      const GuessedUnits guess = GuessBvhUnits(stature_factor * adult_m / metres);
      EXPECT_DOUBLE_EQ(guess.metres_per_unit, metres) << name << " x" << stature_factor;
    }
  }
}

TEST(AutoJointMap, JointMapForSelectsAutoOrAFile) {
  const MocapRecording rec = ReadBvhFile(Fixture("vrm_m_root_offset.bvh"));
  EXPECT_THAT(JointMapFor("auto", rec, {}).name, HasSubstr("--map auto"));
  const std::vector<std::string> dirs = {std::string(MANNEQUIN_SOURCE_DIR) + "/data/maps"};
  EXPECT_EQ(JointMapFor("cmu", rec, dirs).format, "bvh");
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// docs/real_data.md's worked example of a hand-written map (the yaml block after "A worked
// example") reads the Unreal fixture as --map auto does: the same joints, and offset points
// 0.10 m off their segment's middle.
TEST(DocsWorkedExample, MapOfRealDataMdMatchesAuto) {
  std::ifstream in(std::string(MANNEQUIN_SOURCE_DIR) + "/docs/real_data.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::size_t example = doc.find("A worked example");
  ASSERT_NE(example, std::string::npos);
  const std::size_t start = doc.find("```yaml\n", example);
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = doc.find("```", start + 8);
  const MocapJointMap written =
      ParseJointMap("docs/real_data.md", doc.substr(start + 8, end - start - 8));
  const MocapRecording rec = ReadBvhFile(Fixture("unreal_in.bvh"));
  const MocapControlPoints by_hand = ComputeMocapControlPoints(rec, written, {0, 1, 2});
  const MocapControlPoints automatic = ComputeMocapControlPoints(rec, AutoJointMap(rec), {0, 1, 2});
  EXPECT_TRUE(by_hand.orientation.warnings.empty());
  const double tolerance_m = 1e-6;
  for (int step = 0; step < 3; ++step) {
    for (int n = 1; n <= kJointCount; ++n) {
      EXPECT_LT((by_hand.series.At(step, n) - automatic.series.At(step, n)).norm(), tolerance_m)
          << ControlPointName(n);
    }
    for (const auto& [a, b, offset] :
         {std::tuple{"left_hip", "left_knee", "left_upper_leg"},
          std::tuple{"right_knee", "right_ankle", "right_lower_leg"},
          std::tuple{"right_shoulder", "right_elbow", "right_upper_arm"},
          std::tuple{"left_elbow", "left_wrist", "left_lower_arm"}}) {
      const Eigen::Vector3d middle = 0.5 * (Point(by_hand, step, a) + Point(by_hand, step, b));
      // The hand-written offsets are rounded to 0.01 mm.
      EXPECT_NEAR((Point(by_hand, step, offset) - middle).norm(), 0.10, 1e-4) << offset;
    }
  }
}

}  // namespace
}  // namespace mannequin
