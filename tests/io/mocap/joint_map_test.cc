#include "io/mocap/joint_map.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "io/mocap/mocap_file.h"
#include "retarget/mocap_control_points.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// Control point by canonical name at a step.
Eigen::Vector3d At(const MocapControlPoints& points, int step, const char* name) {
  return points.series.At(step, *ControlPointNumber(name));
}

std::vector<int> AllFrames(const MocapRecording& rec) {
  std::vector<int> frames;
  for (int f = 0; f < rec.frame_count; ++f) frames.push_back(f);
  return frames;
}

// A map whose 14 joints are markers J1..J14 and whose offset points are all given in the
// three-point frame of markers A, B, C.
std::string SyntheticMap(const std::string& axes) {
  std::string yaml = "units: mm\naxes: " + axes + "\npoints:\n";
  for (int i = 1; i <= kJointCount; ++i) {
    yaml += "  " + std::string(ControlPointName(i)) + ": J" + std::to_string(i) + "\n";
  }
  for (int i = kJointCount + 1; i <= kControlPointCount; ++i) {
    yaml += "  " + std::string(ControlPointName(i)) +
            ": {at: {mean: [A, B]}, frame: [A, B, C], offset: [0.01, 0.1, -0.05]}\n";
  }
  return yaml;
}

MocapRecording SyntheticRecording(int frames) {
  MocapRecording rec;
  rec.format = "c3d";
  rec.metres_per_unit = 0.001;
  rec.units = "mm";
  for (int i = 1; i <= kJointCount; ++i) rec.labels.push_back("J" + std::to_string(i));
  rec.labels.insert(rec.labels.end(), {"A", "B", "C"});
  rec.Allocate(frames);
  const Eigen::Vector3d a(0, 0, 0), b(400, 0, 0), c(100, 50, 0);  // mm
  for (int f = 0; f < frames; ++f) {
    // A rigid motion of the three markers: rotation about a tilted axis plus a drift.
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(0.3 * f, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(10.0 * f, -5.0 * f, 900.0);
    for (int i = 0; i < kJointCount; ++i) rec.positions[rec.Index(f, i)] = Eigen::Vector3d(i, 0, 0);
    rec.positions[rec.Index(f, kJointCount)] = r * a + t;
    rec.positions[rec.Index(f, kJointCount + 1)] = r * b + t;
    rec.positions[rec.Index(f, kJointCount + 2)] = r * c + t;
  }
  return rec;
}

TEST(JointMap, OffsetPointsMoveRigidlyWithTheirFrame) {
  const MocapJointMap map =
      ParseJointMap("synthetic.yaml", SyntheticMap("{frontal: x, lateral: y, up: z}"));
  const MocapRecording rec = SyntheticRecording(6);
  const MocapOrientation file_axes;  // identity: the synthetic joints give no heading
  const MocapControlPoints points = ComputeMocapControlPoints(rec, map, AllFrames(rec), file_axes);
  // Known answer at frame 0 (identity pose): mean(A, B) = (0.2, 0, 0.9) m, e1 = +x,
  // e2 = +y (towards C), e3 = +z; offset (0.01, 0.1, -0.05) m.
  EXPECT_LT((At(points, 0, "torso") - Eigen::Vector3d(0.21, 0.1, 0.85)).norm(), 1e-12);
  for (int f = 1; f < rec.frame_count; ++f) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(0.3 * f, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(0.010 * f, -0.005 * f, 0.0);
    const Eigen::Vector3d expected =
        r * (At(points, 0, "torso") - Eigen::Vector3d(0, 0, 0.9)) + Eigen::Vector3d(0, 0, 0.9) + t;
    // Exact in exact arithmetic; 1e-12 m covers the rounding of a few dozen operations.
    EXPECT_LT((At(points, f, "pelvis") - expected).norm(), 1e-12) << f;
  }
}

// A standing subject in scan axes (metres): +x frontal, +y to the left, +z up.
Eigen::Vector3d StandingJoint(int number) {
  const std::string name(ControlPointName(number));
  const double side = name.rfind("left_", 0) == 0 ? 1.0 : name.rfind("right_", 0) == 0 ? -1.0 : 0;
  auto is = [&](const char* joint) { return name.find(joint) != std::string::npos; };
  if (is("shoulder")) return {0.0, 0.2 * side, 1.45};
  if (is("elbow")) return {0.0, 0.25 * side, 1.15};
  if (is("wrist")) return {0.05, 0.25 * side, 0.9};
  if (is("hip")) return {0.0, 0.1 * side, 0.95};
  if (is("knee")) return {0.02, 0.1 * side, 0.5};
  if (is("ankle")) return {0.0, 0.1 * side, 0.08};
  return name == "neck" ? Eigen::Vector3d(0, 0, 1.5) : Eigen::Vector3d(0, 0, 1.0);
}

// The standing subject in a lab's axes: source = source_from_scan * scan, in mm, facing
// `heading` (radians about up from the lab's frontal axis), walking `walk_mm` per frame.
MocapRecording StandingRecording(const Eigen::Matrix3d& source_from_scan, double heading,
                                 int frames, double walk_mm) {
  MocapRecording rec = SyntheticRecording(frames);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).matrix();
  for (int f = 0; f < frames; ++f) {
    for (int n = 1; n <= kControlPointCount; ++n) {
      if (n > kJointCount) break;
      const Eigen::Vector3d scan = 1000.0 * StandingJoint(n) + Eigen::Vector3d(walk_mm * f, 0, 0);
      rec.positions[rec.Index(f, n - 1)] = source_from_scan * (turn * scan);
    }
    for (int k = 0; k < 3; ++k) {  // A, B, C: keep them rigid with the subject
      const std::size_t i = rec.Index(f, kJointCount + k);
      rec.positions[i] =
          source_from_scan * (turn * (rec.positions[i] - Eigen::Vector3d(0, 0, 900)));
    }
  }
  return rec;
}

