#include "calib/scan_joints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "body/edge_loops.h"
#include "core/error.h"

namespace mannequin {
namespace {

// The foot's nodes within `band` of its lowest node along `up` (global frame).
std::vector<Eigen::Vector3d> SoleNodes(const BodySegment& foot, const Eigen::Vector3d& up,
                                       double band) {
  const std::vector<Eigen::Vector3d> world = foot.WorldNodes();
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : world) lowest = std::min(lowest, up.dot(p));
  std::vector<Eigen::Vector3d> sole;
  for (const Eigen::Vector3d& p : world) {
    if (up.dot(p) <= lowest + band) sole.push_back(p);
  }
  return sole;
}

}  // namespace

void ScanJointOptions::Check() const {
  if (!(match_tolerance > 0.0) || !std::isfinite(match_tolerance)) {
    throw Error("scan joints: match_tolerance must be a positive distance in metres");
  }
  if (!up.allFinite() || std::abs(up.norm() - 1.0) > 1e-9) {
    throw Error("scan joints: up must be a unit vector");
  }
  if (!(sole_band >= 0.0) || !std::isfinite(sole_band)) {
    throw Error("scan joints: sole_band must be a distance >= 0 in metres");
  }
}

ScanJoints FindScanJoints(const std::vector<BodySegment>& segments,
                          const ScanJointOptions& options) {
  options.Check();
  if (segments.size() != static_cast<std::size_t>(kSegmentCount)) {
    throw Error("scan joints: expected " + std::to_string(kSegmentCount) + " segments, got " +
                std::to_string(segments.size()));
  }
  std::array<std::vector<EdgeLoop>, kSegmentCount> loops;
  double highest = -std::numeric_limits<double>::infinity();
  for (int s = 0; s < kSegmentCount; ++s) {
    const Mesh world = segments[s].WorldMesh();
    if (world.nodes.empty()) {
      throw Error("segment '" + std::string(kSegmentNames[s]) + "' has no nodes");
    }
    for (const Eigen::Vector3d& p : world.nodes) highest = std::max(highest, options.up.dot(p));
    EdgeLoopResult found = FindEdgeLoops(world);
    if (!found.diagnostics.open_chains.empty()) {
      const auto& chain = found.diagnostics.open_chains.front();
      std::ostringstream msg;
      msg << "segment '" << kSegmentNames[s]
          << "': an edge is not one closed loop (open boundary chain from node "
          << world.NumberOf(chain.front()) << " to node " << world.NumberOf(chain.back()) << ", "
          << chain.size() << " nodes)";
      throw Error(msg.str());
    }
    loops[s] = std::move(found.loops);
  }
  ScanJoints out;
  for (int j = 0; j < kJointCount; ++j) {
    const JointSpec& joint = kJoints[j];
    const int a = *SegmentIndex(joint.proximal_segment);
    const int b = *SegmentIndex(joint.distal_segment);
    double best = std::numeric_limits<double>::infinity();
    const EdgeLoop* best_loop = nullptr;
    for (const EdgeLoop& la : loops[a]) {
      for (const EdgeLoop& lb : loops[b]) {
        const double d = (la.centroid - lb.centroid).norm();
        if (d < best) {
          best = d;
          best_loop = &la;
        }
      }
    }
    if (best_loop == nullptr || best > options.match_tolerance) {
      std::ostringstream msg;
      msg << "joint '" << joint.name << "': no edge loop of '" << joint.proximal_segment << "' ("
          << loops[a].size() << " loops) coincides with one of '" << joint.distal_segment << "' ("
          << loops[b].size() << " loops)";
      if (best_loop != nullptr) msg << "; closest centroids are " << best * 1000.0 << " mm apart";
      throw Error(msg.str());
    }
    out.centroid[j] = best_loop->centroid;
    out.loop_length[j] = best_loop->length;
  }
  for (int side = 0; side < 2; ++side) {
    out.sole[side] = SoleNodes(segments[kFootSegments[side]], options.up, options.sole_band);
  }
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& sole : out.sole) {
    for (const Eigen::Vector3d& p : sole) lowest = std::min(lowest, options.up.dot(p));
  }
  if (std::isfinite(lowest)) out.stature = highest - lowest;
  return out;
}

ScanJoints FindScanJoints(const std::array<BodySegment, kSegmentCount>& segments,
                          const ScanJointOptions& options) {
  return FindScanJoints(std::vector<BodySegment>(segments.begin(), segments.end()), options);
}

}  // namespace mannequin
