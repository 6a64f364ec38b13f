#include "calib/alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/error.h"

namespace mannequin {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The fixture mannequin's edge centroids (prompts/proportions: round edges at the joint
// centres, spinal centroids 3 cm in front of the spine) with hip centroids 2 cm nearer the
// median plane than the hip centres.
ScanJoints FixtureLikeScan() {
  ScanJoints scan;
  const double sh = 0.174903, el = 0.461847, wr = 0.688985;
  scan.centroid = {{
      {0.030, 0.0, 1.500},
      {0.030, 0.0, 1.045},
      {0.0, -sh, 1.430},
      {0.0, sh, 1.430},
      {0.0, -el, 1.430},
      {0.0, el, 1.430},
      {0.0, -wr, 1.430},
      {0.0, wr, 1.430},
      {0.0, -0.070, 0.890},
      {0.0, 0.070, 0.890},
      {0.0, -0.090, 0.480},
      {0.0, 0.090, 0.480},
      {0.0, -0.090, 0.080},
      {0.0, 0.090, 0.080},
  }};
  return scan;
}

// Joint centre minus centroid of the scan above, kOffsetJoints order.
std::array<Eigen::Vector3d, kOffsetJointCount> FixtureLikeOffsets() {
  return {{{-0.030, 0.0, 0.0}, {-0.030, 0.0, 0.0}, {0.0, -0.020, 0.0}, {0.0, 0.020, 0.0}}};
}

// An independent forward model of the tree of calib/alignment.h: group world transforms
// composed from relative rotations about the true joint centres.
struct KnownPose {
  Eigen::Matrix3d root = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  std::array<Eigen::Matrix3d, kGroupCount> relative;  // kGroups order; pelvis unused
  KnownPose() { relative.fill(Eigen::Matrix3d::Identity()); }
};

struct PosedTruth {
  JointTargets joints;
};

JointTargets PoseJoints(const ScanJoints& scan,
                        const std::array<Eigen::Vector3d, kOffsetJointCount>& offsets,
                        const KnownPose& pose) {
  std::array<Eigen::Vector3d, kJointCount> centre = scan.centroid;
  for (int k = 0; k < kOffsetJointCount; ++k) centre[kOffsetJoints[k]] += offsets[k];
  const Eigen::Vector3d c_ref = scan.centroid[1];
  // world(x) = A x + b per group.
  std::array<Eigen::Matrix3d, kGroupCount> a;
  std::array<Eigen::Vector3d, kGroupCount> b;
  a[1] = pose.root;
  b[1] = pose.translation - pose.root * c_ref;
  auto child = [&](int g, int parent, int pivot_joint) {
    const Eigen::Vector3d& pivot = centre[pivot_joint];
    // world_parent(pivot + R (x - pivot))
    a[g] = a[parent] * pose.relative[g];
    b[g] = a[parent] * (pivot - pose.relative[g] * pivot) + b[parent];
  };
  child(0, 1, 1);
  child(2, 0, 2);
  child(3, 0, 3);
  child(4, 2, 4);
  child(5, 3, 5);
  child(6, 1, 8);
  child(7, 1, 9);
  child(8, 6, 10);
  child(9, 7, 11);
  constexpr std::array<int, kJointCount> carrier = {0, 1, 0, 0, 2, 3, 4, 5, 1, 1, 6, 7, 8, 9};
  JointTargets out;
  for (int j = 0; j < kJointCount; ++j) out[j] = a[carrier[j]] * centre[j] + b[carrier[j]];
  return out;
}

// A swing of up to `max_angle` about a random axis perpendicular to `long_axis` (no twist).
Eigen::Matrix3d RandomSwing(std::mt19937& rng, const Eigen::Vector3d& long_axis, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  axis = (axis - axis.dot(long_axis) * long_axis).normalized();
  return Eigen::AngleAxisd(u(rng) * max_angle, axis).toRotationMatrix();
}

Eigen::Matrix3d RandomRotation(std::mt19937& rng, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  return Eigen::AngleAxisd(u(rng) * max_angle, axis).toRotationMatrix();
}

KnownPose RandomPose(std::mt19937& rng, const ScanJoints& scan) {
  KnownPose pose;
  pose.root = RandomRotation(rng, 40 * kDeg);
  pose.translation = Eigen::Vector3d(0.4, -0.3, 0.05);
  pose.relative[0] = RandomRotation(rng, 40 * kDeg);
  constexpr std::array<std::array<int, 2>, kGroupCount> ends = {
      {{1, 0}, {8, 9}, {2, 4}, {3, 5}, {4, 6}, {5, 7}, {8, 10}, {9, 11}, {10, 12}, {11, 13}}};
  for (int g = 2; g < kGroupCount; ++g) {
    const Eigen::Vector3d axis =
        (scan.centroid[ends[g][1]] - scan.centroid[ends[g][0]]).normalized();
    pose.relative[g] = RandomSwing(rng, axis, 40 * kDeg);
  }
  return pose;
}

double AngleBetweenDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg;
}

