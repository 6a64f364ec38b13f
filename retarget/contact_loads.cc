#include "retarget/contact_loads.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "body/body_model.h"
#include "core/error.h"
#include "kinematics/dof_jacobian.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {
namespace {

// "r_shoulder_2" -> "r_shoulder"; a name without a trailing "_<digits>" is its own joint.
std::string JointOfDof(const std::string& dof) {
  const std::size_t underscore = dof.rfind('_');
  if (underscore == std::string::npos || underscore + 1 == dof.size()) return dof;
  for (std::size_t i = underscore + 1; i < dof.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(dof[i]))) return dof;
  }
  return dof.substr(0, underscore);
}

// The forces f[i..) of f[i]'s segment summed into `run`: F (3) and S = sum a_n f_n^T (9,
// row-major, a_n at a + 3 node); returns the index after the run. Every entry is its own sum
// in node order, a product then a sum each time (no fused multiply-add), so the two versions
// below give the same bits.
using SumRun = std::size_t (*)(const NodalForce* f, std::size_t i, std::size_t n, const double* a,
                               double* run);

std::size_t SumRunPortable(const NodalForce* f, std::size_t i, std::size_t n, const double* a,
                           double* run) {
  const int segment = f[i].segment;
  double fx = 0, fy = 0, fz = 0, s00 = 0, s01 = 0, s02 = 0, s10 = 0, s11 = 0, s12 = 0, s20 = 0,
         s21 = 0, s22 = 0;
  for (; i < n && f[i].segment == segment; ++i) {
    const double* p = a + 3 * f[i].node;
    const double x = f[i].force.x(), y = f[i].force.y(), z = f[i].force.z();
    fx += x;
    fy += y;
    fz += z;
    s00 += p[0] * x, s01 += p[0] * y, s02 += p[0] * z;
    s10 += p[1] * x, s11 += p[1] * y, s12 += p[1] * z;
    s20 += p[2] * x, s21 += p[2] * y, s22 += p[2] * z;
  }
  const double sums[12] = {fx, fy, fz, s00, s01, s02, s10, s11, s12, s20, s21, s22};
  std::copy(sums, sums + 12, run);
  return i;
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same sums four lanes at a time (the build's baseline is SSE2: two): a force (x, y, z, -)
// added to F and, times each of a_n's coordinates, to one row of S. AVX without FMA, chosen at
// run time.
__attribute__((target("avx"))) std::size_t SumRunAvx(const NodalForce* f, std::size_t i,
                                                     std::size_t n, const double* a, double* run) {
  const int segment = f[i].segment;
  const __m256i xyz = _mm256_setr_epi64x(-1, -1, -1, 0);
  __m256d force_sum = _mm256_setzero_pd(), row0 = force_sum, row1 = force_sum, row2 = force_sum;
  for (; i < n && f[i].segment == segment; ++i) {
    const double* p = a + 3 * f[i].node;
    const __m256d force = _mm256_maskload_pd(f[i].force.data(), xyz);
    force_sum = _mm256_add_pd(force_sum, force);
    row0 = _mm256_add_pd(row0, _mm256_mul_pd(_mm256_broadcast_sd(p), force));
    row1 = _mm256_add_pd(row1, _mm256_mul_pd(_mm256_broadcast_sd(p + 1), force));
    row2 = _mm256_add_pd(row2, _mm256_mul_pd(_mm256_broadcast_sd(p + 2), force));
  }
  alignas(32) double lanes[4][4];
  _mm256_store_pd(lanes[0], force_sum);
  _mm256_store_pd(lanes[1], row0);
  _mm256_store_pd(lanes[2], row1);
  _mm256_store_pd(lanes[3], row2);
  for (int r = 0; r < 4; ++r) std::copy(lanes[r], lanes[r] + 3, run + 3 * r);
  return i;
}
#endif

bool& PortableSumsForced() {
  static bool forced = false;
  return forced;
}

SumRun ChosenSumRun() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has_avx = __builtin_cpu_supports("avx");
  if (has_avx && !PortableSumsForced()) return SumRunAvx;
#endif
  return SumRunPortable;
}

}  // namespace

void UsePortableContactSums(bool portable) { PortableSumsForced() = portable; }

