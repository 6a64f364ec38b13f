#include "retarget/retarget_feet.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "retarget/retarget_root.h"

namespace mannequin {
namespace {

void RequirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw Error(std::string(name) + " must be positive, got " + std::to_string(value));
  }
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// Speed (m/s) of every frame of `track` by central differences over +-half frames.
std::vector<double> Speeds(const std::vector<Eigen::Vector3d>& track, int half, double rate_hz) {
  const int n = static_cast<int>(track.size());
  std::vector<double> speed(n, 0.0);
  for (int t = 0; t < n; ++t) {
    const int a = std::max(0, t - half);
    const int b = std::min(n - 1, t + half);
    if (b > a) speed[t] = (track[b] - track[a]).norm() * rate_hz / (b - a);
  }
  return speed;
}

// Smooth 0 -> 1 over u in [0, 1].
double SmoothStep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

const DhControlPoint& JointPoint(const DhModel& model, int joint) {
  return model.RequireControlPoint(kJoints[joint].name);
}

std::vector<bool> AncestorsOrSelf(const DhModel& model, int dof) {
  std::vector<bool> on(model.DofCount(), false);
  for (int k = dof; k >= 0; k = model.dofs[k].parent) on[k] = true;
  return on;
}

// How much each frame of one foot is planted and where: the weight ramps up over `blend`
// frames before each stance and down after it; a frame between two stances takes the nearer.
struct PlantPlan {
  std::vector<double> weight;
  std::vector<Eigen::Vector3d> anchor;
};

PlantPlan PlanFoot(const std::vector<Stance>& stances, const std::vector<Eigen::Vector3d>& free,
                   double floor_z, int blend) {
  const int n = static_cast<int>(free.size());
  PlantPlan plan{std::vector<double>(n, 0.0), std::vector<Eigen::Vector3d>(n)};
  for (const Stance& s : stances) {
    const Eigen::Vector3d anchor(free[s.begin].x(), free[s.begin].y(), floor_z);
    for (int t = std::max(0, s.begin - blend); t < std::min(n, s.end + blend); ++t) {
      double w = 1.0;
      if (t < s.begin) w = SmoothStep(static_cast<double>(t - (s.begin - blend - 1)) / (blend + 1));
      if (t >= s.end) w = SmoothStep(static_cast<double>(s.end + blend - t) / (blend + 1));
      if (w > plan.weight[t]) {
        plan.weight[t] = w;
        plan.anchor[t] = anchor;
      }
    }
  }
  return plan;
}

}  // namespace

void StanceOptions::Check() const {
  RequirePositive(stance_speed, "stance_speed");
  RequirePositive(stance_height, "stance_height");
  RequirePositive(smoothing_s, "smoothing_s");
  RequirePositive(min_stance_s, "min_stance_s");
  if (!(floor_quantile >= 0.0 && floor_quantile < 1.0)) {
    throw Error("floor_quantile must be in [0, 1), got " + std::to_string(floor_quantile));
  }
}

void FootPlantOptions::Check() const {
  if (!(blend_s >= 0.0) || !std::isfinite(blend_s)) {
    throw Error("blend_s must not be negative, got " + std::to_string(blend_s));
  }
}

FootStances DetectStances(const std::array<std::vector<Eigen::Vector3d>, kSideCount>& ankles,
                          double rate_hz, double leg_length, const StanceOptions& options) {
  options.Check();
  RequirePositive(rate_hz, "the motion's rate (Hz)");
  RequirePositive(leg_length, "the leg length (m)");
  if (ankles[0].size() != ankles[1].size()) throw Error("the two ankle tracks differ in length");
  const int half = std::max(1, static_cast<int>(std::lround(options.smoothing_s * rate_hz)));
  const int shortest = std::max(2, static_cast<int>(std::ceil(options.min_stance_s * rate_hz)));
  FootStances out;
  for (int side = 0; side < kSideCount; ++side) {
    const std::vector<Eigen::Vector3d>& track = ankles[side];
    std::vector<double> heights;
    heights.reserve(track.size());
    for (const Eigen::Vector3d& p : track) heights.push_back(p.z());
    out.ankle_floor_z[side] = Quantile(heights, options.floor_quantile);
    const std::vector<double> speed = Speeds(track, half, rate_hz);
    const int n = static_cast<int>(track.size());
    int run = -1;
    for (int t = 0; t <= n; ++t) {
      const bool planted =
          t < n && speed[t] < options.stance_speed * leg_length &&
          heights[t] - out.ankle_floor_z[side] < options.stance_height * leg_length;
      if (planted && run < 0) run = t;
      if (!planted && run >= 0) {
        if (t - run >= shortest) out.stances[side].push_back({run, t});
        run = -1;
      }
    }
  }
  return out;
}

