// MocapJointMap::Check on declared axes built in code (the YAML reader checks its own through
// io/yaml/axes_block.h): a right-handed signed permutation or an Error naming the map.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "retarget/mocap_control_points.h"

namespace mannequin {
namespace {

using ::testing::HasSubstr;

std::string CheckProblem(const Eigen::Matrix3d& scan_from_source) {
  MocapJointMap map;
  map.name = "code.yaml";
  map.scan_from_source = scan_from_source;
  try {
    map.Check();
  } catch (const Error& e) {
    return e.where().file + " " + e.where().field + ": " + e.problem();
  }
  return "";
}

TEST(MocapJointMapAxes, RightHandedSignedPermutationsOnly) {
  Eigen::Matrix3d cmu;  // frontal = z, lateral = x, up = y
  cmu << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Eigen::Matrix3d mirrored = cmu;
  mirrored.row(1) *= -1.0;
  Eigen::Matrix3d twice = cmu;
  twice.row(1) = twice.row(0);
  Eigen::Matrix3d tilted = Eigen::Matrix3d::Identity();
  tilted(0, 1) = 0.5;
  // Every other check of an empty map is about points: only the axes' messages are asked.
  EXPECT_THAT(CheckProblem(cmu), ::testing::Not(HasSubstr("axes:")));
  EXPECT_THAT(CheckProblem(mirrored),
              HasSubstr("code.yaml axes: frontal, lateral (to the subject's left)"));
  EXPECT_THAT(CheckProblem(twice), HasSubstr("code.yaml axes: frontal, lateral and up must"));
  EXPECT_THAT(CheckProblem(tilted), HasSubstr("three different source axes"));
}

}  // namespace
}  // namespace mannequin
