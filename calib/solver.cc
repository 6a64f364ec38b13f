#include "calib/solver.h"

#include <ceres/ceres.h>

#include <chrono>

#include "core/error.h"

namespace mannequin {
namespace {

ceres::Solver::Options ToCeres(const SolverOptions& options) {
  ceres::Solver::Options out;
  out.linear_solver_type =
      options.normal_equations ? ceres::DENSE_NORMAL_CHOLESKY : ceres::DENSE_QR;
  if (options.sparse && ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    out.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  }
  out.max_num_iterations = options.max_iterations;
  out.function_tolerance = options.function_tolerance;
  out.parameter_tolerance = options.parameter_tolerance;
  out.gradient_tolerance = options.gradient_tolerance;
  out.num_threads = 1;
  out.logging_type = ceres::SILENT;
  return out;
}

SolveSummary SummaryOf(const ceres::Solver::Summary& summary, double time_s) {
  SolveSummary out;
  // summary.iterations holds iteration 0 (the start's evaluation) and one entry per step.
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.termination = ceres::TerminationTypeToString(summary.termination_type);
  out.message = summary.message;
  out.time_s = time_s;
  out.residuals = summary.num_residuals;
  out.parameters = summary.num_effective_parameters_reduced;
  return out;
}

}  // namespace

SolveSummary Solve(ceres::Problem& problem, const SolverOptions& options, const std::string& what) {
  ceres::Solver::Summary summary;
  const auto start = std::chrono::steady_clock::now();
  ceres::Solve(ToCeres(options), &problem, &summary);
  const auto stop = std::chrono::steady_clock::now();
  if (!summary.IsSolutionUsable()) {
    throw Error(what + ": the solver found no usable solution (" +
                ceres::TerminationTypeToString(summary.termination_type) + ": " + summary.message +
                ")");
  }
  return SummaryOf(summary, std::chrono::duration<double>(stop - start).count());
}

SolveSummary Then(const SolveSummary& first, const SolveSummary& second) {
  SolveSummary out = second;
  out.iterations = first.iterations + second.iterations;
  out.initial_cost = first.initial_cost;
  out.time_s = first.time_s + second.time_s;
  return out;
}

}  // namespace mannequin
