// Joint-angle history files (SPEC 4.4): one line per time step, one number per DOF in the
// model's DOF order; `#` starts a comment; an optional `# dofs: name1 name2 ...` comment
// before the first step names the columns and must then match the model; an optional
// `# rate: R` (or `# rate: R Hz`) comment gives the steps per second (docs/rates.md).
#pragma once

#include <string>

#include "kinematics/dh_model.h"
#include "kinematics/joint_angle_history.h"

namespace mannequin {

// Reads a history and checks it against `model`: column count, `# dofs:` names, finite
// numbers. Errors name the file, line and column (with the DOF name). `model` may be null to
// accept any consistent column count.
JointAngleHistory ParseJointAngleHistory(const std::string& name, const std::string& text,
                                         const DhModel* model);
JointAngleHistory ReadJointAngleHistory(const std::string& path, const DhModel& model);

// Text of a history with its `# dofs:` header (when dof_names is set) and an optional leading
// comment (each line prefixed with "# "); numbers with 9 decimals.
std::string FormatJointAngleHistory(const JointAngleHistory& history,
                                    const std::string& comment = "");
void WriteJointAngleHistory(const std::string& path, const JointAngleHistory& history,
                            const std::string& comment = "");

}  // namespace mannequin
