// Landmarks readers: YAML, MakeHuman .mhskel, rigged glTF skins; frames; malformed input.
#include "io/landmarks/landmarks_file.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <fstream>

#include "body/body_model.h"
#include "core/error.h"
#include "io/landmarks/landmarks_writer.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::FixturePath;
using ::mannequin::testing::MapPath;
using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;

std::string AllJointsYaml(double scale = 1.0) {
  std::string out = "joints:\n";
  for (int j = 0; j < kJointCount; ++j) {
    out += "  " + std::string(kJoints[j].name) + ": [" + std::to_string(scale * j) + ", " +
           std::to_string(scale * 0.5) + ", " + std::to_string(scale * (1.0 + j)) + "]\n";
  }
  return out;
}

using ::mannequin::testing::ExpectErrorContaining;

TEST(InputFrame, MakeHumanAxesMapToScanAxes) {
  // MakeHuman: +Y up, +Z front, +X the subject's left, decimetres.
  const InputFrame f = MakeInputFrame("dm", "y", "z");
  EXPECT_DOUBLE_EQ(f.metres_per_unit, 0.1);
  const Eigen::Vector3d left_up_front = f.ToScan({1.0, 2.0, 3.0});
  EXPECT_NEAR(left_up_front.x(), 0.3, 1e-15);  // front
  EXPECT_NEAR(left_up_front.y(), 0.1, 1e-15);  // lateral (left)
  EXPECT_NEAR(left_up_front.z(), 0.2, 1e-15);  // up
  EXPECT_NEAR(f.scan_from_input.determinant(), 1.0, 1e-15);
  const InputFrame identity = MakeInputFrame("m", "z", "x");
  EXPECT_TRUE(identity.scan_from_input.isIdentity());
  const InputFrame neg = MakeInputFrame("mm", "-z", "-x");
  EXPECT_NEAR(neg.scan_from_input.determinant(), 1.0, 1e-15);
}

TEST(InputFrame, BadUnitsAndAxesAreErrors) {
  ExpectErrorContaining([] { MakeInputFrame("inch", "z", "x"); }, "m, dm, cm, mm");
  ExpectErrorContaining([] { MakeInputFrame("m", "w", "x"); }, "x, y, z");
  ExpectErrorContaining([] { MakeInputFrame("m", "z", "-z"); }, "different axes");
}

TEST(LandmarksYaml, ReadsJointsFrameHeadTopAndPlanes) {
  const std::string text = "units: cm\nup: y\nfront: z\n" + AllJointsYaml() +
                           "head_top: [0, 175, 0]\n"
                           "planes:\n"
                           "  right_wrist: {normal: [0, -1, 0.2]}\n"
                           "  left_hip: {normal: [0, 1, -1], back_normal: [0, 0, -1], "
                           "back_offset: 0.01}\n";
  const LandmarkSource s = ParseLandmarksYaml("l.yaml", text);
  EXPECT_EQ(s.units, "cm");
  EXPECT_EQ(s.up, "y");
  EXPECT_EQ(s.front, "z");
  for (int j = 0; j < kJointCount; ++j) {
    ASSERT_TRUE(s.landmarks.centres[j]);
    EXPECT_DOUBLE_EQ(s.landmarks.centres[j]->x(), j);
    EXPECT_DOUBLE_EQ(s.landmarks.centres[j]->z(), 1.0 + j);
  }
  ASSERT_TRUE(s.landmarks.head_top);
  EXPECT_EQ(*s.landmarks.normals[kRightWristJoint], Eigen::Vector3d(0, -1, 0.2));
  EXPECT_EQ(*s.landmarks.back_normals[kLeftHipJoint], Eigen::Vector3d(0, 0, -1));
  EXPECT_DOUBLE_EQ(*s.landmarks.back_offsets[kLeftHipJoint], 0.01);
  // Converted: cm, y up, z front.
  const JointLandmarks scan = ToScan(s, MakeInputFrame(*s.units, *s.up, *s.front));
  const Eigen::Vector3d neck = *scan.centres[0];  // input (0, 0.5, 1) cm
  EXPECT_NEAR(neck.x(), 0.01, 1e-15);
  EXPECT_NEAR(neck.z(), 0.005, 1e-15);
  EXPECT_NEAR(scan.head_top->z(), 1.75, 1e-15);
}

