#include "calib/rank_diagnosis.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace mannequin {
namespace {

// Frame of column c, or -1 for a shared column.
int FrameOfColumn(const SchurPartition& p, int c) {
  if (c < p.shared) return -1;
  for (size_t f = 0; f < p.frame_begin.size(); ++f) {
    if (c >= p.frame_begin[f] && c < p.frame_begin[f] + p.frame_size[f]) return static_cast<int>(f);
  }
  throw Error("calibrate: a Jacobian column outside the partition");
}

// The rows of one frame (or the shared-only rows), dense: shared columns and own columns.
struct FrameRows {
  std::vector<int> rows;
  bool prior_only(const ceres::CRSMatrix& j, int r, const SchurPartition& p, int f) const {
    // A row with a single entry on a prior-weighted column of the frame is that prior.
    if (j.rows[r + 1] - j.rows[r] != 1) return false;
    if (f < 0) {
      const int c = j.cols[j.rows[r]];
      return static_cast<size_t>(c) < p.shared_prior_weight.size() &&
             p.shared_prior_weight[c] > 0.0;
    }
    const int local = j.cols[j.rows[r]] - p.frame_begin[f];
    return local >= 0 && static_cast<size_t>(local) < p.frame_prior_weight[f].size() &&
           p.frame_prior_weight[f][local] > 0.0;
  }
};

void Fill(const ceres::CRSMatrix& j, const std::vector<int>& rows, const SchurPartition& p, int f,
          Eigen::MatrixXd& a, Eigen::MatrixXd& b) {
  a = Eigen::MatrixXd::Zero(rows.size(), p.shared);
  b = Eigen::MatrixXd::Zero(rows.size(), f < 0 ? 0 : p.frame_size[f]);
  for (size_t i = 0; i < rows.size(); ++i) {
    for (int k = j.rows[rows[i]]; k < j.rows[rows[i] + 1]; ++k) {
      const int c = j.cols[k];
      if (c < p.shared) {
        a(i, c) = j.values[k];
      } else {
        b(i, c - p.frame_begin[f]) = j.values[k];
      }
    }
  }
}

// Columns that the right-singular directions with singular value below limit[i] weigh more
// than `share` (limit per column).
std::vector<bool> Touched(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd, int columns,
                          const std::vector<double>& limit, double share) {
  const Eigen::VectorXd& sv = svd.singularValues();
  std::vector<bool> out(columns, false);
  for (int i = 0; i < columns; ++i) {
    double weight = 0.0;
    for (int c = 0; c < columns; ++c) {
      const double value = c < sv.size() ? sv[c] : 0.0;
      if (value <= limit[i]) weight += svd.matrixV()(i, c) * svd.matrixV()(i, c);
    }
    out[i] = weight > share;
  }
  return out;
}

// Which prior-weighted columns of frame f its data rows leave to the prior.
std::vector<bool> FromPrior(const Eigen::MatrixXd& data, const std::vector<double>& prior) {
  const int n = static_cast<int>(prior.size());
  if (n == 0 || data.rows() == 0) return std::vector<bool>(n, n > 0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(data, Eigen::ComputeFullV);
  std::vector<bool> out = Touched(svd, n, prior, 0.5);
  for (int i = 0; i < n; ++i) out[i] = out[i] && prior[i] > 0.0;
  return out;
}

// Rows by frame (index frames: the shared-only rows) and each frame's data rows (its
// priors left out). The shared priors are in neither: they enter the covariance directly.
struct RowsByFrame {
  std::vector<std::vector<int>> rows;
  std::vector<std::vector<int>> data_rows;
};

RowsByFrame SortRows(const ceres::CRSMatrix& jacobian, const SchurPartition& partition) {
  const int frames = static_cast<int>(partition.frame_begin.size());
  RowsByFrame out{std::vector<std::vector<int>>(frames + 1), std::vector<std::vector<int>>(frames)};
  for (int r = 0; r < jacobian.num_rows; ++r) {
    int frame = -1;
    for (int k = jacobian.rows[r]; k < jacobian.rows[r + 1]; ++k) {
      frame = std::max(frame, FrameOfColumn(partition, jacobian.cols[k]));
    }
    const bool prior = FrameRows{}.prior_only(jacobian, r, partition, frame);
    if (frame < 0 && prior) continue;
    out.rows[frame < 0 ? frames : frame].push_back(r);
    if (frame >= 0 && !prior) out.data_rows[frame].push_back(r);
  }
  return out;
}

// Frame f's rows with its own columns eliminated: Q_f^T A_f below rank(B_f).
Eigen::MatrixXd ReducedRows(const ceres::CRSMatrix& jacobian, const std::vector<int>& rows,
                            const SchurPartition& partition, int f, double rank_tolerance) {
  Eigen::MatrixXd a, b;
  Fill(jacobian, rows, partition, f, a, b);
  if (b.cols() == 0) return a;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(b);
  qr.setThreshold(rank_tolerance);
  const Eigen::MatrixXd qa = qr.householderQ().transpose() * a;
  return qa.bottomRows(qa.rows() - qr.rank());
}

// Which prior-weighted columns of frame f its data rows leave to the prior.
std::vector<bool> FrameFromPrior(const ceres::CRSMatrix& jacobian, const std::vector<int>& rows,
                                 const SchurPartition& partition, int f) {
  Eigen::MatrixXd data_a, data_b;
  Fill(jacobian, rows, partition, f, data_a, data_b);
  std::vector<double> prior = partition.frame_prior_weight.size() > static_cast<size_t>(f)
                                  ? partition.frame_prior_weight[f]
                                  : std::vector<double>{};
  prior.resize(partition.frame_size[f], 0.0);
  return FromPrior(data_b, prior);
}

// The reduced rows stacked into J_s (at least as many rows as columns, zero-padded).
Eigen::MatrixXd Stacked(const std::vector<Eigen::MatrixXd>& reduced, int columns) {
  int total = 0;
  for (const Eigen::MatrixXd& m : reduced) total += static_cast<int>(m.rows());
  Eigen::MatrixXd js(std::max(total, columns), columns);
  js.setZero();
  int at = 0;
  for (const Eigen::MatrixXd& m : reduced) {
    js.middleRows(at, m.rows()) = m;
    at += static_cast<int>(m.rows());
  }
  return js;
}

// (S + diag(w^2))^+ with the directions of eigenvalue at or below limit^2 dropped: the
// covariance with the shared priors back in.
Eigen::MatrixXd SharedCovariance(const Eigen::MatrixXd& js, const std::vector<double>& prior,
                                 double limit) {
  const int n = static_cast<int>(js.cols());
  Eigen::MatrixXd information = js.transpose() * js;
  for (int i = 0; i < n; ++i) information(i, i) += prior[i] * prior[i];
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(information);
  Eigen::VectorXd inverse = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < n; ++c) {
    if (eig.eigenvalues()[c] > limit * limit) inverse[c] = 1.0 / eig.eigenvalues()[c];
  }
  // Assigned, not constructed: Eigen evaluates a product into a new matrix in another order,
  // which changes the last bits of the reported correlations.
  Eigen::MatrixXd covariance;
  covariance = eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
  return covariance;
}

}  // namespace

