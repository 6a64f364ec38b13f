// The 14 joint centres of a standing subject in scan axes (x front, y left, z up), metres, by
// joint name: what the skeleton tests (rig maps, the axes a skeleton tells) place and expect.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

namespace mannequin::testing {

inline std::map<std::string, Eigen::Vector3d> StandingJoints() {
  return {{"neck", {0, 0, 1.5}},
          {"pelvis_torso", {0, 0, 1.05}},
          {"right_shoulder", {0, -0.18, 1.42}},
          {"left_shoulder", {0, 0.18, 1.42}},
          {"right_elbow", {0, -0.2, 1.12}},
          {"left_elbow", {0, 0.2, 1.12}},
          {"right_wrist", {0, -0.22, 0.85}},
          {"left_wrist", {0, 0.22, 0.85}},
          {"right_hip", {0, -0.09, 0.92}},
          {"left_hip", {0, 0.09, 0.92}},
          {"right_knee", {0, -0.1, 0.5}},
          {"left_knee", {0, 0.1, 0.5}},
          {"right_ankle", {0, -0.1, 0.08}},
          {"left_ankle", {0, 0.1, 0.08}}};
}

}  // namespace mannequin::testing