TEST(LandmarksYaml, FixtureFileReads) {
  const LandmarkSource s = ReadLandmarksYaml(FixturePath("landmarks/synthetic_true_centres.yaml"));
  EXPECT_EQ(s.units, "m");
  EXPECT_NEAR(s.landmarks.centres[kRightShoulderJoint]->y(), -0.174903, 1e-12);
}

TEST(LandmarksYaml, MalformedInputsAreErrorsWithLocations) {
  // Missing a joint.
  std::string missing = AllJointsYaml();
  missing.erase(missing.find("  left_knee"),
                missing.find("\n", missing.find("  left_knee")) - missing.find("  left_knee") + 1);
  ExpectErrorContaining([&] { ParseLandmarksYaml("l.yaml", missing); },
                        "missing joints: left_knee");
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", "units: m\n"); }, "missing 'joints:'");
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", AllJointsYaml() + "colour: red\n"); },
                        "unknown key 'colour'");
  ExpectErrorContaining(
      [] { ParseLandmarksYaml("l.yaml", AllJointsYaml() + "  nose: [0, 0, 0]\n"); },
      "unknown joint 'nose'");
  ExpectErrorContaining(
      [] { ParseLandmarksYaml("l.yaml", AllJointsYaml() + "  neck: [0, 0, 0]\n"); }, "duplicate");
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", "joints:\n  neck: [0, 0]\n"); },
                        "expected [x, y, z]");
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", "joints:\n  neck: [0, nan, 0]\n"); },
                        "l.yaml:2");
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", "joints: [\n"); }, "YAML syntax error");
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", "- 1\n- 2\n"); },
                        "expected a landmarks map");
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", AllJointsYaml() + "units: yd\n"); },
                        "m, dm, cm, mm, in, ft");  // core/units.h
  ExpectErrorContaining([] { ParseLandmarksYaml("l.yaml", AllJointsYaml() + "up: y\n"); },
                        "together");
  ExpectErrorContaining(
      [] {
        ParseLandmarksYaml("l.yaml", AllJointsYaml() + "planes:\n  neck: {normal: [0, 0, 0]}\n");
      },
      "non-zero");
  ExpectErrorContaining(
      [] {
        ParseLandmarksYaml("l.yaml", AllJointsYaml() + "planes:\n  neck: {back_offset: 0.1}\n");
      },
      "unknown key 'back_offset'");
  ExpectErrorContaining([] { ReadLandmarksYaml("/nonexistent/l.yaml"); }, "/nonexistent/l.yaml");
}

TEST(JointNameMap, BuiltInMapEqualsTheShippedRigMap) {
  const JointNameMap built_in =
      ParseJointNameMap("built-in", std::string(kMakeHumanDefaultJointMap));
  const JointNameMap fixture = ReadJointNameMap(MapPath("rigs/makehuman_default.yaml"));
  EXPECT_EQ(built_in.joints, fixture.joints);
  EXPECT_EQ(built_in.head_top, fixture.head_top);
  EXPECT_EQ(built_in.joints[kRightShoulderJoint], "upperarm01.R.head");
  EXPECT_EQ(ReadTextFile(MapPath("rigs/makehuman_default.yaml")),
            std::string(kMakeHumanDefaultJointMap));
}

TEST(JointNameMap, MalformedMapsAreErrors) {
  ExpectErrorContaining([] { ParseJointNameMap("m.yaml", "joints:\n  neck: a\n"); },
                        "missing joints");
  ExpectErrorContaining([] { ParseJointNameMap("m.yaml", "bones: {}\n"); }, "unknown key 'bones'");
  ExpectErrorContaining([] { ParseJointNameMap("m.yaml", "joints:\n  neck: [a]\n"); },
                        "expected a single value");
}