bool EvaluateJacobian(ceres::Problem& problem, const std::vector<double*>& blocks, bool apply_loss,
                      ceres::CRSMatrix& jacobian) {
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks = blocks;
  evaluate.apply_loss_function = apply_loss;
  evaluate.num_threads = 1;
  return problem.Evaluate(evaluate, nullptr, nullptr, nullptr, &jacobian);
}

Eigen::MatrixXd DenseOf(const ceres::CRSMatrix& crs) {
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int i = crs.rows[r]; i < crs.rows[r + 1]; ++i) dense(r, crs.cols[i]) = crs.values[i];
  }
  return dense;
}

std::optional<int> UndeterminedBlock(Eigen::MatrixXd jacobian, const std::vector<int>& column_block,
                                     double rank_tolerance) {
  for (int c = 0; c < jacobian.cols(); ++c) {
    const double norm = jacobian.col(c).norm();
    if (!(norm > 0.0)) return column_block[c];
    jacobian.col(c) /= norm;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (sv.size() == 0 || sv[sv.size() - 1] > rank_tolerance * sv[0]) return std::nullopt;
  const Eigen::VectorXd null = svd.matrixV().col(sv.size() - 1);
  const int blocks = column_block.empty() ? 0 : column_block.back() + 1;
  std::vector<double> share(blocks, 0.0);
  for (int c = 0; c < null.size(); ++c) share[column_block[c]] += null[c] * null[c];
  return static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin());
}

Eigen::VectorXd StandardDeviations(const Eigen::MatrixXd& covariance) {
  Eigen::VectorXd out(covariance.rows());
  for (int i = 0; i < covariance.rows(); ++i) out[i] = std::sqrt(std::max(0.0, covariance(i, i)));
  return out;
}

std::vector<Correlation> StrongCorrelations(const Eigen::MatrixXd& covariance,
                                            const std::vector<bool>& excluded, double threshold) {
  std::vector<Correlation> out;
  const int m = static_cast<int>(covariance.rows());
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) {
      if (excluded[a] || excluded[b]) continue;
      const double denom = std::sqrt(covariance(a, a) * covariance(b, b));
      if (!(denom > 0.0)) continue;
      const double rho = covariance(a, b) / denom;
      if (std::abs(rho) > threshold) out.push_back({a, b, rho});
    }
  }
  return out;
}

SchurDiagnosis DiagnoseSchur(const ceres::CRSMatrix& jacobian, const SchurPartition& partition,
                             double rank_tolerance) {
  const int frames = static_cast<int>(partition.frame_begin.size());
  if (partition.shared == 0) throw Error("calibrate: no shared parameter to diagnose");
  const RowsByFrame rows = SortRows(jacobian, partition);
  // Reduced rows: each frame's rows with its own columns eliminated, then the shared-only rows.
  std::vector<Eigen::MatrixXd> reduced;
  SchurDiagnosis out;
  for (int f = 0; f < frames; ++f) {
    reduced.push_back(ReducedRows(jacobian, rows.rows[f], partition, f, rank_tolerance));
    out.frame_from_prior.push_back(FrameFromPrior(jacobian, rows.data_rows[f], partition, f));
  }
  reduced.push_back(ReducedRows(jacobian, rows.rows[frames], partition, -1, rank_tolerance));
  const Eigen::MatrixXd js = Stacked(reduced, partition.shared);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double largest = sv.size() > 0 ? sv[0] : 0.0;
  const double limit = rank_tolerance * largest;
  std::vector<double> prior = partition.shared_prior_weight;
  prior.resize(partition.shared, 0.0);
  std::vector<double> limits(partition.shared);
  for (int i = 0; i < partition.shared; ++i) limits[i] = std::max(limit, prior[i]);
  out.shared_null = Touched(svd, partition.shared, limits, 1e-8);
  out.shared_covariance = SharedCovariance(js, prior, limit);
  return out;
}

}  // namespace mannequin