ContactBody::ContactBody(std::span<const BodySegment> segments, const ControlPointSeries& motion) {
  if (segments.size() != static_cast<std::size_t>(kSegmentCount))
    throw Error("contact body: expected the " + std::to_string(kSegmentCount) +
                " segments of SPEC 3, got " + std::to_string(segments.size()));
  frame_count_ = motion.StepCount();
  if (frame_count_ == 0) throw Error("contact body: the motion has no frames");
  for (int s = 0; s < kSegmentCount; ++s) {
    const auto& points = segments[s].control_points;
    for (int number : points) {
      if (number < 1 || number > motion.point_count)
        throw Error(ErrorLocation{"", 0, "segment " + std::string(kSegmentNames[s])},
                    "control point " + std::to_string(number) + " is not in the motion (it has " +
                        std::to_string(motion.point_count) + " control points per frame)");
    }
    auto it = std::find_if(groups_.begin(), groups_.end(),
                           [&](const Group& g) { return g.control_points == points; });
    if (it == groups_.end()) {
      groups_.push_back({GroupNameOf(points), points});
      it = groups_.end() - 1;
    }
    segment_group_.push_back(static_cast<int>(it - groups_.begin()));
    rest_nodes_.push_back(segments[s].mesh.nodes);
  }
  const std::size_t group_count = groups_.size();
  frames_.resize(frame_count_ * group_count);
  rest_rotations_.resize(frames_.size());
  pivots_.resize(frames_.size());
  for (int k = 0; k < frame_count_; ++k) {
    for (std::size_t g = 0; g < group_count; ++g) {
      const auto& cp = groups_[g].control_points;
      frames_[k * group_count + g] =
          MakeThreePointFrame(motion.At(k, cp[0]), motion.At(k, cp[1]), motion.At(k, cp[2]),
                              FrameContext{groups_[g].name, k});
      rest_rotations_[k * group_count + g] =
          frames_[k * group_count + g].frame_from_world.transpose() * frames_[g].frame_from_world;
      pivots_[k * group_count + g] = motion.At(k, cp[0]);
    }
  }
  // a_n = X_n(0) - O(0) of the segment's group, contiguous per segment.
  for (int s = 0; s < kSegmentCount; ++s) {
    const Eigen::Vector3d& origin = frames_[segment_group_[s]].origin;
    std::vector<double>& offsets = rest_offsets_.emplace_back(3 * rest_nodes_[s].size());
    for (std::size_t i = 0; i < rest_nodes_[s].size(); ++i) {
      for (int c = 0; c < 3; ++c) offsets[3 * i + c] = rest_nodes_[s][i][c] - origin[c];
    }
  }
}

Eigen::Vector3d ContactBody::NodePosition(int frame, int segment, int node) const {
  const int g = segment_group_[segment];
  const std::size_t at = static_cast<std::size_t>(frame) * groups_.size() + g;
  return frames_[at].origin +
         rest_rotations_[at] * (rest_nodes_[segment][node] - frames_[g].origin);
}

Eigen::Vector3d ContactBody::ProximalPivot(int frame, int group) const {
  const ThreePointFrame& f = Frame(frame, group);
  if (groups_[group].name == "pelvis") return f.origin;
  return pivots_[static_cast<std::size_t>(frame) * groups_.size() + group];
}

void ContactBody::GroupWrenchesAboutOrigins(int frame, std::span<const NodalForce> forces,
                                            std::span<Wrench> wrenches) const {
  // r_n(k) = E(k)^T E(0) (X_n(0) - O(0)) = R a_n, so M = sum_n (R a_n) x f_n is bilinear in
  // a_n and f_n: with S = sum_n a_n f_n^T (per group), M_i = eps_ijk (R S)_jk. The nodes then
  // stream through one outer product each (no rotation per node); runs of one segment's
  // forces (the usual order) are summed in registers.
  thread_local std::vector<std::array<double, 12>> sums;  // per group: F (3), S row-major (9)
  sums.assign(groups_.size(), {});
  const NodalForce* f = forces.data();
  const std::size_t n = forces.size();
  const SumRun sum_run = ChosenSumRun();
  for (std::size_t i = 0; i < n;) {
    const int segment = f[i].segment;
    double run[12];
    i = sum_run(f, i, n, rest_offsets_[segment].data(), run);
    std::array<double, 12>& sum = sums[segment_group_[segment]];
    for (int c = 0; c < 12; ++c) sum[c] += run[c];
  }
  const std::size_t base = static_cast<std::size_t>(frame) * groups_.size();
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const std::array<double, 12>& sum = sums[g];
    const Eigen::Matrix3d rs =
        rest_rotations_[base + g] *
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(sum.data() + 3);
    wrenches[g].force = Eigen::Vector3d(sum[0], sum[1], sum[2]);
    wrenches[g].moment =
        Eigen::Vector3d(rs(1, 2) - rs(2, 1), rs(2, 0) - rs(0, 2), rs(0, 1) - rs(1, 0));
  }
}

