// mannequin synth --out DIR: the built-in synthetic mannequin (body/synth_mannequin) as the 15
// `<segment>.seg` files, the `joints.yaml` sidecar (true joint centres, edge centroids, spine
// base) and `control_points.dat` (the 24 neutral control points, one data-file line).
#include "workflows/synth.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "body/body_model.h"

namespace mannequin::app {

void AddSynthCommand(CLI::App& root, int& exit_code) {
  using Options = SynthRequest;
  const auto [cmd, options] = AddCommand<Options>(
      root, "synth",
      "Generate the built-in synthetic mannequin: 15 <segment>.seg files in the neutral "
      "posture, joints.yaml (true joint centres) and control_points.dat");
  cmd->add_option("--out", options->out, "Output folder (created if missing)")->required();
  cmd->add_option("--loop-nodes", options->synth.loop_nodes,
                  "Nodes on every limb, neck and hip edge loop (multiple of 8)")
      ->capture_default_str();
  cmd->add_option("--ring-spacing", options->synth.ring_spacing,
                  "Target distance between cross-section rings along tubes, m")
      ->capture_default_str();
  cmd->add_option("--annulus-rings", options->synth.annulus_rings,
                  "Quad rings between a hole's edge loop and the surrounding grid")
      ->capture_default_str();
  OnRun(cmd, options, exit_code, [](SynthRequest& request) {
    const SynthResult r = RunSynth(request);
    std::cout << "wrote " << kSegmentCount << " segment files (" << r.node_count << " nodes, "
              << r.polygon_count << " polygons), joints.yaml and control_points.dat to "
              << request.out << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
