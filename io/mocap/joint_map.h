// Joint maps (YAML): how the 24 control points of SPEC 3 come from a motion-capture file's
// labels, for one marker set (every trial of it). The math lives in
// retarget/mocap_control_points.h; docs/real_data.md ("One joint map per marker set").
//
//   format: c3d                          # optional: bvh | trc | c3d (checked against the file)
//   marker_set: Vicon Plug-in Gait       # optional, free text
//   units: mm                            # optional: a unit of core/units.h (any case) or
//                                        # {metres_per_unit: 0.05644}; default: the file's own
//   axes: {x: frontal, y: lateral, z: vertical}  # optional CHECK: each trial's vertical and
//                                        # heading come from its data; a contradiction is a
//                                        # warning. File axis: scan axis, as DH models
//                                        # (io/yaml/axes_block.h); the older spelling
//                                        # {frontal: x, lateral: y, up: z} is still read.
//   orientation:                         # optional; defaults: up mid-ankle -> neck, left
//     up: [{mean: [{control_point: left_ankle}, {control_point: right_ankle}]},
//          {control_point: neck}]        # right_hip -> left_hip; front: none
//     front: [{mean: [LPSI, RPSI]}, {mean: [LASI, RASI]}]   # a check: warns when backwards
//   parameters:                          # optional named lengths (metres)
//     marker_diameter: 0.014
//     left_knee_width: {file: [LKneeWidth, LeftKneeWidth], default: 0.105}  # C3D PROCESSING
//   synonyms: {LASI: [LFWT], LTIB: LSHN}  # optional: other names of a label, tried in order
//                                        # when the label itself is not in the file
//   computed:                            # optional named points, referenced like labels
//     wrist_bar: {mean: [LWRA, LWRB]}
//   points:                              # all 24 control points, by canonical name
//     right_hip: RFEP                    # a joint or named point
//     neck: {mean: [LCLO, RCLO]}         # equal weights
//     pelvis_torso: {weights: {LASI: 0.25, RASI: 0.25, LPSI: 0.25, RPSI: 0.25}}
//     right_upper_leg:                   # a point plus an offset (metres) in a three-point frame
//       {at: {mean: [RFEP, RFEO]}, frame: [RFEP, RFEO, RTHI], offset: [0, 0.1, 0]}
//     right_lower_leg: {joint: RightKnee, offset: [0, 0, 0.1]}   # BVH: in the joint's frame
//     left_knee: {chord: [LTHI, {control_point: left_hip}, LKNE],   # Plug-in Gait's chord
//                 distance: 0.5*left_knee_width + 0.5*marker_diameter}
//     left_hip: {davis_hip: left, pelvis: [RASI, LASI, RPSI, LPSI], leg_length: 0.9,
//                inter_asis: NAME, asis_trochanter: NAME, marker_radius: 0.007}  # Davis 1991
//
// Expressions nest: wherever a point is expected, a label string or any form above may stand,
// and {control_point: NAME} refers to another control point of the map. Lengths (distance,
// leg_length, offset components, ...) are a number in metres or a sum like
// "0.5*left_knee_width + 0.007" of numbers and factor*parameter terms.
#pragma once

#include <string>

#include "retarget/mocap_control_points.h"

namespace mannequin {

// Throws Error{file, line, field} on YAML errors, unknown keys, missing control points, bad
// axes, bad lengths, undeclared parameters or cycles.
MocapJointMap ReadJointMap(const std::string& path);
MocapJointMap ParseJointMap(const std::string& name, const std::string& yaml_text);

}  // namespace mannequin