ForcesByFrame SortForcesByFrame(std::vector<NodalForce> forces, int frame_count) {
  for (const NodalForce& f : forces) {
    if (f.frame < 0 || f.frame >= frame_count)
      throw Error(ErrorLocation{"", 0, "frame"}, "frame " + std::to_string(f.frame) +
                                                     " is outside the motion's frames 0.." +
                                                     std::to_string(frame_count - 1));
  }
  ForcesByFrame out;
  out.frame_begin.assign(frame_count + 1, 0);
  for (const NodalForce& f : forces) ++out.frame_begin[f.frame + 1];
  for (int k = 0; k < frame_count; ++k) out.frame_begin[k + 1] += out.frame_begin[k];
  out.forces.resize(forces.size());
  std::vector<int> next(out.frame_begin.begin(), out.frame_begin.end() - 1);
  for (const NodalForce& f : forces) out.forces[next[f.frame]++] = f;  // stable counting sort
  return out;
}

void ContactTorqueOptions::Check() const {
  if (!(std::isfinite(fps) && fps > 0))
    throw Error(ErrorLocation{"", 0, "fps"}, "must be a finite number above 0");
}

Eigen::MatrixXd JointRates(const JointAngleHistory& history, double fps) {
  const int n = history.dof_count;
  const int steps = history.StepCount();
  Eigen::MatrixXd rates = Eigen::MatrixXd::Zero(n, steps);
  auto q = [&](int k) { return Eigen::Map<const Eigen::VectorXd>(history.Step(k), n); };
  if (steps < 2) return rates;
  if (steps == 2) {
    rates.col(0) = rates.col(1) = (q(1) - q(0)) * fps;
    return rates;
  }
  for (int k = 1; k + 1 < steps; ++k) rates.col(k) = (q(k + 1) - q(k - 1)) * (0.5 * fps);
  rates.col(0) = (-3.0 * q(0) + 4.0 * q(1) - q(2)) * (0.5 * fps);
  rates.col(steps - 1) = (3.0 * q(steps - 1) - 4.0 * q(steps - 2) + q(steps - 3)) * (0.5 * fps);
  return rates;
}

void GeneralisedForces(const DhModel& model, const double* q, const ContactBody& body,
                       std::span<const Wrench> wrenches, Eigen::Ref<Eigen::VectorXd> tau) {
  const int n = model.DofCount();
  thread_local std::vector<RigidTransform<double>> frames;
  frames.resize(n);
  ComputeDofFrames<double>(model, q, nullptr, nullptr, frames.data());
  tau.setZero();
  for (int g = 0; g < body.GroupCount(); ++g) {
    const Wrench& w = wrenches[g];
    if (w.force.isZero(0.0) && w.moment.isZero(0.0)) continue;
    std::array<Eigen::Vector3d, 3> p;
    std::array<Eigen::Matrix3Xd, 3> jacobian;
    for (int c = 0; c < 3; ++c) {
      const int number = body.GroupControlPoints(g)[c];
      const DhControlPoint* point = model.FindControlPoint(ControlPointName(number));
      if (point == nullptr)
        throw Error(model.control_points_location,
                    "DH model '" + model.name + "' defines no control point '" +
                        std::string(ControlPointName(number)) + "' (group " + body.GroupName(g) +
                        " needs it)");
      p[c] = ControlPointInScan(model, frames.data(), *point);
      jacobian[c] = ControlPointJacobianInScan(model, frames.data(), *point);
    }
    // tau_j += dO/dq_j . F + w_j . M, column by column (DOFs that move none of the three
    // points have zero columns and contribute nothing).
    for (int j = 0; j < n; ++j) {
      if (jacobian[0].col(j).isZero(0.0) && jacobian[1].col(j).isZero(0.0) &&
          jacobian[2].col(j).isZero(0.0))
        continue;
      const FrameTwist twist = ThreePointFrameTwist(p[0], p[1], p[2], jacobian[0].col(j),
                                                    jacobian[1].col(j), jacobian[2].col(j));
      tau[j] += twist.origin_velocity.dot(w.force) + twist.angular_velocity.dot(w.moment);
    }
  }
}

GroupWrenchSeries ComputeGroupWrenches(const ContactBody& body, const ForcesByFrame& forces) {
  return ComputeGroupWrenches(body, [&forces](int k) { return forces.Frame(k); });
}

namespace {

// The series of group wrenches about the proximal pivots in group axes, from the wrenches about
// the frame origins in scan axes (frame-major, as GroupWrenchSeries).
GroupWrenchSeries AboutPivotsInGroupAxes(const ContactBody& body, std::vector<Wrench> wrenches) {
  GroupWrenchSeries out;
  for (int g = 0; g < body.GroupCount(); ++g) out.group_names.push_back(body.GroupName(g));
  out.frame_count = body.FrameCount();
  const std::size_t groups = body.GroupCount();
  out.wrenches = std::move(wrenches);
  tbb::parallel_for(0, out.frame_count, [&](int k) {
    for (std::size_t g = 0; g < groups; ++g) {
      const ThreePointFrame& frame = body.Frame(k, static_cast<int>(g));
      Wrench& w = out.wrenches[k * groups + g];
      // M_pivot = M_O + (O - pivot) x F; then both into the group's axes (rows e1, e2, e3).
      const Eigen::Vector3d moment =
          w.moment + (frame.origin - body.ProximalPivot(k, static_cast<int>(g))).cross(w.force);
      w = {frame.frame_from_world * w.force, frame.frame_from_world * moment};
    }
  });
  return out;
}

}  // namespace

