#include "workflows/torques.h"

#include <filesystem>

#include "body/body_model.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/contact/nodal_forces_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/report/torques_report.h"
#include "retarget/dh_control_points.h"

namespace mannequin {
namespace {

std::vector<BodySegment> WorldSegments(const std::string& directory) {
  const MannequinSegments segments = ReadMannequinDirectory(directory);
  std::vector<BodySegment> out(segments.begin(), segments.end());
  for (BodySegment& s : out) s.MoveToWorld();
  return out;
}

std::string ReportPath(const TorquesRequest& request) {
  return request.report.empty()
             ? std::filesystem::path(request.out).replace_extension(".md").string()
             : request.report;
}

// The mannequin driven by `motion`; a bad motion is named by its file.
ContactBody BuildBody(const std::vector<BodySegment>& segments, const ControlPointSeries& motion,
                      const std::string& source) {
  try {
    return ContactBody(segments, motion);
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
}

ForcesByFrame ReadForces(const TorquesRequest& request, const std::vector<BodySegment>& segments,
                         const ContactBody& body) {
  return SortForcesByFrame(ReadNodalForcesFile(request.forces, segments, body.FrameCount()),
                           body.FrameCount());
}

std::string Title(const TorquesRequest& request) {
  return std::filesystem::path(request.forces).filename().string();
}

// Animation data alone: each group's net force and moment about its proximal joint.
TorquesResult GroupWrenches(const TorquesRequest& request,
                            const std::vector<BodySegment>& segments) {
  const ControlPointSeries motion = ReadDataFile(request.data, kControlPointCount);
  const ContactBody body = BuildBody(segments, motion, request.data);
  const ForcesByFrame forces = ReadForces(request, segments, body);
  const GroupWrenchSeries groups = ComputeGroupWrenches(body, forces);
  const double fps = request.torques.fps;
  WriteStringAtomically(request.out, GroupWrenchesJson(groups, fps));
  WriteStringAtomically(ReportPath(request), GroupWrenchesMarkdown(groups, fps, Title(request)));
  return {false,
          0,
          static_cast<int>(forces.forces.size()),
          body.FrameCount(),
          0.0,
          ReportPath(request)};
}

// A DH model and its history: the generalised force on every DOF, its power and work.
TorquesResult DofTorques(const TorquesRequest& request, const std::vector<BodySegment>& segments) {
  const DhModel dh = ReadDhModelFile(request.model);
  const JointAngleHistory history = ReadJointAngleHistory(request.angles, dh);
  const DhControlPointResult motion = DhControlPoints(dh, history);
  const ContactBody body = BuildBody(segments, motion.series, request.angles);
  const ForcesByFrame forces = ReadForces(request, segments, body);
  const ContactTorques torques = ComputeContactTorques(dh, history, body, forces, request.torques);
  WriteStringAtomically(request.out, TorquesJson(torques));
  WriteStringAtomically(ReportPath(request), TorquesMarkdown(torques, Title(request)));
  return {true,
          dh.DofCount(),
          static_cast<int>(forces.forces.size()),
          body.FrameCount(),
          torques.work.sum(),
          ReportPath(request)};
}

}  // namespace

TorquesResult RunTorques(const TorquesRequest& request, const WorkflowLog&) {
  request.torques.Check();
  if (request.data.empty() && request.model.empty())
    throw Error(ErrorLocation{"", 0, "--model"}, "needed with --angles (or --data for mocap)");
  const std::vector<BodySegment> segments = WorldSegments(request.mannequin);
  return request.data.empty() ? DofTorques(request, segments) : GroupWrenches(request, segments);
}

std::vector<WorkflowOutput> TorquesOutputs(const TorquesRequest& request) {
  return NonEmptyOutputs({{"torques", request.out}, {"report", ReportPath(request)}});
}

}  // namespace mannequin
