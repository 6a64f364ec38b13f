#include "io/config/joint_centres_file.h"

#include <gtest/gtest.h>

#include <string>

#include "body/body_model.h"
#include "core/error.h"

namespace mannequin {
namespace {

MannequinJoints Sample() {
  MannequinJoints j;
  j.spine_base = {0, 0, 0.90427};
  for (int k = 0; k < kJointCount; ++k) {
    j.joint_centres[k] = {0.1 * k, -0.174903 + k, 1.0 / 3.0 + k};
    j.edge_centroids[k] = j.joint_centres[k] + Eigen::Vector3d(0.03, 1e-17, -2.5e-9);
  }
  j.neutral_control_points = NeutralControlPoints(j.joint_centres);
  return j;
}

TEST(JointCentresFile, RoundTripsEveryDoubleExactly) {
  const MannequinJoints j = Sample();
  const MannequinJoints back = ParseJointCentresFile("joints.yaml", FormatJointCentresFile(j));
  EXPECT_EQ(back.spine_base, j.spine_base);
  for (int k = 0; k < kJointCount; ++k) {
    EXPECT_EQ(back.joint_centres[k], j.joint_centres[k]) << k;
    EXPECT_EQ(back.edge_centroids[k], j.edge_centroids[k]) << k;
  }
  for (int k = 0; k < kControlPointCount; ++k) {
    EXPECT_EQ(back.neutral_control_points[k], j.neutral_control_points[k]) << k;
  }
}

// Replaces the first occurrence of `from` in the formatted sample by `to`, parses, and returns
// the error message ("" when it parsed).
std::string ErrorAfter(const std::string& from, const std::string& to) {
  std::string text = FormatJointCentresFile(Sample());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    ParseJointCentresFile("joints.yaml", text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(JointCentresFile, RejectsMalformedInput) {
  {
    const std::string e = ErrorAfter("units: m", "units: m\nscale: 2");
    EXPECT_NE(e.find("unknown key 'scale'"), std::string::npos) << e;
    EXPECT_NE(e.find("joints.yaml:"), std::string::npos) << e;
  }
  EXPECT_NE(ErrorAfter("units: m", "units: mm").find("expected 'm'"), std::string::npos);
  EXPECT_NE(ErrorAfter("units: m\n", "").find("missing 'units'"), std::string::npos);
  EXPECT_NE(ErrorAfter("edge_centroid:", "edge_centre:").find("unknown key 'edge_centre'"),
            std::string::npos);
  EXPECT_NE(ErrorAfter("  neck:", "  nape:").find("unknown joint 'nape'"), std::string::npos);
  {
    std::string text = FormatJointCentresFile(Sample());
    const auto at = text.find("  left_ankle:");
    text.erase(at);
    try {
      ParseJointCentresFile("joints.yaml", text);
      ADD_FAILURE() << "accepted a file without left_ankle";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("missing joints: left_ankle"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NE(
      ErrorAfter("spine_base: [0, 0, 0.90427]", "spine_base: [0, nan, 0.90427]").find("finite"),
      std::string::npos);
  EXPECT_NE(ErrorAfter("spine_base: [0, 0, 0.90427]", "spine_base: [0, x, 0.90427]")
                .find("expected a number"),
            std::string::npos);
  EXPECT_NE(ErrorAfter("spine_base: [0, 0, 0.90427]", "spine_base: [0, 0]").find("[x, y, z]"),
            std::string::npos);
  EXPECT_NE(
      ErrorAfter("joints:\n", "joints:\n  neck: {centre: [0, 0, 1], edge_centroid: [0, 0, 1]}\n")
          .find("duplicate"),
      std::string::npos);
  EXPECT_NE(ErrorAfter("units: m", "units: [m").find("YAML syntax error"), std::string::npos);
}

}  // namespace
}  // namespace mannequin
