// DH model files (SPEC 5, YAML). The reader validates everything it can with the file and
// line of the problem (unknown keys, duplicate names, unknown parents, cycles, missing
// fields, non-finite numbers, control points on unknown DOFs, unknown convention or axes)
// and returns a finalized DhModel. The writer emits a file the reader accepts (so a
// calibrated model can be fed to `mannequin fk`), including the `calibration:` section;
// reading what it wrote gives the same model bit for bit.
//
// Format (every key below is the full set; anything else is an error):
//
//   name: full_body                       # optional, free text
//   convention: standard                  # optional; standard (default) or modified (Craig).
//                                         # A modified chain must say so: nothing is guessed,
//                                         # and one file never mixes the two.
//   axes: {x: lateral, y: vertical, z: frontal}   # optional (this is the default): the scan
//                                         # axis each model axis points along; frontal,
//                                         # lateral, vertical, each optionally with '-';
//                                         # must be right-handed. Also read in the older
//                                         # spellings of io/yaml/axes_block.h; written so.
//   dofs:                                 # required, non-empty; file order = history columns
//     - {name: r_hip_3,                   # required; letters, digits, '_', '-'; not 'base'
//        parent: r_hip_2,                 # optional; omitted = previous DOF (base for the
//                                         # first); 'base' = the model's global frame; may
//                                         # name a DOF later in the file
//        type: revolute,                  # required; revolute (theta + q) or prismatic (d + q)
//        d: 0.41, a: 0, alpha: -1.5707963267948966, theta: 0,   # required, metres/radians
//        min: -0.5, max: 2.0}             # optional limits of q (radians or metres),
//                                         # both or neither; min < max, and the neutral
//                                         # q = 0 inside (min <= 0 <= max). The older
//                                         # `limits: [min, max]` is read too (not with
//                                         # min/max); the writer emits min/max.
//   control_points:                       # optional; SPEC 3 names only, each at most once
//     right_knee: {dof: r_hip_3, offset: [0, 0, 0]}   # p = T_0..dof * [offset, 1]; offset
//                                         # (metres, in the DOF's frame) defaults to 0
//   calibration:                          # optional; read by the link-length calibration
//     free: [r_hip_3.d, r_knee_1.a]       # lengths it may fit: '<dof>.d' or '<dof>.a'
//     ratio_priors:                       # the lengths split their sum in these ratios
//       - {lengths: [spine_1.d, spine_4.d, spine_7.d, spine_10.d],
//          ratios: [0.15, 0.15, 0.15, 0.55], weight: 1}   # weight optional (default 1, 1/m)
//     symmetry: [[r_hip_3, l_hip_3]]      # [right, left] DOFs whose |d| and |a| are tied
//     symmetry_weight: 10                 # optional, 1/m (default 10)
//     stature: 1.75                       # optional, metres; enables Winter's priors (6.4)
//     stature_weight: 0.1                 # optional, 1/m (default 0.1)
//
// fixtures/dh/full_body.yaml is a complete example (51 DOFs, 24 control points,
// calibration section).
#pragma once

#include <string>

#include "kinematics/dh_model.h"

namespace mannequin {

// Throws Error{file, line, field} on anything malformed.
DhModel ReadDhModelFile(const std::string& path);
// `name` stands in for the path in error messages.
DhModel ParseDhModel(const std::string& name, const std::string& text);

// YAML text of a valid model (any axes mapping that is a signed permutation); numbers are
// printed in their shortest exact form, so ReadDhModelFile(WriteDhModelFile(m)) == m.
std::string FormatDhModel(const DhModel& model);
// Writes atomically (SPEC 8): a failure leaves an earlier file at `path` untouched.
void WriteDhModelFile(const std::string& path, const DhModel& model);

// Older names of the two above.
inline DhModel ReadDhModel(const std::string& path) { return ReadDhModelFile(path); }
inline void WriteDhModel(const std::string& path, const DhModel& model) {
  WriteDhModelFile(path, model);
}

}  // namespace mannequin
