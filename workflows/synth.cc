#include "workflows/synth.h"

#include <filesystem>

#include "io/config/joint_centres_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"

namespace mannequin {

SynthResult RunSynth(const SynthRequest& request, const WorkflowLog&) {
  const SyntheticMannequin m = GenerateSyntheticMannequin(request.synth);
  WriteMannequinDirectory(request.out, m.segments);
  const std::filesystem::path dir(request.out);
  WriteJointCentresFile((dir / "joints.yaml").string(), m.joints);
  ControlPointSeries neutral;
  neutral.point_count = kControlPointCount;
  neutral.AppendStep(
      {m.joints.neutral_control_points.begin(), m.joints.neutral_control_points.end()});
  WriteDataFile((dir / "control_points.dat").string(), neutral);
  SynthResult result;
  for (const BodySegment& s : m.segments) {
    result.node_count += static_cast<int>(s.mesh.nodes.size());
    result.polygon_count += static_cast<int>(s.mesh.polygons.size());
  }
  return result;
}

std::vector<WorkflowOutput> SynthOutputs(const SynthRequest& request) {
  if (request.out.empty()) return {};
  const std::filesystem::path dir(request.out);
  return {{"mannequin", request.out},
          {"joints", (dir / "joints.yaml").string()},
          {"data", (dir / "control_points.dat").string()}};
}

}  // namespace mannequin
