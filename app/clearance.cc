// mannequin clearance --mannequin DIR --data DATA --garment G.pc2 --garment-mesh G.obj
//   --out C.json [--axes scan|blender|gltf] [--forces F.txt] [--patches DIR]
//   [--contact-distance L] [--stiffness K] [--floor auto|keep] [--rest-frame R]
// Where a simulated garment lies against the moving mannequin, per frame and segment, and the
// penalty contact forces for `torques` (workflows/clearance.h, docs/cloth.md).
#include "workflows/clearance.h"

#include <algorithm>
#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "io/cli_values.h"
#include "retarget/option_fields.h"
#include "workflows/floor_fields.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {

void AddClearanceCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    ClearanceRequest request;
    FrameSelection frames;  // --rest-frame
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "A simulated garment against the moving mannequin: distances, contact and penetration per "
      "frame and segment, and penalty contact forces for torques (docs/cloth.md)");
  ClearanceRequest& r = options->request;
  AddRequiredDirectory(cmd, "--mannequin", r.mannequin,
                       "Directory with the 15 <segment>.seg files");
  AddRequiredFile(cmd, "--data", r.data, "Animation data file the garment was simulated against");
  AddRequiredFile(cmd, "--garment", r.garment,
                  "PC2 cache of the garment's vertices (sample i: data frame start + i * rate)");
  AddRequiredFile(cmd, "--garment-mesh", r.garment_mesh, "OBJ of the garment (the cache's order)");
  cmd->add_option("--out", r.out, "Clearance JSON to write")->required();
  cmd->add_option("--forces", r.forces,
                  "Penalty contact forces to write (docs/contact.md section 3, for torques)");
  cmd->add_option("--patches", r.patches, "Directory of patch .seg files (inside-ness)")
      ->check(ExistingDirectoryCheck());
  AddOptionFlag(cmd, ClearanceRunFields(), "axes", r,
                ShowingDefault(" (scan: animate's outputs; gltf: +Y up; blender: +Z up, "
                               "scripts/blender/mannequin_scene.py)"));
  AddOptionFlag(cmd, FloorFields<ClearanceRequest>(), "floor", r,
                ShowingDefault(" (the body's floor as animate --floor put it)"));
  AddOptionFlag(cmd, ClearanceOptionFields(), "contact_distance", r.clearance, ShowingDefault());
  AddOptionFlag(cmd, ClearanceOptionFields(), "stiffness", r.clearance, ShowingDefault());
  AddRestFrameFlag(cmd, options->frames, "0; as given to animate");
  OnRun(cmd, options, exit_code, [](Options& o) {
    ClearanceRequest& request = o.request;
    request.rest_frame = o.frames.RestFrame().value_or(request.rest_frame);
    const ClearanceResult result = RunClearance(request, StderrLog());
    int worst = 0;
    double deepest = 0.0;
    for (const FrameClearance& frame : result.frames) {
      worst = std::max(worst, frame.inside);
      deepest = std::max(deepest, frame.deepest);
    }
    std::cout << "clearance: " << result.frames.size() << " frames of a " << result.garment_vertices
              << "-vertex garment: at most " << worst << " vertices inside the body ("
              << 100.0 * worst / result.garment_vertices << " %), deepest " << deepest * 1000.0
              << " mm; wrote " << request.out;
    if (!request.forces.empty())
      std::cout << " and " << request.forces << " (" << result.forces_written << " forces)";
    std::cout << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
