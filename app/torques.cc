// mannequin torques --mannequin DIR --forces F --out T.json [--report R.md] [--fps F]
//   (--model MODEL.yaml --angles HISTORY | --data DATA)
// Resolves the nodal forces of a contact model (docs/contact.md) through the kinematics: with
// a DH model and its joint-angle history, the generalised force on every DOF per frame, its
// power and work over the motion; with animation data alone (mocap), the net force and moment
// on each group about its proximal joint. DIR is the mannequin aligned to the motion's first
// frame, as `animate` takes it.
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "body/body_model.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/contact/nodal_forces_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/report/torques_report.h"
#include "retarget/contact_loads.h"
#include "retarget/dh_control_points.h"

namespace mannequin::app {
namespace {

std::vector<BodySegment> WorldSegments(const std::string& directory) {
  const MannequinSegments segments = ReadMannequinDirectory(directory);
  std::vector<BodySegment> out(segments.begin(), segments.end());
  for (BodySegment& s : out) s.MoveToWorld();
  return out;
}

}  // namespace

void AddTorquesCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string mannequin, forces, out, report, model, angles, data;
    ContactTorqueOptions torques;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, "torques",
      "Clothing nodal forces -> generalised forces on every DOF (tau = sum J^T f), power and "
      "work; or, for mocap data, net force and moment on each group (docs/contact.md)");
  cmd->add_option("--mannequin", options->mannequin,
                  "Directory with the 15 <segment>.seg files, aligned to the motion's first frame")
      ->required()
      ->check(ExistingDirectoryCheck());
  cmd->add_option("--forces", options->forces,
                  "Nodal forces file: 'frame segment node fx fy fz' lines (N, scan axes), or "
                  "the binary form (docs/contact.md 3.1)")
      ->required()
      ->check(ExistingFileCheck());
  cmd->add_option("--out", options->out, "Torques JSON to write")->required();
  cmd->add_option("--report", options->report,
                  "Markdown report to write (default: --out with the extension .md)");
  auto* model = cmd->add_option("--model", options->model, "DH model YAML (SPEC 5)")
                    ->check(ExistingFileCheck());
  auto* angles = cmd->add_option("--angles", options->angles, "Joint-angle history (SPEC 4.4)")
                     ->check(ExistingFileCheck());
  auto* data = cmd->add_option("--data", options->data,
                               "Animation data file (SPEC 4.3) of a mocap-driven motion")
                   ->check(ExistingFileCheck());
  model->needs(angles);
  angles->needs(model);
  data->excludes(model)->excludes(angles);
  cmd->add_option("--fps", options->torques.fps, "Frames per second of the motion")
      ->capture_default_str();
  OnRun(cmd, options, exit_code, [data](Options& o) {
    o.torques.Check();
    if (data->count() == 0 && o.model.empty())
      throw Error(ErrorLocation{"", 0, "--model"}, "needed with --angles (or --data for mocap)");
    const std::string report = o.report.empty()
                                   ? std::filesystem::path(o.out).replace_extension(".md").string()
                                   : o.report;
    const std::vector<BodySegment> segments = WorldSegments(o.mannequin);
    const std::string title = std::filesystem::path(o.forces).filename().string();
    auto build_body = [&](const ControlPointSeries& motion, const std::string& source) {
      try {
        return ContactBody(segments, motion);
      } catch (const Error& e) {
        throw Error(source + ": " + e.what());
      }
    };
    if (data->count() > 0) {
      const ControlPointSeries motion = ReadDataFile(o.data, kControlPointCount);
      const ContactBody body = build_body(motion, o.data);
      const ForcesByFrame forces = SortForcesByFrame(
          ReadNodalForcesFile(o.forces, segments, body.FrameCount()), body.FrameCount());
      const GroupWrenchSeries groups = ComputeGroupWrenches(body, forces);
      WriteStringAtomically(o.out, GroupWrenchesJson(groups, o.torques.fps));
      WriteStringAtomically(report, GroupWrenchesMarkdown(groups, o.torques.fps, title));
      std::cout << "group wrenches of " << forces.forces.size() << " nodal forces over "
                << body.FrameCount() << " frames: " << o.out << ", " << report << "\n";
      return 0;
    }
    const DhModel dh = ReadDhModelFile(o.model);
    const JointAngleHistory history = ReadJointAngleHistory(o.angles, dh);
    const DhControlPointResult motion = DhControlPoints(dh, history);
    const ContactBody body = build_body(motion.series, o.angles);
    const ForcesByFrame forces = SortForcesByFrame(
        ReadNodalForcesFile(o.forces, segments, body.FrameCount()), body.FrameCount());
    const ContactTorques torques = ComputeContactTorques(dh, history, body, forces, o.torques);
    WriteStringAtomically(o.out, TorquesJson(torques));
    WriteStringAtomically(report, TorquesMarkdown(torques, title));
    std::cout << "torques on " << dh.DofCount() << " DOFs from " << forces.forces.size()
              << " nodal forces over " << body.FrameCount() << " frames: total work "
              << torques.work.sum() << " J: " << o.out << ", " << report << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
