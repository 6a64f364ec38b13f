// mannequin torques --mannequin DIR --forces F --out T.json [--report R.md] [--fps F]
//   (--model MODEL.yaml --angles HISTORY | --data DATA)
// Resolves the nodal forces of a contact model (docs/contact.md) through the kinematics: with
// a DH model and its joint-angle history, the generalised force on every DOF per frame, its
// power and work over the motion; with animation data alone (mocap), the net force and moment
// on each group about its proximal joint. DIR is the mannequin aligned to the motion's first
// frame, as `animate` takes it.
#include "workflows/torques.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "retarget/option_fields.h"

namespace mannequin::app {

void AddTorquesCommand(CLI::App& root, const std::string& name, int& exit_code) {
  using Options = TorquesRequest;
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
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
  AddOptionFlag(cmd, ContactTorqueOptionFields(), "fps", options->torques, ShowingDefault());
  OnRun(cmd, options, exit_code, [](TorquesRequest& request) {
    const TorquesResult r = RunTorques(request, StderrLog());
    if (r.per_dof) {
      std::cout << "torques on " << r.dof_count << " DOFs from " << r.force_count
                << " nodal forces over " << r.frame_count << " frames: total work " << r.work_j
                << " J: " << request.out << ", " << r.report << "\n";
    } else {
      std::cout << "group wrenches of " << r.force_count << " nodal forces over " << r.frame_count
                << " frames: " << request.out << ", " << r.report << "\n";
    }
    return 0;
  });
}

}  // namespace mannequin::app
