// Joint maps (YAML): how the 24 control points of SPEC 3 come from a motion-capture file's
// labels, and the source's units and axes. The math lives in retarget/mocap_control_points.h.
//
//   format: c3d                          # optional: bvh | trc | c3d (checked against the file)
//   units: mm                            # optional: m|dm|cm|mm|in or {metres_per_unit: 0.05644};
//                                        # default: the file's own declaration
//   axes: {frontal: x, lateral: y, up: z}  # which signed source axis is scan +x, +y (left), +z
//   points:                              # all 24 control points, by canonical name
//     right_hip: RFEP                    # a joint or named point
//     neck: {mean: [LCLO, RCLO]}         # equal weights
//     pelvis_torso: {weights: {LASI: 0.25, RASI: 0.25, LPSI: 0.25, RPSI: 0.25}}
//     right_upper_leg:                   # a point plus an offset (metres) in a three-point frame
//       {at: {mean: [RFEP, RFEO]}, frame: [RFEP, RFEO, RTHI], offset: [0, 0.1, 0]}
//     right_lower_leg: {joint: RightKnee, offset: [0, 0, 0.1]}   # BVH: in the joint's frame
//
// Expressions nest: wherever a point is expected, a label string or any form above may stand,
// and {control_point: NAME} refers to another control point of the map.
#pragma once

#include <string>

#include "retarget/mocap_control_points.h"

namespace mannequin {

// Throws Error{file, line, field} on YAML errors, unknown keys, missing control points or
// bad axes.
MocapJointMap ReadJointMap(const std::string& path);
MocapJointMap ParseJointMap(const std::string& name, const std::string& yaml_text);

// Parses "x", "+y", "-z" (case-insensitive) into axis index and sign; false when not one.
bool ParseSignedAxis(const std::string& text, int& axis, int& sign);

}  // namespace mannequin
