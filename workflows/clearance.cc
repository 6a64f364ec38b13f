#include "workflows/clearance.h"

#include <cmath>
#include <sstream>

#include "body/body_model.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/contact/nodal_forces_file.h"
#include "io/legacy/data_file.h"
#include "io/mesh/gltf.h"
#include "io/mesh/obj.h"
#include "io/mesh/point_cache.h"
#include "io/progress.h"
#include "io/report/clearance_report.h"
#include "workflows/animation_parts.h"

namespace mannequin {
namespace {

// The cache's sample i is data frame first + i * stride: both whole numbers, inside the data.
AnimationOptions CacheFrames(const std::string& path, const Pc2Header& header, int data_steps,
                             int rest_frame) {
  const double first = header.start_frame, stride = header.sample_rate;
  if (header.samples < 1 || header.points < 1)
    throw Error(ErrorLocation{path, 0, "header"}, "expected at least one frame and one point");
  if (first != std::round(first) || first < 0)
    throw Error(ErrorLocation{path, 0, "start frame"},
                "expected a data frame (a whole number >= 0)");
  if (stride != std::round(stride) || stride < 1)
    throw Error(ErrorLocation{path, 0, "sample rate"},
                "expected whole data frames (>= 1) between samples");
  AnimationOptions animation;
  animation.stride = static_cast<int>(stride);
  animation.frames.begin = static_cast<int>(first);
  animation.frames.end = static_cast<int>(first + stride * (header.samples - 1)) + 1;
  if (*animation.frames.end > data_steps)
    throw Error(ErrorLocation{path, 0, "frames"},
                "reaches data frame " + std::to_string(*animation.frames.end - 1) +
                    ", the data has " + std::to_string(data_steps) + " frames");
  animation.rest_step = rest_frame;
  return animation;
}

std::string PenaltyForcesText(const std::vector<NodalForce>& forces,
                              std::span<const BodySegment> segments,
                              const ClearanceOptions& options) {
  std::ostringstream header;
  header << "# mannequin clearance: penalty contact forces of the garment on the body\n"
         << "# f = -k e n on the skin node nearest each garment vertex with e = d - distance > 0\n"
         << "# (n the outward skin normal; distance signed, negative inside the body)\n"
         << "# k " << options.stiffness << " N/m, d (contact distance) " << options.contact_distance
         << " m\n";
  return header.str() + FormatNodalForces(forces, segments);
}

}  // namespace

std::string_view GarmentAxesName(GarmentAxes axes) {
  return axes == GarmentAxes::kScan ? "scan" : axes == GarmentAxes::kGltf ? "gltf" : "blender";
}

Eigen::Matrix3d ScanFromGarment(GarmentAxes axes) {
  if (axes == GarmentAxes::kGltf) return GltfFromScan().transpose();
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  // Blender's glTF import: (X, Y, Z)_blender = (X, -Z, Y)_glTF = (y, -x, z)_scan.
  if (axes == GarmentAxes::kBlender) m << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return m;
}

ClearanceResult RunClearance(const ClearanceRequest& request, const WorkflowLog& log) {
  request.clearance.Check();
  AnimationParts parts = LoadAnimationParts(request.mannequin, request.patches);
  ControlPointSeries data = ReadDataFile(request.data);
  const Mesh garment_mesh = ReadObjFile(request.garment_mesh);
  const Pc2Cache cache = ReadPc2File(request.garment);
  if (cache.header.points != static_cast<int>(garment_mesh.nodes.size()))
    throw Error(ErrorLocation{request.garment, 0, "points"},
                "has " + std::to_string(cache.header.points) + " points per frame, " +
                    request.garment_mesh + " " + std::to_string(garment_mesh.nodes.size()) +
                    " vertices");
  const AnimationOptions animation =
      CacheFrames(request.garment, cache.header, data.StepCount(), request.rest_frame);
  ClearanceResult result;
  result.garment_vertices = cache.header.points;
  result.floor = ChooseFloorShift(parts, data, animation, request.floor);
  ApplyFloorShift(result.floor, parts, data);
  if (result.floor.from != "kept")
    log.Note("body on the floor (" + result.floor.from + "): shifted " +
             std::to_string(result.floor.shift_z) + " m along z, as animate does");
  const RigidAnimator animator(ToAnimatedParts(parts), data, animation);
  const GarmentClearance clearance(animator, parts.segments, [&] {
    ClearanceOptions options = request.clearance;
    options.forces = !request.forces.empty();
    return options;
  }());
  const Eigen::Matrix3d scan_from_garment = ScanFromGarment(request.axes);
  ProgressBar progress("clearance", animator.StepCount());
  std::vector<NodalForce> forces;
  for (int k = 0; k < animator.StepCount(); ++k) {
    const Eigen::Matrix3Xd garment = scan_from_garment * cache.frames[k].cast<double>();
    result.frames.push_back(clearance.Measure(k, garment));
    auto& frame_forces = result.frames.back().forces;
    forces.insert(forces.end(), frame_forces.begin(), frame_forces.end());
    frame_forces.clear();
    progress.Update(k + 1);
  }
  progress.Finish();
  ClearanceReport report{result.frames,
                         result.garment_vertices,
                         request.clearance.contact_distance,
                         std::string(GarmentAxesName(request.axes)),
                         result.floor.shift_z,
                         result.floor.from};
  if (!request.out.empty()) WriteStringAtomically(request.out, ClearanceJson(report));
  if (!request.forces.empty()) {
    std::vector<BodySegment> segments(parts.segments.begin(),
                                      parts.segments.begin() + kSegmentCount);
    WriteStringAtomically(request.forces, PenaltyForcesText(forces, segments, request.clearance));
    result.forces_written = static_cast<int>(forces.size());
  }
  return result;
}

std::vector<WorkflowOutput> ClearanceOutputs(const ClearanceRequest& request) {
  return NonEmptyOutputs({{"report", request.out}, {"forces", request.forces}});
}

}  // namespace mannequin