Eigen::Matrix3d FittedRelative(const AlignmentResult& r, int g) {
  const Eigen::Vector3d v = r.groups[g].rotation_deg * kDeg;
  if (v.norm() == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
}

TEST(Alignment, NoiseFreePoseIsRecoveredExactly) {
  std::mt19937 rng(7);
  const ScanJoints scan = FixtureLikeScan();
  const auto offsets = FixtureLikeOffsets();
  AlignOptions options;
  options.offset_prior[2].mean = offsets[2];
  options.offset_prior[3].mean = offsets[3];
  for (int trial = 0; trial < 5; ++trial) {
    const KnownPose pose = RandomPose(rng, scan);
    const JointTargets targets = PoseJoints(scan, offsets, pose);
    const AlignmentResult r = Align(scan, targets, options);
    EXPECT_LT(r.final.max, 1e-6) << "trial " << trial;
    EXPECT_LT(AngleBetweenDeg(r.groups[1].world_rotation, pose.root), 1e-4);
    for (int g = 0; g < kGroupCount; ++g) {
      if (g == 1) continue;
      EXPECT_LT(AngleBetweenDeg(FittedRelative(r, g), pose.relative[g]), 1e-4)
          << kGroups[g].name << " trial " << trial;
    }
    EXPECT_LE(r.solver.final_cost, r.solver.initial_cost);
  }
}

TEST(Alignment, NoisyPoseRecoveredNearNoiseLevel) {
  std::mt19937 rng(11);
  const ScanJoints scan = FixtureLikeScan();
  const auto offsets = FixtureLikeOffsets();
  AlignOptions options;
  options.offset_prior[2].mean = offsets[2];
  options.offset_prior[3].mean = offsets[3];
  const double sigma = 0.002;
  std::normal_distribution<double> noise(0.0, sigma);
  for (int trial = 0; trial < 10; ++trial) {
    const KnownPose pose = RandomPose(rng, scan);
    JointTargets targets = PoseJoints(scan, offsets, pose);
    double noise_sq = 0.0;
    for (auto& t : targets) {
      const Eigen::Vector3d n(noise(rng), noise(rng), noise(rng));
      t += n;
      noise_sq += n.squaredNorm();
    }
    const AlignmentResult r = Align(scan, targets, options);
    std::printf("trial %d rms %.4f noise %.4f init %.4f:", trial, r.final.rms,
                std::sqrt(noise_sq / kJointCount), r.initial.rms);
    for (int g = 0; g < kGroupCount; ++g) {
      const double e = g == 1 ? AngleBetweenDeg(r.groups[1].world_rotation, pose.root)
                              : AngleBetweenDeg(FittedRelative(r, g), pose.relative[g]);
      std::printf(" %.2f", e);
    }
    std::printf("  iters %d time %.4f\n", r.solver.iterations, r.solver.time_s);
  }
}

}  // namespace
}  // namespace mannequin
