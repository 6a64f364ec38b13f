// Observability and covariance of a least-squares problem with shared parameters and many
// per-frame ones (the link-length calibration: lengths shared, postures per frame), without
// forming the whole Jacobian densely: each frame's parameters are eliminated from its own rows
// by a QR factorisation (the square-root form of the Schur complement). With a frame's rows
// J_f = [A_f B_f] (shared columns, its own columns) and Q_f^T B_f = [R_f; 0], the rows
// D_f = (Q_f^T A_f) below rank(B_f), stacked with the shared-only rows, form J_s with
//   J_s^T J_s = S = H_ss - sum_f H_sf H_ff^+ H_fs,
// the shared parameters' information with the frames marginalised (Triggs et al., "Bundle
// adjustment - a modern synthesis", 2000, section 6.1). Its SVD gives the null space (as the
// whole Jacobian's would, at the same singular-value tolerance) and S^+, the marginal
// covariance for unit residual sigma.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ceres {
struct CRSMatrix;
}  // namespace ceres

namespace mannequin {

// Columns [0, shared) are shared; frame f owns [frame_begin[f], frame_begin[f] + frame_size[f]).
// A row may touch the shared columns and at most one frame.
struct SchurPartition {
  int shared = 0;
  std::vector<int> frame_begin;
  std::vector<int> frame_size;
  // Per frame and column, the weight of a prior row w * x on that column alone (0: none).
  // Such rows are left out to ask which directions the data alone leave to the prior.
  std::vector<std::vector<double>> frame_prior_weight;
  // The same for the shared columns (a weak prior towards a start value).
  std::vector<double> shared_prior_weight;
};

struct SchurDiagnosis {
  // The shared column is touched by the null space of the rows other than its prior, or is
  // "from prior" in the sense below.
  std::vector<bool> shared_null;
  Eigen::MatrixXd shared_covariance;                // S^+ (unit residual sigma)
  std::vector<std::vector<bool>> frame_from_prior;  // mostly decided by its prior
};

// Singular values below rank_tolerance times the largest count as null; a column is touched
// when the null directions give it a squared weight above 1e-8. A per-frame column with a
// prior weight w is "from prior" when more than half of its squared weight lies in directions
// where the frame's data rows (priors left out) have a singular value below w.
SchurDiagnosis DiagnoseSchur(const ceres::CRSMatrix& jacobian, const SchurPartition& partition,
                             double rank_tolerance);

}  // namespace mannequin
