// mannequin segment: cut a whole-body mesh into the 15 segment files (SPEC 6.7, 7).
// The workflow is workflows/segment.h.
#include "workflows/segment.h"

#include <iostream>
#include <optional>
#include <string>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "io/cli_values.h"
#include "io/mesh/load_mesh.h"
#include "workflows/body_in_scan.h"

namespace mannequin::app {

void AddSegmentCommand(CLI::App& root, const std::string& name, int& exit_code) {
  using Options = SegmentRequest;
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "Cut a whole-body mesh into the 15 segment files (SPEC 6.7), posed to neutral first");
  SegmentRequest& r = *options;
  AddRequiredFile(cmd, cli::kMesh, r.mesh, "Body mesh (" + std::string(kBodyMeshExtensions) + ")");
  const auto& fields = SegmentOptionFields();
  AddOptionFlag(cmd, fields, "group", r);
  AddOptionFlag(cmd, fields, "part", r,
                {" (the skin among clothes and props; default: the largest closed surface)"});
  AddOptionFlag(cmd, fields, "units", r,
                {" (default: the landmarks file's, else the format's, else the one that makes "
                 "the body's height 0.5-2.5 m, else m)"});
  AddOptionFlag(cmd, fields, "up", r,
                {" (default: from the skeleton, else the body's shape: two legs at the bottom, "
                 "the head on top; else the format's, else z). Given, it is checked against "
                 "them (a warning)"});
  AddOptionFlag(cmd, fields, "front", r,
                {" (default: from the skeleton, else where the body's feet point, else the "
                 "format's, else x)"});
  AddOptionFlag(cmd, fields, "height", r,
                {": scale the mesh to it (a body outside 0.5-3 m is refused without --height "
                 "or --scale)"});
  AddOptionFlag(cmd, fields, "scale", r, {" (instead of --height)"});
  cmd->add_option(cli::kLandmarks, r.landmarks,
                  "Joint landmarks: landmarks .yaml, MakeHuman .mhskel, a rigged mesh, or "
                  "'auto' to estimate them from the mesh's shape (default: the mesh's own "
                  "skin, else estimated from the mesh's shape, see `mannequin landmarks`)")
      ->check(ExistingFileOrWordCheck(kEstimateLandmarks));
  cmd->add_option("--joint-map", r.joint_map,
                  "Canonical joint -> skeleton joint names (default: MakeHuman's rig for "
                  ".mhskel; for a skin, the built-in rig map its joint names fit)")
      ->check(ExistingFileCheck());
  cmd->add_option(cli::kOut, r.out, "Output folder for the 15 <segment>.seg files")->required();
  cmd->add_option(cli::kReport, r.report, "Write the JSON report here");
  AddOptionFlag(cmd, fields, "cap_holes", r);
  AddOptionFlag(cmd, fields, "keep_posture", r);
  cmd->add_option("--png", r.png,
                  "Picture of the segmented mannequin (front and side, a colour per segment, "
                  "edge centroids as dots, landmarks as crosses)");
  OnRun(cmd, options, exit_code, [](SegmentRequest& request) {
    const SegmentResult result = RunSegment(request, StderrLog());
    std::cout << SegmentSummary(result.cut);
    PrintWarnings(result.cut.warnings);
    for (const auto& name : result.open_edges) {
      std::cerr << "mannequin: " << name << " edge is not one closed loop\n";
    }
    return result.open_edges.empty() ? 0 : 1;
  });
}

}  // namespace mannequin::app
