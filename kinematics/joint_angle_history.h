// A joint-angle history (SPEC 4.4): one row of DOF values per time step, in the model's DOF
// order (radians for revolute, metres for prismatic DOFs).
#pragma once

#include <cassert>
#include <string>
#include <vector>

namespace mannequin {

struct JointAngleHistory {
  std::vector<std::string> dof_names;  // the `# dofs:` header; empty when the file had none
  int dof_count = 0;                   // values per step
  double rate_hz = 0.0;                // steps per second (`# rate:` header); 0 when unknown
  std::vector<double> values;          // step-major: step s, DOF i at s * dof_count + i

  int StepCount() const { return dof_count == 0 ? 0 : static_cast<int>(values.size()) / dof_count; }
  // The DOF values of 0-based step `step`.
  const double* Step(int step) const {
    assert(step >= 0 && step < StepCount());
    return values.data() + static_cast<std::size_t>(step) * dof_count;
  }
  double* Step(int step) {
    assert(step >= 0 && step < StepCount());
    return values.data() + static_cast<std::size_t>(step) * dof_count;
  }
};

}  // namespace mannequin
