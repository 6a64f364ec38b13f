// Issue 25's bars for joint centres estimated on a body without a skeleton, against the body's
// own joints, compared free of posture: each limb link (shoulder-elbow, elbow-wrist, knee-ankle)
// by its length, within 3 cm; the core joints (neck, pelvis_torso, shoulders, hips) after the
// rigid fit of the estimated core onto the true one, shoulders within 4 cm, the rest within 6.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "tests/app/segment_checks.h"

namespace mannequin::testing {

using JointPoints = std::array<Eigen::Vector3d, kJointCount>;

inline constexpr double kLimbLinkBar = 0.03;   // m, issue 25
inline constexpr double kShoulderBar = 0.04;   // m, after the rigid fit of the core
inline constexpr double kCoreJointBar = 0.06;  // m: neck, pelvis_torso, hips
inline constexpr std::array<int, 6> kCoreJoints = {kNeckJoint,          kPelvisTorsoJoint,
                                                   kRightShoulderJoint, kLeftShoulderJoint,
                                                   kRightHipJoint,      kLeftHipJoint};

// The landmarks of segment's JSON report, by joint (scan axes, metres, neutral posture).
inline JointPoints ReportLandmarks(const nlohmann::json& report) {
  JointPoints out;
  for (int j = 0; j < kJointCount; ++j) out[j] = Vec(report["joints"][j]["landmark"]);
  return out;
}

struct BarFigures {
  std::array<std::array<double, 3>, kSideCount> link_error{};  // m, estimated - true
  std::array<double, kJointCount> core_error{};                // m, after the rigid fit
};

// The figures, and a failure for each one over its bar, `what` naming the body. A joint in
// `excused` (a body's own joint that is no anatomical centre, the test says why) is measured
// and printed but not held to its bar, nor are the limb links it ends.
inline BarFigures ExpectWithinIssueBars(const JointPoints& estimated, const JointPoints& truth,
                                        const std::string& what,
                                        const std::vector<int>& excused = {}) {
  auto held = [&](int j) { return std::find(excused.begin(), excused.end(), j) == excused.end(); };
  BarFigures figures;
  for (int side = 0; side < kSideCount; ++side) {
    const std::array<std::pair<int, int>, 3> links = {
        std::pair{kShoulderJoints[side], kElbowJoints[side]},
        std::pair{kElbowJoints[side], kWristJoints[side]},
        std::pair{kKneeJoints[side], kAnkleJoints[side]}};
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = links[k];
      const double error = (estimated[a] - estimated[b]).norm() - (truth[a] - truth[b]).norm();
      figures.link_error[side][k] = error;
      if (held(a) && held(b)) {
        EXPECT_LE(std::abs(error), kLimbLinkBar)
            << what << ": " << kJoints[a].name << " - " << kJoints[b].name << " link";
      }
    }
  }
  Eigen::Matrix<double, 3, kCoreJoints.size()> from, to;
  for (std::size_t k = 0; k < kCoreJoints.size(); ++k) {
    from.col(k) = estimated[kCoreJoints[k]];
    to.col(k) = truth[kCoreJoints[k]];
  }
  const Eigen::Matrix4d true_from_estimated = Eigen::umeyama(from, to, false);
  for (std::size_t k = 0; k < kCoreJoints.size(); ++k) {
    const int j = kCoreJoints[k];
    const Eigen::Vector3d fitted =
        (true_from_estimated * estimated[j].homogeneous()).template head<3>();
    figures.core_error[j] = (fitted - truth[j]).norm();
    const bool shoulder = j == kRightShoulderJoint || j == kLeftShoulderJoint;
    if (held(j)) {
      EXPECT_LE(figures.core_error[j], shoulder ? kShoulderBar : kCoreJointBar)
          << what << ": " << kJoints[j].name << " after the rigid fit of the core";
    }
  }
  if (std::getenv("MANNEQUIN_PRINT_BARS")) {
    std::printf("%s: links (cm) R %+.1f %+.1f %+.1f L %+.1f %+.1f %+.1f; core (cm)", what.c_str(),
                100 * figures.link_error[0][0], 100 * figures.link_error[0][1],
                100 * figures.link_error[0][2], 100 * figures.link_error[1][0],
                100 * figures.link_error[1][1], 100 * figures.link_error[1][2]);
    for (int j : kCoreJoints)
      std::printf(" %s %.1f", kJoints[j].name.data(), 100 * figures.core_error[j]);
    std::printf("\n");
  }
  return figures;
}

}  // namespace mannequin::testing