// A small skeleton: joints "j<k>" each the mean of two vertices, bones "b<k>" with heads j<k>.
struct TinySkeleton {
  std::vector<Eigen::Vector3d> vertices;
  std::string json;
  JointNameMap map;
};
TinySkeleton MakeTinySkeleton() {
  TinySkeleton t;
  std::string joints, bones;
  for (int j = 0; j < kJointCount; ++j) {
    t.vertices.emplace_back(j, 0.0, 10.0);
    t.vertices.emplace_back(j, 2.0, 20.0);
    const std::string name = "j" + std::to_string(j);
    joints += (j ? ", " : "") + std::string("\"") + name + "\": [" + std::to_string(2 * j) + ", " +
              std::to_string(2 * j + 1) + "]";
    bones += (j ? ", " : "") + std::string("\"b") + std::to_string(j) + ".R\": {\"head\": \"" +
             name + "\", \"tail\": \"j" + std::to_string((j + 1) % kJointCount) + "\"}";
    t.map.joints[j] = j % 2 == 0 ? name : "b" + std::to_string(j) + ".R.head";
  }
  t.map.head_top = "b0.R.tail";
  t.json = "{\"bones\": {" + bones + "}, \"joints\": {" + joints + "}}";
  return t;
}

TEST(MakeHumanSkeleton, JointIsTheMeanOfItsVertices) {
  const TinySkeleton t = MakeTinySkeleton();
  const LandmarkSource s = ParseMakeHumanSkeleton("t.mhskel", t.json, t.vertices, t.map);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(*s.landmarks.centres[j], Eigen::Vector3d(j, 1.0, 15.0)) << j;
  }
  EXPECT_EQ(*s.landmarks.head_top, Eigen::Vector3d(1.0, 1.0, 15.0));
}

TEST(MakeHumanSkeleton, MalformedSkeletonsAreErrors) {
  const TinySkeleton t = MakeTinySkeleton();
  ExpectErrorContaining([&] { ParseMakeHumanSkeleton("t.mhskel", "{", t.vertices, t.map); },
                        "JSON syntax error");
  ExpectErrorContaining([&] { ParseMakeHumanSkeleton("t.mhskel", "[]", t.vertices, t.map); },
                        "'joints' table");
  std::vector<Eigen::Vector3d> few(t.vertices.begin(), t.vertices.begin() + 5);
  ExpectErrorContaining([&] { ParseMakeHumanSkeleton("t.mhskel", t.json, few, t.map); },
                        "outside the base mesh");
  JointNameMap bad = t.map;
  bad.joints[3] = "nowhere.head";
  ExpectErrorContaining([&] { ParseMakeHumanSkeleton("t.mhskel", t.json, t.vertices, bad); },
                        "no joint or bone end 'nowhere.head'");
  ExpectErrorContaining(
      [&] {
        ParseMakeHumanSkeleton("t.mhskel", "{\"joints\": {\"j0\": [\"a\"]}}", t.vertices, t.map);
      },
      "j");
}

