// mannequin synth --out DIR: the built-in synthetic mannequin (body/synth_mannequin) as the 15
// `<segment>.seg` files, the `joints.yaml` sidecar (true joint centres, edge centroids, spine
// base) and `control_points.dat` (the 24 neutral control points, one data-file line).
#include "workflows/synth.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/option_flags.h"
#include "body/body_model.h"
#include "body/synth_option_fields.h"

namespace mannequin::app {

void AddSynthCommand(CLI::App& root, const std::string& name, int& exit_code) {
  using Options = SynthRequest;
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "Generate the built-in synthetic mannequin: 15 <segment>.seg files in the neutral "
      "posture, joints.yaml (true joint centres) and control_points.dat");
  cmd->add_option("--out", options->out, "Output folder (created if missing)")->required();
  for (const char* field : {"loop_nodes", "ring_spacing", "annulus_rings"})
    AddOptionFlag(cmd, SynthOptionFields(), field, options->synth, ShowingDefault());
  OnRun(cmd, options, exit_code, [](SynthRequest& request) {
    const SynthResult r = RunSynth(request);
    std::cout << "wrote " << kSegmentCount << " segment files (" << r.node_count << " nodes, "
              << r.polygon_count << " polygons), joints.yaml and control_points.dat to "
              << request.out << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
