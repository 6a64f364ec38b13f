// Rank and null-space diagnosis and covariance of the calibration problems, in one place.
//
// Undetermined parameters (alignment): the column-scaled Jacobian's smallest singular value
// against the largest; its right-singular vector names the block the data leave free.
//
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
#include <optional>
#include <vector>

namespace ceres {
class Problem;
struct CRSMatrix;
}  // namespace ceres

namespace mannequin {

// The Jacobian of `problem` at its current parameters with respect to `blocks` (columns in
// that order, each block's tangent space), robust losses applied or not. False when Ceres
// cannot evaluate it.
bool EvaluateJacobian(ceres::Problem& problem, const std::vector<double*>& blocks, bool apply_loss,
                      ceres::CRSMatrix& jacobian);

// The same matrix dense.
Eigen::MatrixXd DenseOf(const ceres::CRSMatrix& jacobian);

// The block (index into the blocks whose columns `column_block` names, one entry per column)
// that `jacobian` leaves undetermined, or nullopt when it has full column rank. A zero column
// names its block; otherwise columns are scaled to unit norm (so that metres, radians and
// scale factors compare) and a smallest singular value at or below rank_tolerance times the
// largest names the block holding the largest share of its right-singular vector.
std::optional<int> UndeterminedBlock(Eigen::MatrixXd jacobian, const std::vector<int>& column_block,
                                     double rank_tolerance);

// Standard deviations sqrt(max(0, C_ii)) of a covariance matrix C.
Eigen::VectorXd StandardDeviations(const Eigen::MatrixXd& covariance);

// A pair of parameters (indices, first < second) and their correlation.
struct Correlation {
  int first = 0;
  int second = 0;
  double value = 0.0;
};

// The pairs outside `excluded` whose |correlation| exceeds `threshold`, in (first, second)
// order; a pair with a zero variance has none.
std::vector<Correlation> StrongCorrelations(const Eigen::MatrixXd& covariance,
                                            const std::vector<bool>& excluded, double threshold);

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