TEST(MakeHumanSkeleton, RealDefaultSkeletonOnBaseMesh) {
  const std::string skel = SharedDataPath("makehuman/default.mhskel");
  const std::string obj = SharedDataPath("makehuman/base.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(skel);
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const LandmarkSource s = ReadLandmarks(skel, obj);
  const JointLandmarks scan = ToScan(s, MakeInputFrame("dm", "y", "z"));
  // Values computed independently from the JSON (mean of the listed vertices), decimetres:
  // upperarm01.R head (-1.677, 5.246, 0.146), upperleg01.L head (1.104, 0.486, 0.123).
  const Eigen::Vector3d rs = *scan.centres[kRightShoulderJoint];
  EXPECT_NEAR(rs.x(), 0.0146, 1e-4);
  EXPECT_NEAR(rs.y(), -0.1677, 1e-4);
  EXPECT_NEAR(rs.z(), 0.5246, 1e-4);
  const Eigen::Vector3d lh = *scan.centres[kLeftHipJoint];
  EXPECT_NEAR(lh.y(), 0.1104, 1e-4);
  EXPECT_NEAR(lh.z(), 0.0486, 1e-4);
  ASSERT_TRUE(scan.head_top);
  EXPECT_GT(scan.head_top->z(), 0.8);
}

// Writes a .glb with one skin: a chain of joint nodes at known bind positions (rotated
// frames, so the IBM is not a pure translation).
std::string WriteSkinnedGlb(const std::string& dir, bool with_ibm = true, bool singular = false) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  tinygltf::Skin skin;
  std::vector<float> ibm;
  for (int j = 0; j < kJointCount; ++j) {
    tinygltf::Node node;
    node.name = "n_" + std::string(kJoints[j].name);
    if (j + 1 < kJointCount) node.children.push_back(j + 1);
    model.nodes.push_back(node);
    skin.joints.push_back(j);
    Eigen::Matrix4d world_from_joint = Eigen::Matrix4d::Identity();
    world_from_joint.block<3, 3>(0, 0) =
        Eigen::AngleAxisd(0.3 * j, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    world_from_joint.block<3, 1>(0, 3) = Eigen::Vector3d(0.1 * j, -0.2, 1.0 + 0.05 * j);
    Eigen::Matrix4d inv = world_from_joint.inverse();
    if (singular && j == 2) inv.setZero();
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) ibm.push_back(static_cast<float>(inv(r, c)));
    }
  }
  model.scenes.push_back({});
  model.scenes[0].nodes.push_back(0);
  if (with_ibm) {
    tinygltf::Buffer buffer;
    buffer.data.resize(ibm.size() * sizeof(float));
    std::memcpy(buffer.data.data(), ibm.data(), buffer.data.size());
    model.buffers.push_back(buffer);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteLength = buffer.data.size();
    model.bufferViews.push_back(view);
    tinygltf::Accessor acc;
    acc.bufferView = 0;
    acc.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    acc.type = TINYGLTF_TYPE_MAT4;
    acc.count = kJointCount;
    model.accessors.push_back(acc);
    skin.inverseBindMatrices = 0;
  }
  model.skins.push_back(skin);
  const std::string path = dir + "/rig.glb";
  tinygltf::TinyGLTF writer;
  EXPECT_TRUE(writer.WriteGltfSceneToFile(&model, path, true, true, false, true));
  return path;
}

JointNameMap NodeMap() {
  JointNameMap m;
  for (int j = 0; j < kJointCount; ++j) m.joints[j] = "n_" + std::string(kJoints[j].name);
  m.joints[1] = "n_neck.tail";  // the neck node's first child joint: n_pelvis_torso
  m.head_top = "n_neck.head";
  return m;
}

TEST(GltfSkin, JointPositionsFromInverseBindMatrices) {
  const std::string path = WriteSkinnedGlb(TempDir("gltf_skin"));
  const LandmarkSource s = ReadGltfSkinLandmarks(path, NodeMap());
  // IBMs are stored as float: positions are exact to ~1e-6.
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LE((*s.landmarks.centres[j] - Eigen::Vector3d(0.1 * j, -0.2, 1.0 + 0.05 * j)).norm(),
              1e-5)
        << kJoints[j].name;
  }
  EXPECT_LE((*s.landmarks.head_top - Eigen::Vector3d(0.0, -0.2, 1.0)).norm(), 1e-5);
}

