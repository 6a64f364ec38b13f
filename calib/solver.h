// The one Ceres set-up of the calibration problems (alignment, link lengths): the solver's
// limits as options, one solve that times itself and refuses an unusable answer, and its
// summary as plain data for the reports.
#pragma once

#include <string>

namespace ceres {
class Problem;
}  // namespace ceres

namespace mannequin {

// Limits of a Levenberg-Marquardt solve (Ceres' trust region, dense QR unless `sparse`).
struct SolverOptions {
  int max_iterations = 100;            // iterations at most
  double function_tolerance = 1e-12;   // stop when the cost changes by less (relative)
  double parameter_tolerance = 1e-12;  // stop when the step is smaller (relative)
  double gradient_tolerance = 1e-14;   // stop when the projected gradient is smaller
  // Sparse normal Cholesky (SuiteSparse, when Ceres has it) instead of dense QR: for problems
  // of many frames, whose Jacobian is mostly zeros.
  bool sparse = false;
  // Dense normal equations (Cholesky of J^T J) instead of dense QR: faster for a small, well
  // conditioned problem solved many times (ik, one frame at a time).
  bool normal_equations = false;

  // Throws Error ("<what> options: ...") when a limit is not positive.
  void Check(const std::string& what) const;
};

struct SolveSummary {
  int iterations = 0;  // Levenberg-Marquardt steps taken (Ceres' iteration 0 is the start)
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::string termination;  // Ceres termination type, e.g. CONVERGENCE
  std::string message;      // Ceres' own explanation
  double time_s = 0.0;      // wall-clock time of the solve(s)
  int residuals = 0;        // scalar residuals of the problem
  int parameters = 0;       // varying scalar parameters (tangent space)
};

// Solves `problem` with `options` (silent, one thread). Throws Error ("<what>: the solver
// found no usable solution (...)") when Ceres' answer is not usable.
SolveSummary Solve(ceres::Problem& problem, const SolverOptions& options, const std::string& what);

// Two solves of one problem in sequence (e.g. a start stage with some blocks held, then all)
// as one: the first's initial cost, the second's final state, iterations and time summed.
SolveSummary Then(const SolveSummary& first, const SolveSummary& second);

}  // namespace mannequin