TEST(JointMap, VerticalAndHeadingComeFromTheData) {
  const MocapJointMap map =
      ParseJointMap("any_axes.yaml", SyntheticMap("{frontal: x, lateral: y, up: z}"));
  // +Z up facing +X (the scan's own axes) against a +Y-up lab facing -Z, turned 30 degrees.
  const MocapRecording z_up = StandingRecording(Eigen::Matrix3d::Identity(), 0.0, 3, 0.0);
  Eigen::Matrix3d y_up;  // scan x -> lab -z, scan y -> lab -x, scan z -> lab +y
  y_up << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  const MocapRecording rotated = StandingRecording(y_up, 30.0 * std::numbers::pi / 180.0, 3, 0.0);
  const MocapControlPoints a = ComputeMocapControlPoints(z_up, map, AllFrames(z_up));
  const MocapControlPoints b = ComputeMocapControlPoints(rotated, map, AllFrames(rotated));
  EXPECT_TRUE(a.orientation.warnings.empty());
  ASSERT_EQ(b.orientation.warnings.size(), 1u);  // the declared axes contradict the +Y-up lab
  EXPECT_NE(b.orientation.warnings[0].find("declares up +z"), std::string::npos);
  EXPECT_NE(b.orientation.warnings[0].find("the data give +y"), std::string::npos);
  EXPECT_TRUE(b.orientation.up_on_axis);
  for (int n = 1; n <= kJointCount; ++n) {
    // The same control points, to rounding (1e-9 m), wherever the lab's axes point.
    EXPECT_LT((a.series.At(0, n) - StandingJoint(n)).norm(), 1e-9) << ControlPointName(n);
    EXPECT_LT((b.series.At(0, n) - StandingJoint(n)).norm(), 1e-9) << ControlPointName(n);
  }
}

TEST(JointMap, AWalkFacesItsProgression) {
  // Walking 2 m along the lab's -Y (10 mm per frame, 200 frames) with +Z up.
  const MocapJointMap map =
      ParseJointMap("walk.yaml", SyntheticMap("{frontal: x, lateral: y, up: z}"));
  const Eigen::Matrix3d facing_minus_y =
      Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).matrix();
  const MocapRecording rec = StandingRecording(facing_minus_y, 0.0, 200, 10.0);
  const MocapControlPoints points = ComputeMocapControlPoints(rec, map, {0, 199});
  EXPECT_EQ(points.orientation.heading_from, "progression");
  const Eigen::Vector3d travel = At(points, 1, "pelvis_torso") - At(points, 0, "pelvis_torso");
  EXPECT_NEAR(travel.x(), 1.99, 1e-9);
  EXPECT_NEAR(travel.y(), 0.0, 1e-9);
}