TEST(GltfSkin, MalformedRigsAreErrors) {
  const std::string dir = TempDir("gltf_bad");
  ExpectErrorContaining([&] { ReadGltfSkinLandmarks(WriteSkinnedGlb(dir, false), NodeMap()); },
                        "no inverse bind matrices");
  ExpectErrorContaining([&] { ReadGltfSkinLandmarks(WriteSkinnedGlb(dir, true, true), NodeMap()); },
                        "singular");
  JointNameMap bad = NodeMap();
  bad.joints[0] = "nobody";
  ExpectErrorContaining([&] { ReadGltfSkinLandmarks(WriteSkinnedGlb(dir), bad); },
                        "no joint node 'nobody'");
  const std::string junk = dir + "/junk.glb";
  std::ofstream(junk) << "not a glb";
  ExpectErrorContaining([&] { ReadGltfSkinLandmarks(junk, NodeMap()); }, "cannot read glTF");
  ExpectErrorContaining([&] { ReadLandmarks(dir + "/x.txt", ""); }, "expected landmarks as");
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// Inches and feet through the one units table (core/units.h).
TEST(InputFrame, InchesAndFeet) {
  EXPECT_DOUBLE_EQ(MakeInputFrame("in", "z", "x").metres_per_unit, 0.0254);
  EXPECT_DOUBLE_EQ(MakeInputFrame("ft", "z", "x").metres_per_unit, 0.3048);
}

// Unit names in any case, as C3D and TRC writers spell them (core/units.h).
TEST(InputFrame, UnitsInAnyCase) {
  EXPECT_DOUBLE_EQ(MakeInputFrame("MM", "z", "x").metres_per_unit, 0.001);
  EXPECT_DOUBLE_EQ(MakeInputFrame("In", "z", "x").metres_per_unit, 0.0254);
  const LandmarkSource s =
      ParseLandmarksYaml("l.yaml", "units: CM\nup: y\nfront: z\n" + AllJointsYaml());
  EXPECT_DOUBLE_EQ(MakeInputFrame(*s.units, *s.up, *s.front).metres_per_unit, 0.01);
}

// A note listing a mesh's parts spans several lines: every line is written as a comment, so
// the file reads back (issue 25: `unknown key 'part 2'`).
TEST(LandmarksYaml, MultiLineCommentsStayComments) {
  JointLandmarks l;
  for (auto& c : l.centres) c = Eigen::Vector3d(0.1, 0.2, 0.3);
  const std::string text = LandmarksYaml(
      l, "m", "z", "x", {"mesh.obj: 3 separate parts:\n  part 2: eye\n  part 3: eye"});
  EXPECT_NE(text.find("#   part 2: eye\n"), std::string::npos) << text;
  const LandmarkSource read = ParseLandmarksYaml("l.yaml", text);
  EXPECT_TRUE(read.landmarks.centres[0]);
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// The frame of a landmarks file as up/front (the flags' spelling) or as the `axes:` block of
// DH models and joint maps: the same frame either way, and never both.
TEST(LandmarksYaml, FrameAsUpFrontOrAxesBlock) {
  const LandmarkSource a = ParseLandmarksYaml("a.yaml", "up: y\nfront: z\n" + AllJointsYaml());
  const LandmarkSource b = ParseLandmarksYaml(
      "b.yaml", "axes: {x: lateral, y: vertical, z: frontal}\n" + AllJointsYaml());
  const LandmarkSource c =
      ParseLandmarksYaml("c.yaml", "axes: {frontal: -x, lateral: z, up: y}\n" + AllJointsYaml());
  EXPECT_EQ(b.up, a.up);
  EXPECT_EQ(b.front, a.front);
  EXPECT_EQ(c.up, "y");
  EXPECT_EQ(c.front, "-x");
  EXPECT_EQ(MakeInputFrame("m", *b.up, *b.front).scan_from_input,
            MakeInputFrame("m", *a.up, *a.front).scan_from_input);
  ExpectErrorContaining(
      [] {
        ParseLandmarksYaml(
            "l.yaml", "up: y\naxes: {x: lateral, y: vertical, z: frontal}\n" + AllJointsYaml());
      },
      "not both");
  ExpectErrorContaining(
      [] {
        ParseLandmarksYaml("l.yaml",
                           "axes: {x: lateral, y: vertical, z: lateral}\n" + AllJointsYaml());
      },
      "used twice");
}

// InputAxisAlong prints a frame as the flags spell it (the inverse of MakeInputFrame).
TEST(InputFrame, PrintsUpAndFrontAsTheFlags) {
  for (const char* up : {"x", "-x", "y", "-y", "z", "-z"}) {
    for (const char* front : {"x", "-x", "y", "-y", "z", "-z"}) {
      if (std::string(up).back() == std::string(front).back()) continue;
      const InputFrame f = MakeInputFrame("cm", up, front);
      EXPECT_EQ(InputAxisAlong(f, 2), up);
      EXPECT_EQ(InputAxisAlong(f, 0), front);
    }
  }
}

}  // namespace
}  // namespace mannequin
