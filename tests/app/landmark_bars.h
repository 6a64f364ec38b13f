// Issue 25's bars for joint centres estimated on a body without a skeleton, against the body's
// own joints (a skeleton's points, or a skin's part boundaries known within a band), compared
// free of posture: each limb link (shoulder-elbow, elbow-wrist, knee-ankle)
// by its length, within 3 cm; the core joints (neck, pelvis_torso, shoulders, hips) after the
// rigid fit of the estimated core onto the true one, shoulders within 4 cm, the rest within 6.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <limits>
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

// The limb links of `side` held by length: shoulder-elbow, elbow-wrist, knee-ankle.
inline std::array<std::pair<int, int>, 3> LimbLinks(int side) {
  return {std::pair{kShoulderJoints[side], kElbowJoints[side]},
          std::pair{kElbowJoints[side], kWristJoints[side]},
          std::pair{kKneeJoints[side], kAnkleJoints[side]}};
}

// Where a body's own joints are: each anywhere on the segment from `from` to `to` (a skin's part
// boundary, known only within the band its crossing sides span: body/part_boundaries.h), a
// point when the two are equal (a skeleton's joint).
struct JointBands {
  JointPoints from, to;
};

inline JointBands AtPoints(const JointPoints& truth) { return {truth, truth}; }

// The point of band j at share t in [0, 1].
inline Eigen::Vector3d BandPoint(const JointBands& bands, int j, double t) {
  return bands.from[j] + t * (bands.to[j] - bands.from[j]);
}

// The distance of p from band j's segment.
inline double DistanceToBand(const JointBands& bands, int j, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = bands.to[j] - bands.from[j];
  const double t = d.squaredNorm() > 0.0
                       ? std::clamp((p - bands.from[j]).dot(d) / d.squaredNorm(), 0.0, 1.0)
                       : 0.0;
  return (p - BandPoint(bands, j, t)).norm();
}

// How far `length` lies outside the lengths from band a to band b (0 within), each band sampled
// at 41 points (an error under 1/80 of the wider band, 1.4 mm for the glb's 11 cm wrist band).
inline double LinkError(const JointBands& bands, int a, int b, double length) {
  constexpr int kSamples = 41;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (int u = 0; u < kSamples; ++u) {
    for (int v = 0; v < kSamples; ++v) {
      const double d =
          (BandPoint(bands, a, u / (kSamples - 1.0)) - BandPoint(bands, b, v / (kSamples - 1.0)))
              .norm();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  return length > hi ? length - hi : length < lo ? length - lo : 0.0;
}

// The figures of `estimated` against the body's own joints: each limb link's length outside the
// lengths between its joints' bands; each core joint's distance to its band after the rigid fit
// of the estimated core onto the bands' middles.
inline BarFigures MeasureBars(const JointPoints& estimated, const JointBands& truth) {
  BarFigures figures;
  for (int side = 0; side < kSideCount; ++side) {
    const std::array<std::pair<int, int>, 3> links = LimbLinks(side);
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = links[k];
      figures.link_error[side][k] = LinkError(truth, a, b, (estimated[a] - estimated[b]).norm());
    }
  }
  Eigen::Matrix<double, 3, kCoreJoints.size()> from, to;
  for (std::size_t k = 0; k < kCoreJoints.size(); ++k) {
    from.col(k) = estimated[kCoreJoints[k]];
    to.col(k) = BandPoint(truth, kCoreJoints[k], 0.5);
  }
  const Eigen::Matrix4d true_from_estimated = Eigen::umeyama(from, to, false);
  for (const int j : kCoreJoints) {
    const Eigen::Vector3d fitted =
        (true_from_estimated * estimated[j].homogeneous()).template head<3>();
    figures.core_error[j] = DistanceToBand(truth, j, fitted);
  }
  return figures;
}

// One line of the figures, in cm, when MANNEQUIN_PRINT_BARS is set.
inline void PrintBars(const BarFigures& figures, const std::string& what) {
  if (!std::getenv("MANNEQUIN_PRINT_BARS")) return;
  std::printf("%s: links (cm) R %+.1f %+.1f %+.1f L %+.1f %+.1f %+.1f; core (cm)", what.c_str(),
              100 * figures.link_error[0][0], 100 * figures.link_error[0][1],
              100 * figures.link_error[0][2], 100 * figures.link_error[1][0],
              100 * figures.link_error[1][1], 100 * figures.link_error[1][2]);
  for (int j : kCoreJoints)
    std::printf(" %s %.1f", kJoints[j].name.data(), 100 * figures.core_error[j]);
  std::printf("\n");
}

// The figures (MeasureBars), and a failure for each one over its bar, `what` naming the body
// (no joint is excused: a body's own joint that is no anatomical centre is measured against its
// part boundaries instead).
inline BarFigures ExpectWithinIssueBars(const JointPoints& estimated, const JointBands& truth,
                                        const std::string& what) {
  const BarFigures figures = MeasureBars(estimated, truth);
  for (int side = 0; side < kSideCount; ++side) {
    const std::array<std::pair<int, int>, 3> links = LimbLinks(side);
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = links[k];
      EXPECT_LE(std::abs(figures.link_error[side][k]), kLimbLinkBar)
          << what << ": " << kJoints[a].name << " - " << kJoints[b].name << " link";
    }
  }
  for (const int j : kCoreJoints) {
    const bool shoulder = j == kRightShoulderJoint || j == kLeftShoulderJoint;
    EXPECT_LE(figures.core_error[j], shoulder ? kShoulderBar : kCoreJointBar)
        << what << ": " << kJoints[j].name << " after the rigid fit of the core";
  }
  PrintBars(figures, what);
  return figures;
}

inline BarFigures ExpectWithinIssueBars(const JointPoints& estimated, const JointPoints& truth,
                                        const std::string& what) {
  return ExpectWithinIssueBars(estimated, AtPoints(truth), what);
}

}  // namespace mannequin::testing