TEST(JointMap, DegenerateHeadingNamesThePoints) {
  std::string yaml = SyntheticMap("{frontal: x, lateral: y, up: z}");
  yaml.replace(yaml.find("left_hip: J10"), 13, "left_hip: J9");  // both hips on one marker
  const MocapJointMap map = ParseJointMap("coincident.yaml", yaml);
  const MocapRecording rec = StandingRecording(Eigen::Matrix3d::Identity(), 0.0, 2, 0.0);
  try {
    ComputeMocapControlPoints(rec, map, {0});
    ADD_FAILURE() << "no error for coincident hips";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("degenerate"), std::string::npos) << what;
    EXPECT_NE(what.find("right_hip (J9) -> left_hip (J9)"), std::string::npos) << what;
  }
}

// Labels as labs write them: a subject prefix or namespace, another case, a number suffix;
// the rule that matched is told, and an ambiguous label matches nothing.
TEST(JointMapLabels, MatchIgnoringCasePrefixesAndNumbersInThatOrder) {
  MocapRecording rec;
  rec.labels = {"Jane:C7", "mixamorig:Hips_01", "lasi", "T10", "A:STRN", "B:STRN", "t10"};
  auto rule = [&](const char* name) {
    const auto match = MatchLabel(rec, name);
    return match ? std::string(LabelRuleName(match->rule)) + " " + rec.labels[match->index]
                 : std::string("none");
  };
  EXPECT_EQ(rule("T10"), "exact T10");
  EXPECT_EQ(rule("LASI"), "case-insensitive lasi");
  EXPECT_EQ(rule("C7"), "prefix/namespace ignored Jane:C7");
  EXPECT_EQ(rule("Hips"), "prefix/namespace and number suffix ignored mixamorig:Hips_01");
  EXPECT_EQ(rule("STRN"), "none");  // two subjects' STRN: ambiguous
  EXPECT_EQ(rule("RASI"), "none");
  // Malformed names match nothing and do not crash.
  for (const char* odd : {"", ":", "_01", "|", "a:b:"}) EXPECT_EQ(rule(odd), "none") << odd;
}

