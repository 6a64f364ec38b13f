// Joint-centres sidecar (`joints.yaml` beside a mannequin directory): the true skeletal joint
// centres, the edge centroids and the spine base of a mannequin in the neutral posture, as the
// synthetic fixture knows them. Scan axes, metres.
//
//   units: m
//   spine_base: [0, 0, 0.90427]
//   joints:
//     neck: {centre: [0, 0, 1.5], edge_centroid: [0.03, 0, 1.5]}
//     ...                      (all 14 joints of SPEC 3, by name)
//
// Unknown keys, missing joints, non-finite numbers are errors (file, line, field).
#pragma once

#include <string>

#include "body/mannequin_joints.h"

namespace mannequin {

// Reads the sidecar; neutral_control_points are derived from the joint centres
// (NeutralControlPoints). Throws Error{file, line, field}.
MannequinJoints ReadJointCentresFile(const std::string& path);
MannequinJoints ParseJointCentresFile(const std::string& name, const std::string& text);

// Numbers as shortest round-trip decimals, so reading back gives the same doubles.
std::string FormatJointCentresFile(const MannequinJoints& joints);
void WriteJointCentresFile(const std::string& path, const MannequinJoints& joints);

}  // namespace mannequin
