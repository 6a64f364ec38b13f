// The optional alignment configuration beside a mannequin (`<DIR>/align.yaml`, or --config):
// YAML -> AlignOptions. Every key is optional and overrides the default; unknown keys are
// errors (file, line, key). Example:
//
//   target_sigma: 0.003          # expected accuracy of the targets (m)
//   weights: {right_wrist: 0.5, left_wrist: 0.5}   # per joint (SPEC 3 names), 0 = unused
//   offset_priors:               # joint centre - edge centroid, body axes (frontal, lateral,
//     neck: {mean: [-0.03, 0, 0], sigma: [0.01, 0.002, 0.01]}   # vertical), metres
//     right_hip: {mean: [0, -0.02, 0.005], sigma: [0.005, 0.01, 0.01]}
//     right_shoulder: {sigma: [0.01, 0.003, 0.01]}   # fitted with scaling only
//   twist_weight: 0.05           # m per rad, limbs
//   torso_twist_weight: 0.005    # m per rad
//   scale_segments: false       # default: true for mocap (--map), false for a data file
//   scale_sigma: 0.15            # prior of the long-axis scale factors
//   across_scale_sigma: 0.15     # prior of torso/pelvis width, depth, height factors
//   floor_weight: 1              # floor contact of the stance sole (m residual)
//   foot_height_sigma: 0.5       # prior of the foot height scale
//   loss: huber                  # none | huber | cauchy
//   loss_scale: 0.02             # m
//   max_iterations: 100
//   axes: {front: x, up: z}      # the mannequin's frontal and vertical file axes, or any
//                                # spelling of io/yaml/axes_block.h ({x: frontal, ...})
#pragma once

#include <string>

#include "calib/alignment.h"

namespace mannequin {

inline constexpr const char* kAlignOptionsFileName = "align.yaml";

// `base` supplies the values of keys the file leaves out. Throws Error{file, line, key}.
AlignOptions ParseAlignOptionsFile(const std::string& name, const std::string& text,
                                   const AlignOptions& base = {});
AlignOptions ReadAlignOptionsFile(const std::string& path, const AlignOptions& base = {});

// `<directory>/align.yaml`.
std::string AlignOptionsPathBesideMannequin(const std::string& directory);

}  // namespace mannequin