// A missing label names every one at once, each with the nearest labels of the file, and a
// map's synonyms are tried when the label itself is absent.
TEST(JointMapLabels, EveryMissingLabelListedWithSuggestionsAndSynonymsTried) {
  std::string yaml = SyntheticMap("{frontal: x, lateral: y, up: z}");
  yaml.replace(yaml.find("points:"), 7, "synonyms: {J5: [X5, Y5]}\npoints:");
  const MocapJointMap map = ParseJointMap("syn.yaml", yaml);
  MocapRecording rec = SyntheticRecording(2);
  rec.labels[4] = "Y5";             // J5 through its second synonym
  rec.labels[0] = "Subject:J01";    // J1: prefix and the number is another
  rec.labels[2] = "Subject:Q3";     // J3 gone; nothing close
  rec.labels[12] = "Subject:J13x";  // J13: one edit away
  const auto j5 = MatchLabel(rec, map, "J5");
  ASSERT_TRUE(j5);
  EXPECT_EQ(j5->index, 4);
  EXPECT_EQ(j5->rule, LabelRule::kSynonym);
  const std::vector<std::string> missing = MissingLabels(map, rec);
  ASSERT_EQ(missing.size(), 3u) << ::testing::PrintToString(missing);
  EXPECT_EQ(missing[0].rfind("neck <- J1", 0), 0u) << missing[0];
  EXPECT_NE(missing[2].find("did you mean Subject:J13x"), std::string::npos) << missing[2];
  try {
    ComputeMocapControlPoints(rec, map, {0});
    ADD_FAILURE();
  } catch (const Error& e) {
    for (const char* needle : {"3 label(s)", "J1", "J3", "J13", "Subject:J13x"}) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  // Malformed synonyms are refused.
  std::string bad = yaml;
  bad.replace(bad.find("{J5: [X5, Y5]}"), 14, "{J5: []}");
  EXPECT_THROW(ParseJointMap("bad.yaml", bad), Error);
  bad.replace(bad.find("{J5: []}"), 8, "{J5: {a: b}}");
  EXPECT_THROW(ParseJointMap("bad.yaml", bad), Error);
}

TEST(JointMap, RejectsBadMaps) {
  auto expect_error = [](const std::string& yaml, const std::string& needle) {
    try {
      ParseJointMap("bad.yaml", yaml);
      ADD_FAILURE() << "no error, expected '" << needle << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string good = SyntheticMap("{frontal: x, lateral: y, up: z}");
  EXPECT_NO_THROW(ParseJointMap("good.yaml", good));
  expect_error(SyntheticMap("{frontal: x, lateral: x, up: z}"), "different");
  expect_error(SyntheticMap("{frontal: x, lateral: -y, up: z}"), "mirror");
  std::string missing = good;
  missing.erase(missing.find("  neck: J1\n"), 11);
  expect_error(missing, "'neck' is not mapped");
  std::string unknown = good;
  unknown.replace(unknown.find("units: mm"), 9, "unit: mm");
  expect_error(unknown, "unknown key 'unit'");
  // yaml-cpp keeps both entries of a repeated key; the map must not pick one silently.
  std::string repeated = good;
  repeated.replace(repeated.find("units: mm"), 9, "units: mm\nunits: cm");
  expect_error(repeated, "duplicate key 'units'");
  std::string cycle = good;
  cycle.replace(cycle.find("  neck: J1\n"), 11, "  neck: {control_point: pelvis_torso}\n");
  cycle.replace(cycle.find("  pelvis_torso: J2\n"), 19, "  pelvis_torso: {control_point: neck}\n");
  expect_error(cycle, "refers back");
  std::string weights = good;
  weights.replace(weights.find("  neck: J1\n"), 11, "  neck: {weights: {J1: 0.5, J3: 0.6}}\n");
  expect_error(weights, "sum to 1");
  expect_error("axes: [", "bad.yaml");
  // The map language's computed points, parameters, chords and Davis hips.
  auto with_neck = [&](const std::string& neck, const std::string& extra = "") {
    std::string yaml = good;
    yaml.replace(yaml.find("  neck: J1\n"), 11, "  neck: " + neck + "\n");
    return extra + yaml;
  };
  expect_error(with_neck("{chord: [J1, J2], distance: 0.05}"), "three points");
  expect_error(with_neck("{chord: [J1, J2, J3]}"), "needs a 'distance'");
  expect_error(with_neck("{chord: [J1, J2, J3], distance: 0.5*width}"),
               "'width' is used but not declared");
  expect_error(with_neck("{chord: [J1, J2, J3], distance: 0.5*}"), "parameter name");
  expect_error(with_neck("{chord: [J1, J2, J3], distance: 0.05 width}"), "expected + or -");
  expect_error(with_neck("{davis_hip: middle, pelvis: [J1, J2, J3, J4], leg_length: 0.9}"),
               "left or right");
  expect_error(with_neck("{davis_hip: left, pelvis: [J1, J2], leg_length: 0.9}"), "pelvis:");
  expect_error(with_neck("{mean: [J1, J2], distance: 0.1}"), "'distance' goes with 'chord'");
  expect_error(with_neck("p", "computed:\n  p: {mean: [q, J1]}\n  q: {mean: [p, J2]}\n"),
               "refers back");
  expect_error(with_neck("J1", "computed:\n  torso: J2\n"), "control point's name");
  expect_error(with_neck("J1", "parameters:\n  w: {file: [KneeWidth], unit: mm}\n"),
               "unknown key 'unit'");
  expect_error(with_neck("J1", "orientation:\n  up: [J1]\n"), "[FROM, TO]");
  EXPECT_NO_THROW(ParseJointMap(
      "lengths.yaml", with_neck("{chord: [J1, J2, J3], distance: 0.5*w - 0.002 + 2*w}",
                                "parameters:\n  w: {file: [KneeWidth], default: 0.1}\n")));
}

// Shipped maps on the real files: every control point computable, in metres and scan axes
// (+x frontal, +y to the left, +z up), so left is at larger y, and up at larger z.
struct ShippedCase {
  const char* map;
  const char* data;
};

class ShippedMap : public ::testing::TestWithParam<ShippedCase> {};

TEST_P(ShippedMap, GivesAnatomicalControlPointsInScanAxes) {
  const std::string data = testing::SharedDataPath(GetParam().data);
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const MocapJointMap map = ReadJointMap(testing::MapPath(GetParam().map));
  const MocapRecording rec = ReadMocapFile(data);
  const MocapControlPoints points = ComputeMocapControlPoints(rec, map, {0});
  EXPECT_EQ(points.MissingCount(), 0);
  auto p = [&](const char* name) { return At(points, 0, name); };
  for (const char* side : {"right", "left"}) {
    const std::string s = side;
    auto q = [&](const std::string& joint) { return p((s + "_" + joint).c_str()); };
    // Thigh, shank 0.3-0.5 m; upper arm 0.2-0.4 m; forearm 0.15-0.35 m.
    EXPECT_GT((q("hip") - q("knee")).norm(), 0.3) << s;
    EXPECT_LT((q("hip") - q("knee")).norm(), 0.5) << s;
    EXPECT_GT((q("knee") - q("ankle")).norm(), 0.3) << s;
    EXPECT_LT((q("knee") - q("ankle")).norm(), 0.5) << s;
    EXPECT_GT((q("shoulder") - q("elbow")).norm(), 0.2) << s;
    EXPECT_LT((q("shoulder") - q("elbow")).norm(), 0.4) << s;
    EXPECT_GT((q("elbow") - q("wrist")).norm(), 0.15) << s;
    EXPECT_LT((q("elbow") - q("wrist")).norm(), 0.35) << s;
    // Standing: hip over knee over ankle; the neck above the shoulders above the hips.
    EXPECT_GT(q("hip").z(), q("knee").z() + 0.25) << s;
    EXPECT_GT(q("knee").z(), q("ankle").z() + 0.25) << s;
    EXPECT_GT(q("shoulder").z(), q("hip").z() + 0.3) << s;
    EXPECT_GT(p("neck").z(), q("shoulder").z() - 0.02) << s;
  }
  // Left of right, 10-40 cm apart at the hips and shoulders (the axes are declared right).
  EXPECT_GT(p("left_hip").y() - p("right_hip").y(), 0.1);
  EXPECT_LT(p("left_hip").y() - p("right_hip").y(), 0.3);
  EXPECT_GT(p("left_shoulder").y() - p("right_shoulder").y(), 0.2);
  EXPECT_LT(p("left_shoulder").y() - p("right_shoulder").y(), 0.5);
  EXPECT_GT(p("pelvis_torso").z(), 0.5 * (p("left_hip").z() + p("right_hip").z()));
  EXPECT_LT(p("pelvis_torso").z(), p("neck").z());
  // Every offset point lies at least 4 cm off the line of its group's end joints (SPEC 3).
  for (const GroupSpec& group : kGroups) {
    const Eigen::Vector3d a = points.series.At(0, group.control_points[0]);
    const Eigen::Vector3d b = points.series.At(0, group.control_points[1]);
    const Eigen::Vector3d c = points.series.At(0, group.control_points[2]);
    const double off_line = (c - a).cross((b - a).normalized()).norm();
    EXPECT_GT(off_line, 0.04) << group.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    RealData, ShippedMap,
    ::testing::Values(ShippedCase{"vicon_plugin_gait.yaml", "btk/PiG_Calibration-FlatFoot-One.c3d"},
                      ShippedCase{"vicon_plugin_gait.yaml", "btk/PiG_Motion-FlatFoot-Full.c3d"},
                      ShippedCase{"plugin_gait_markers.yaml",
                                  "btk/PiG_Calibration-FlatFoot-One.c3d"},
                      ShippedCase{"plugin_gait_markers.yaml", "btk/PiG_Motion-FlatFoot-Full.c3d"},
                      ShippedCase{"cmu_bvh.yaml", "cmu/131_01.bvh"},
                      ShippedCase{"opensim_trc.yaml", "opensim/subject01_static.trc"},
                      ShippedCase{"opensim_trc.yaml", "opensim/subject01_walk1.trc"}));

// The BVH map's offset points are fixed in a joint's frame: over the whole walk they keep
// their distances to the group's two end joints (rigid with the segment), to rounding.
TEST(ShippedMapCmu, OffsetPointsMoveRigidlyWithTheirGroup) {
  const std::string data = testing::SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const MocapJointMap map = ReadJointMap(testing::MapPath("cmu_bvh.yaml"));
  const MocapRecording rec = ReadMocapFile(data);
  const MocapControlPoints points = ComputeMocapControlPoints(rec, map, AllFrames(rec));
  for (const GroupSpec& group : kGroups) {
    if (group.name == "torso") continue;  // the BVH spine bends: not one rigid segment
    const auto distances = [&](int step) {
      const Eigen::Vector3d c = points.series.At(step, group.control_points[2]);
      return Eigen::Vector2d((c - points.series.At(step, group.control_points[0])).norm(),
                             (c - points.series.At(step, group.control_points[1])).norm());
    };
    const Eigen::Vector2d first = distances(0);
    for (int step = 1; step < points.series.StepCount(); ++step) {
      // 1e-5 m: the file's 4-decimal degrees leave the rotations exact; rounding only.
      ASSERT_LT((distances(step) - first).norm(), 1e-5) << group.name << " step " << step;
    }
  }
}

// Plug-in Gait's pelvis is one rigid segment: its offset point keeps its distances to the two
// hip centres over the walking trial (float storage: within 0.1 mm).
TEST(ShippedMapPlugInGait, PelvisOffsetMovesRigidlyOverTheWalk) {
  const std::string data = testing::SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const MocapJointMap map = ReadJointMap(testing::MapPath("vicon_plugin_gait.yaml"));
  const MocapRecording rec = ReadMocapFile(data);
  const MocapControlPoints points = ComputeMocapControlPoints(rec, map, AllFrames(rec));
  const double right0 = (At(points, 0, "pelvis") - At(points, 0, "right_hip")).norm();
  const double left0 = (At(points, 0, "pelvis") - At(points, 0, "left_hip")).norm();
  for (int step = 0; step < points.series.StepCount(); ++step) {
    ASSERT_NEAR((At(points, step, "pelvis") - At(points, step, "right_hip")).norm(), right0, 1e-4);
    ASSERT_NEAR((At(points, step, "pelvis") - At(points, step, "left_hip")).norm(), left0, 1e-4);
    // Facing +x while walking: the pelvis offset point is in front of the hip centres.
    ASSERT_GT(At(points, step, "pelvis").x(), At(points, step, "right_hip").x() + 0.05);
  }
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// Plug-in Gait from markers alone against Vicon's own model outputs in the same files (both
// are stored): every frame of both trials, in the files' axes (one orientation for both maps).
struct PigTolerance {
  const char* joint;
  double tolerance_m;  // issue 12: hips 15 mm; knees, ankles, elbows, wrists 10 mm; shoulders 20
};

TEST(ShippedMapPlugInGaitMarkers, MatchesViconModelOutputs) {
  const std::vector<PigTolerance> joints = {{"hip", 0.015},   {"knee", 0.010},
                                            {"ankle", 0.010}, {"elbow", 0.010},
                                            {"wrist", 0.010}, {"shoulder", 0.020}};
  const MocapJointMap markers = ReadJointMap(testing::MapPath("plugin_gait_markers.yaml"));
  const MocapJointMap outputs = ReadJointMap(testing::MapPath("vicon_plugin_gait.yaml"));
  for (const char* trial :
       {"btk/PiG_Calibration-FlatFoot-One.c3d", "btk/PiG_Motion-FlatFoot-Full.c3d"}) {
    const std::string data = testing::SharedDataPath(trial);
    MANNEQUIN_REQUIRE_SHARED_DATA(data);
    const MocapRecording rec = ReadMocapFile(data);
    const MocapOrientation file_axes;  // identity: compare in the file's own axes
    const MocapControlPoints ours =
        ComputeMocapControlPoints(rec, markers, AllFrames(rec), file_axes);
    const MocapControlPoints vicon =
        ComputeMocapControlPoints(rec, outputs, AllFrames(rec), file_axes);
    for (const PigTolerance& joint : joints) {
      for (const char* side : {"left_", "right_"}) {
        const std::string name = side + std::string(joint.joint);
        const int number = *ControlPointNumber(name);
        double worst = 0.0, sum = 0.0;
        int compared = 0;
        for (int step = 0; step < ours.series.StepCount(); ++step) {
          if (ours.IsMissing(step, number) || vicon.IsMissing(step, number)) continue;
          const double e = (ours.series.At(step, number) - vicon.series.At(step, number)).norm();
          worst = std::max(worst, e);
          sum += e;
          ++compared;
        }
        // Most of the walk has every marker: at least 80 % of the frames are compared.
        EXPECT_GE(compared, 0.8 * rec.frame_count) << trial << " " << name;
        EXPECT_LT(worst, joint.tolerance_m) << trial << " " << name;
        // What the map achieves: the 14 mm default markers vs the trials' 16 mm leave 1 mm
        // (Davis' (AT + r) term and the chords' r); 1.5 mm guards the formulas.
        EXPECT_LT(worst, 0.0015) << trial << " " << name;
        std::cout << trial << " " << name << ": mean " << 1000 * sum / std::max(1, compared)
                  << " mm, max " << 1000 * worst << " mm over " << compared << " frames\n";
      }
    }
  }
}

// A TRC of the same markers holds no subject measurements: the map's defaults stand in (a
// 900 mm leg, 105 mm knees, ...), every control point is computed, and the joint centres stay
// within 20 mm of Vicon's (the defaults are not this subject's measurements).
TEST(ShippedMapPlugInGaitMarkers, WorksWithoutSubjectParameters) {
  const std::string data = testing::SharedDataPath("btk/PiG_Calibration-FlatFoot-One.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  MocapRecording rec = ReadMocapFile(data);
  ASSERT_GT(rec.subject_parameters.count("LKNEEWIDTH"), 0u);
  EXPECT_DOUBLE_EQ(rec.subject_parameters.at("LKNEEWIDTH"), 110.0);
  rec.format = "trc";
  rec.subject_parameters.clear();
  const MocapJointMap markers = ReadJointMap(testing::MapPath("plugin_gait_markers.yaml"));
  const MocapJointMap outputs = ReadJointMap(testing::MapPath("vicon_plugin_gait.yaml"));
  const MocapOrientation file_axes;
  const MocapControlPoints ours = ComputeMocapControlPoints(rec, markers, {0}, file_axes);
  rec.format = "c3d";
  const MocapControlPoints vicon = ComputeMocapControlPoints(rec, outputs, {0}, file_axes);
  EXPECT_EQ(ours.MissingCount(), 0);
  for (int n = 1; n <= kJointCount; ++n) {
    EXPECT_LT((ours.series.At(0, n) - vicon.series.At(0, n)).norm(), 0.02) << ControlPointName(n);
  }
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// A joint map's `axes:` in SPEC 5's direction (file axis: scan axis, as DH models) and in the
// older scan -> file spelling read the same axes (io/yaml/axes_block.h).
TEST(JointMap, AxesInEitherSpellingReadTheSame) {
  const struct {
    const char* spec;
    const char* older;
  } pairs[] = {{"{x: lateral, y: vertical, z: frontal}", "{frontal: z, lateral: x, up: y}"},
               {"{x: frontal, y: vertical, z: -lateral}", "{frontal: x, lateral: -z, up: y}"},
               {"{x: frontal, y: lateral, z: vertical}", "{frontal: x, lateral: y, up: z}"}};
  for (const auto& p : pairs) {
    const MocapJointMap a = ParseJointMap("a.yaml", SyntheticMap(p.spec));
    const MocapJointMap b = ParseJointMap("b.yaml", SyntheticMap(p.older));
    ASSERT_TRUE(a.scan_from_source && b.scan_from_source) << p.spec;
    EXPECT_EQ(*a.scan_from_source, *b.scan_from_source) << p.spec;
  }
  // The shipped CMU map: frontal = file z, lateral = file x, up = file y, as before.
  const MocapJointMap cmu = ReadJointMap(testing::MapPath("cmu_bvh.yaml"));
  ASSERT_TRUE(cmu.scan_from_source);
  Eigen::Matrix3d cmu_axes;
  cmu_axes << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_EQ(*cmu.scan_from_source, cmu_axes);
}

TEST(JointMap, MalformedAxesNameTheKey) {
  try {
    ParseJointMap("bad.yaml", SyntheticMap("{x: lateral, y: up, z: frontal}"));
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "bad.yaml");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().field, "axes.y");
  }
}

}  // namespace
}  // namespace mannequin
