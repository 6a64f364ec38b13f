// mannequin synth --out DIR: the built-in synthetic mannequin (body/synth_mannequin) as the 15
// `<segment>.seg` files, the `joints.yaml` sidecar (true joint centres, edge centroids, spine
// base) and `control_points.dat` (the 24 neutral control points, one data-file line).
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "body/synth_mannequin.h"
#include "io/config/joint_centres_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"

namespace mannequin::app {

void AddSynthCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string out;
    SynthOptions synth;
  };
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
  OnRun(cmd, options, exit_code, [](Options& o) {
    const SyntheticMannequin m = GenerateSyntheticMannequin(o.synth);
    WriteMannequinDirectory(o.out, m.segments);
    const std::filesystem::path dir(o.out);
    WriteJointCentresFile((dir / "joints.yaml").string(), m.joints);
    ControlPointSeries neutral;
    neutral.point_count = kControlPointCount;
    neutral.AppendStep(
        {m.joints.neutral_control_points.begin(), m.joints.neutral_control_points.end()});
    WriteDataFile((dir / "control_points.dat").string(), neutral);
    int nodes = 0, polygons = 0;
    for (const BodySegment& s : m.segments) {
      nodes += static_cast<int>(s.mesh.nodes.size());
      polygons += static_cast<int>(s.mesh.polygons.size());
    }
    std::cout << "wrote " << kSegmentCount << " segment files (" << nodes << " nodes, " << polygons
              << " polygons), joints.yaml and control_points.dat to " << o.out << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
