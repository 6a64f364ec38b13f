// Landmarks from a skin: each built-in rig map is chosen by the joint names of a synthetic
// skeleton of that rig (namespaces and separators as exporters rewrite them), an unknown rig
// is an error listing its joints, and the built-in texts are the shipped data/maps/rigs files
// (the mesh axes a skeleton tells: tests/workflows/input_frame_choice_test.cc).
#include "io/landmarks/rig_maps.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "io/text_reader.h"
#include "tests/support/standing_joints.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::MapPath;
using ::mannequin::testing::StandingJoints;

using ::mannequin::testing::ExpectErrorContaining;

// A skin whose joints carry the names `map` gives them (".head" stripped), at the standing
// positions, plus a few unmapped extra bones.
std::vector<SkinJoint> SkinFor(const std::string& rig, const std::string& prefix = "",
                               bool dots_as_underscores = false) {
  ChosenRig chosen;
  for (const RigMapText& t : BuiltInRigMapTexts()) {
    if (t.name == rig) chosen.map = ParseJointNameMap(std::string(t.file), std::string(t.text));
  }
  const auto standing = StandingJoints();
  std::vector<SkinJoint> skin;
  for (int j = 0; j < kJointCount; ++j) {
    std::string name = chosen.map.joints[j];
    if (name.size() > 5 && name.substr(name.size() - 5) == ".head") name.resize(name.size() - 5);
    if (const auto colon = name.find(':'); colon != std::string::npos) name.erase(0, colon + 1);
    name = prefix + name;
    if (dots_as_underscores) {
      for (char& c : name) c = c == '.' ? '_' : c;
    }
    skin.push_back(SkinJoint{name, -1, standing.at(std::string(kJoints[j].name))});
  }
  skin.push_back(SkinJoint{prefix + "extra_bone", 0, Eigen::Vector3d(0, 0, 1.7)});
  return skin;
}

TEST(RigMaps, BuiltInTextsAreTheShippedFiles) {
  ASSERT_GE(BuiltInRigMapTexts().size(), 5u);
  for (const RigMapText& t : BuiltInRigMapTexts()) {
    EXPECT_EQ(ReadTextFile(MapPath("rigs/" + std::string(t.name) + ".yaml")), std::string(t.text))
        << t.name;
    ParseJointNameMap(std::string(t.file), std::string(t.text));  // each one parses
  }
  EXPECT_EQ(std::string(kMakeHumanDefaultJointMap),
            ReadTextFile(MapPath("rigs/makehuman_default.yaml")));
}

TEST(RigMaps, EachRigIsChosenByItsJointNames) {
  struct Case {
    std::string rig, prefix;
    bool underscores;
  };
  for (const Case& c : {Case{"makehuman_default", "", false}, Case{"makehuman_default", "", true},
                        Case{"rigify_metarig", "", false}, Case{"rigify_deform", "", false},
                        Case{"mixamo", "mixamorig:", false}, Case{"mixamo", "mixamorig1:", false},
                        Case{"mixamo", "", false}, Case{"unreal", "", false}}) {
    const std::vector<SkinJoint> skin = SkinFor(c.rig, c.prefix, c.underscores);
    const ChosenRig chosen = ChooseRigMap(skin, "rig.glb");
    EXPECT_EQ(chosen.name, c.rig) << c.prefix;
    const LandmarkSource s = LandmarksFromSkin(skin, chosen, "rig.glb");
    const auto standing = StandingJoints();
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(*s.landmarks.centres[j], standing.at(std::string(kJoints[j].name)))
          << c.rig << " " << kJoints[j].name;
    }
  }
}

TEST(RigMaps, TailIsTheFirstChildJoint) {
  const std::vector<SkinJoint> skin = {{"head", -1, {0, 0, 1.6}}, {"head_end", 0, {0, 0, 1.8}}};
  EXPECT_EQ(FindSkinJoint(skin, "head.tail"), 1);
  EXPECT_EQ(FindSkinJoint(skin, "head.head"), 0);
  EXPECT_EQ(FindSkinJoint(skin, "head_end.tail"), -1);
  EXPECT_EQ(FindSkinJoint(skin, "nobody"), -1);
}

TEST(RigMaps, UnknownRigListsItsJoints) {
  const std::vector<SkinJoint> skin = {{"Bone", -1, {}}, {"Bone.001", 0, {}}};
  ExpectErrorContaining([&] { ChooseRigMap(skin, "x.fbx"); }, "no built-in rig map fits");
  ExpectErrorContaining([&] { ChooseRigMap(skin, "x.fbx"); }, "Bone, Bone.001");
  ExpectErrorContaining([&] { ChooseRigMap(skin, "x.fbx"); }, "--joint-map");
}

}  // namespace
}  // namespace mannequin
