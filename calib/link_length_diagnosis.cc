#include "calib/link_length_diagnosis.h"

#include <ceres/crs_matrix.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>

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

}  // namespace

SchurDiagnosis DiagnoseSchur(const ceres::CRSMatrix& jacobian, const SchurPartition& partition,
                             double rank_tolerance) {
  const int frames = static_cast<int>(partition.frame_begin.size());
  if (partition.shared == 0) throw Error("calibrate: no shared parameter to diagnose");
  // Rows by frame (index frames: the shared-only rows).
  std::vector<std::vector<int>> rows(frames + 1);
  std::vector<std::vector<int>> data_rows(frames);
  for (int r = 0; r < jacobian.num_rows; ++r) {
    int frame = -1;
    for (int k = jacobian.rows[r]; k < jacobian.rows[r + 1]; ++k) {
      frame = std::max(frame, FrameOfColumn(partition, jacobian.cols[k]));
    }
    const bool prior = FrameRows{}.prior_only(jacobian, r, partition, frame);
    if (frame < 0 && prior) continue;  // the shared priors enter the covariance below
    rows[frame < 0 ? frames : frame].push_back(r);
    if (frame >= 0 && !prior) data_rows[frame].push_back(r);
  }
  // Reduced rows: each frame's rows with its own columns eliminated, then the shared-only rows.
  std::vector<Eigen::MatrixXd> reduced;
  SchurDiagnosis out;
  for (int f = 0; f < frames; ++f) {
    Eigen::MatrixXd a, b;
    Fill(jacobian, rows[f], partition, f, a, b);
    if (b.cols() == 0) {
      reduced.push_back(a);
    } else {
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(b);
      qr.setThreshold(rank_tolerance);
      const Eigen::MatrixXd qa = qr.householderQ().transpose() * a;
      reduced.push_back(qa.bottomRows(qa.rows() - qr.rank()));
    }
    Eigen::MatrixXd data_a, data_b;
    Fill(jacobian, data_rows[f], partition, f, data_a, data_b);
    std::vector<double> prior = partition.frame_prior_weight.size() > static_cast<size_t>(f)
                                    ? partition.frame_prior_weight[f]
                                    : std::vector<double>{};
    prior.resize(partition.frame_size[f], 0.0);
    out.frame_from_prior.push_back(FromPrior(data_b, prior));
  }
  {
    Eigen::MatrixXd a, b;
    Fill(jacobian, rows[frames], partition, -1, a, b);
    reduced.push_back(a);
  }
  int total = 0;
  for (const Eigen::MatrixXd& m : reduced) total += static_cast<int>(m.rows());
  Eigen::MatrixXd js(std::max(total, partition.shared), partition.shared);
  js.setZero();
  int at = 0;
  for (const Eigen::MatrixXd& m : reduced) {
    js.middleRows(at, m.rows()) = m;
    at += static_cast<int>(m.rows());
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double largest = sv.size() > 0 ? sv[0] : 0.0;
  const double limit = rank_tolerance * largest;
  std::vector<double> prior = partition.shared_prior_weight;
  prior.resize(partition.shared, 0.0);
  std::vector<double> limits(partition.shared);
  for (int i = 0; i < partition.shared; ++i) limits[i] = std::max(limit, prior[i]);
  out.shared_null = Touched(svd, partition.shared, limits, 1e-8);
  // Covariance with the shared priors back in: S + diag(w^2), null directions dropped.
  Eigen::MatrixXd information = js.transpose() * js;
  for (int i = 0; i < partition.shared; ++i) information(i, i) += prior[i] * prior[i];
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(information);
  Eigen::VectorXd inverse = Eigen::VectorXd::Zero(partition.shared);
  for (int c = 0; c < partition.shared; ++c) {
    if (eig.eigenvalues()[c] > limit * limit) inverse[c] = 1.0 / eig.eigenvalues()[c];
  }
  out.shared_covariance =
      eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
  return out;
}

}  // namespace mannequin