GroupWrenchSeries ComputeGroupWrenches(const ContactBody& body, const ForcesAtFrame& forces_at) {
  const std::size_t groups = body.GroupCount();
  std::vector<Wrench> about_origins(body.FrameCount() * groups);
  tbb::parallel_for(0, body.FrameCount(), [&](int k) {
    body.GroupWrenchesAboutOrigins(k, forces_at(k),
                                   std::span<Wrench>(about_origins.data() + k * groups, groups));
  });
  return AboutPivotsInGroupAxes(body, std::move(about_origins));
}

ContactTorques ComputeContactTorques(const DhModel& model, const JointAngleHistory& history,
                                     const ContactBody& body, const ForcesByFrame& forces,
                                     const ContactTorqueOptions& options) {
  return ComputeContactTorques(
      model, history, body, [&forces](int k) { return forces.Frame(k); }, options);
}

ContactTorques ComputeContactTorques(const DhModel& model, const JointAngleHistory& history,
                                     const ContactBody& body, const ForcesAtFrame& forces_at,
                                     const ContactTorqueOptions& options) {
  options.Check();
  if (history.dof_count != model.DofCount())
    throw Error("joint-angle history has " + std::to_string(history.dof_count) +
                " values per step, DH model '" + model.name + "' has " +
                std::to_string(model.DofCount()) + " DOFs");
  if (history.StepCount() != body.FrameCount())
    throw Error("contact body has " + std::to_string(body.FrameCount()) +
                " frames, the joint-angle history " + std::to_string(history.StepCount()));
  const int n = model.DofCount();
  const int frames = body.FrameCount();
  ContactTorques out;
  for (const DhDof& dof : model.dofs) {
    out.dof_names.push_back(dof.name);
    out.dof_types.push_back(dof.type);
  }
  out.frame_count = frames;
  out.fps = options.fps;
  out.tau = Eigen::MatrixXd::Zero(n, frames);
  out.dq_dt = JointRates(history, options.fps);
  const std::size_t groups = body.GroupCount();
  // Check the control points once, before the parallel loop (an Error there would be lost).
  for (std::size_t g = 0; g < groups; ++g) {
    for (int number : body.GroupControlPoints(static_cast<int>(g))) {
      if (model.FindControlPoint(ControlPointName(number)) == nullptr)
        throw Error(model.control_points_location,
                    "DH model '" + model.name + "' defines no control point '" +
                        std::string(ControlPointName(number)) + "' (group " +
                        body.GroupName(static_cast<int>(g)) + " needs it)");
    }
  }
  // Each frame's nodes are reduced once: the wrenches about the origins give tau and, kept,
  // the group series.
  std::vector<Wrench> about_origins(frames * groups);
  tbb::parallel_for(tbb::blocked_range<int>(0, frames), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k != r.end(); ++k) {
      const std::span<Wrench> wrenches(about_origins.data() + k * groups, groups);
      body.GroupWrenchesAboutOrigins(k, forces_at(k), wrenches);
      GeneralisedForces(model, history.Step(k), body, wrenches, out.tau.col(k));
    }
  });
  out.power = out.tau.cwiseProduct(out.dq_dt);
  out.total_power = out.power.colwise().sum().transpose();
  // Trapezoidal rule over frames spaced 1/fps.
  out.work = Eigen::VectorXd::Zero(n);
  for (int k = 0; k + 1 < frames; ++k)
    out.work += 0.5 * (out.power.col(k) + out.power.col(k + 1)) / options.fps;
  for (int i = 0; i < n; ++i) {
    const std::string joint = JointOfDof(model.dofs[i].name);
    auto it = std::find_if(out.joints.begin(), out.joints.end(),
                           [&](const JointWork& j) { return j.name == joint; });
    if (it == out.joints.end()) {
      out.joints.push_back({joint, {}, 0.0, 0.0});
      it = out.joints.end() - 1;
    }
    it->dofs.push_back(i);
    it->work += out.work[i];
  }
  for (JointWork& joint : out.joints) {
    for (int k = 0; k < frames; ++k) {
      double p = 0.0;
      for (int i : joint.dofs) p += out.power(i, k);
      joint.peak_power = std::max(joint.peak_power, std::abs(p));
    }
  }
  out.groups = AboutPivotsInGroupAxes(body, std::move(about_origins));
  return out;
}

}  // namespace mannequin