FootFigures MeasureFeet(const std::array<std::vector<Eigen::Vector3d>, kSideCount>& ankles,
                        const FootStances& stances,
                        const std::array<double, kSideCount>& ankle_floor_z) {
  FootFigures out;
  for (int side = 0; side < kSideCount; ++side) {
    const std::vector<Eigen::Vector3d>& track = ankles[side];
    for (const Stance& s : stances.stances[side]) {
      ++out.stance_count;
      const Eigen::Vector2d start = track[s.begin].head<2>();
      for (int t = s.begin; t < s.end && t < static_cast<int>(track.size()); ++t) {
        out.skating_per_foot[side] =
            std::max(out.skating_per_foot[side], (track[t].head<2>() - start).norm());
      }
    }
    for (const Eigen::Vector3d& p : track) {
      out.floor_penetration = std::max(out.floor_penetration, ankle_floor_z[side] - p.z());
    }
    out.skating = std::max(out.skating, out.skating_per_foot[side]);
  }
  return out;
}

std::vector<int> LegChainDofs(const DhModel& model, int side) {
  const std::vector<bool> to_ankle =
      AncestorsOrSelf(model, JointPoint(model, kAnkleJoints[side]).dof);
  const std::vector<bool> to_hip = AncestorsOrSelf(model, JointPoint(model, kHipJoints[side]).dof);
  std::vector<int> out;
  for (int i = 0; i < model.DofCount(); ++i) {
    if (to_ankle[i] && !to_hip[i]) out.push_back(i);
  }
  if (out.empty()) {
    throw Error(model.control_points_location, "DH model '" + model.name + "': no DOF moves the " +
                                                   std::string(kSidePrefixes[side]) +
                                                   "ankle but not the hip");
  }
  return out;
}

FootPlantResult PlantFeet(const DhModel& model, const FootStances& stances,
                          const std::array<double, kSideCount>& ankle_floor_z,
                          JointAngleHistory& history, const LegChainSolver& solve,
                          const FootPlantOptions& options) {
  options.Check();
  RequirePositive(history.rate_hz, "the history's rate (Hz)");
  const int blend = static_cast<int>(std::lround(options.blend_s * history.rate_hz));
  FootPlantResult result;
  for (int side = 0; side < kSideCount; ++side) {
    const std::vector<Eigen::Vector3d> free = JointTrack(model, history, kAnkleJoints[side]);
    const PlantPlan plan = PlanFoot(stances.stances[side], free, ankle_floor_z[side], blend);
    result.stances += static_cast<int>(stances.stances[side].size());
    const std::vector<int> chain = LegChainDofs(model, side);
    const int n = static_cast<int>(free.size());
    for (int t = 0; t < n;) {
      if (plan.weight[t] <= 0.0) {
        ++t;
        continue;
      }
      LegChainGoals goals{side, chain, t, {}, {}};
      for (; t < n && plan.weight[t] > 0.0; ++t) {
        const double w = plan.weight[t];
        goals.ankle_goal.push_back((1.0 - w) * free[t] + w * plan.anchor[t]);
        goals.weight.push_back(w);
      }
      result.frames_resolved += static_cast<int>(goals.ankle_goal.size());
      solve(model, goals, history);
    }
  }
  return result;
}

}  // namespace mannequin
