// mannequin segment: cut a whole-body mesh into the 15 segment files (SPEC 6.7, 7).
// The workflow is workflows/segment.h.
#include "workflows/segment.h"

#include <iostream>
#include <optional>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "io/cli_values.h"
#include "workflows/body_in_scan.h"

namespace mannequin::app {

void AddSegmentCommand(CLI::App& root, int& exit_code) {
  struct Options {
    SegmentRequest request;
    std::string height;  // a length with its unit, parsed when the command runs
    bool keep_posture = false;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, cli::kSegmentCommand,
      "Cut a whole-body mesh into the 15 segment files (SPEC 6.7), posed to neutral first");
  SegmentRequest& r = options->request;
  AddRequiredFile(cmd, cli::kMesh, r.mesh, "Body mesh (.obj, .ply, .glb, .gltf, .fbx, .dae, .zae)");
  cmd->add_option("--group", r.group, "OBJ: read only this g/o group (MakeHuman: body)");
  cmd->add_option("--part", r.part,
                  "glTF, FBX, Collada: read only the mesh nodes of this name (the skin among "
                  "clothes and props; "
                  "default: the largest closed surface)");
  cmd->add_option("--units", r.frame.units,
                  "Units of the mesh: m, dm, cm, mm, in, ft (default: the landmarks file's, else "
                  "the format's, else the one that makes the body's height 0.5-2.5 m, else m)");
  cmd->add_option("--up", r.frame.up,
                  "Mesh axis pointing up: x, y, z, -x, -y, -z (default: from the skeleton, else "
                  "the body's shape: two legs at the bottom, the head on top; else the format's, "
                  "else z). Given, it is checked against them (a warning)");
  cmd->add_option("--front", r.frame.front,
                  "Mesh axis the subject faces (default: from the skeleton, else where the "
                  "body's feet point, else the format's, else x)");
  cmd->add_option("--height", options->height,
                  "The body's stature, e.g. 1.75 or 175cm: scale the mesh to it (a body outside "
                  "0.5-3 m is refused without --height or --scale)");
  cmd->add_option("--scale", r.scale,
                  "Factor on the mesh's coordinates after --units (instead of --height)")
      ->check(CLI::PositiveNumber);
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
  cmd->add_flag("--cap-holes", r.segmentation.cap_holes,
                "Close holes of the input (eyes, mouth) first");
  cmd->add_flag("--keep-posture", options->keep_posture,
                "Do not rotate the arms to horizontal (the mesh is already neutral)");
  cmd->add_option("--png", r.png,
                  "Picture of the segmented mannequin (front and side, a colour per segment, "
                  "edge centroids as dots, landmarks as crosses)");
  OnRun(cmd, options, exit_code, [](Options& o) {
    SegmentRequest& request = o.request;
    if (!o.height.empty()) request.height = ParseLength(o.height, "--height");
    request.segmentation.neutral_posture = !o.keep_posture;
    WorkflowLog log;
    log.on_warning = [](const std::string& w) { PrintWarnings({w}); };
    log.on_note = [](const std::string& n) { std::cerr << "mannequin: note: " << n << "\n"; };
    const SegmentResult result = RunSegment(request, log);
    std::cout << SegmentSummary(result.cut);
    PrintWarnings(result.cut.warnings);
    for (const auto& name : result.open_edges) {
      std::cerr << "mannequin: " << name << " edge is not one closed loop\n";
    }
    return result.open_edges.empty() ? 0 : 1;
  });
}

}  // namespace mannequin::app
