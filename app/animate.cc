// mannequin animate --mannequin DIR --data DATA --out OUT --format seg|obj|ply|gltf
//   [--frames A:B | --frame K] [--stride K] [--fps F] [--layout parts|skinned] [--patches DIR]
//   [--velocities [--accelerations]]
// or --control CONTROL_FILE instead of (or, when it lists no segment files, with) --mannequin.
// Moves every node of the mannequin (and of the patches) rigidly with its group's three-point
// frame (SPEC 6.2) and writes the animation; the layouts are described in
// io/mesh/animation_export.h.
#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "core/error.h"
#include "io/legacy/control_file.h"
#include "io/legacy/data_file.h"
#include "io/mesh/animation_export.h"
#include "io/mesh/node_rates_export.h"
#include "retarget/animator.h"
#include "retarget/node_rates.h"

namespace mannequin::app {
namespace {

// One line: how far the motion was moved to stand on z = 0, and where its lowest sole is.
void PrintFloorShift(const FloorShift& floor) {
  std::cout << "floor: " << floor.from;
  if (floor.under_capture_floor > 0)
    std::cout << " (the soles reach " << floor.under_capture_floor * 1000.0
              << " mm below the capture's floor)";
  if (floor.from != "kept") std::cout << ", shifted " << floor.shift_z << " m along z";
  std::cout << "; lowest sole over the motion at z = " << floor.lowest_sole_z << " m\n";
}

}  // namespace

void AddAnimateCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string mannequin, data, out, format = "gltf", patches, control, layout = "parts";
    AnimationOptions animation;
    FrameFlags frames;
    RestFrameFlag rest;
    double fps = 0.0;
    std::string floor = "auto";
    bool velocities = false, accelerations = false;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, cli::kAnimateCommand,
      "Move every mesh node rigidly with its group's three-point frame (SPEC 6.2) and write "
      "segment files per frame, an OBJ or PLY sequence, or one animated .glb (+Y up, metres, "
      "the data's frame rate)");
  auto* mannequin = cmd->add_option(cli::kMannequin, options->mannequin,
                                    "Directory with the 15 <segment>.seg files")
                        ->check(ExistingDirectoryCheck());
  cmd->add_option("--control", options->control,
                  "Legacy control file (SPEC 4.2): segment list, transform, "
                  "stride (a segment-less one needs --mannequin)")
      ->check(ExistingFileCheck());
  AddRequiredFile(cmd, cli::kData, options->data,
                  "Animation data file (SPEC 4.3), 24 control points; its rate from DATA.meta");
  cmd->add_option(cli::kOut, options->out,
                  "Output directory (gltf: also a .glb path; default OUT/mannequin.glb)")
      ->required();
  cmd->add_option(cli::kFormat, options->format,
                  "seg: OUT/frame_NNNN/<part>.seg; obj, ply: OUT/frame_NNNN.obj|.ply (NNNN: the "
                  "data frame); gltf: .glb")
      ->check(CLI::IsMember({"seg", "obj", "ply", "gltf", "glb"}))
      ->capture_default_str();
  options->frames.AddTo(cmd,
                        " of the data; the first defines the local coordinates unless "
                        "--rest-frame says otherwise");
  options->rest.AddTo(cmd, "the first frame used, SPEC 6.2");
  auto* stride = cmd->add_option(cli::kStride, options->animation.stride,
                                 "Use every K-th frame (default: the control file's, or 1)");
  cmd->add_option("--fps", options->fps,
                  "Frames per second of the data (default: the data's own rate, DATA.meta)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--layout", options->layout,
                  "gltf: parts (a node per part) or skinned (one skinned mesh, a joint per "
                  "group)")
      ->check(CLI::IsMember({"parts", "skinned"}))
      ->capture_default_str();
  cmd->add_option("--floor", options->floor,
                  "auto: stand the motion on the ground (z = 0, glTF y = 0): the capture's floor "
                  "(the data's sidecar), else the lowest sole over the motion; keep: the data's "
                  "heights")
      ->check(CLI::IsMember({"auto", "keep"}))
      ->capture_default_str();
  cmd->add_flag_callback(
      "--blender-script",
      [] {
        std::cout << "blender -b --python " << MANNEQUIN_SOURCE_DIR
                  << "/scripts/blender/mannequin_scene.py -- OUT/mannequin.glb [--out SCENE.blend]"
                     " [--generate tube|sheet | --garment G.obj] [--frames A:B] (docs/cloth.md)\n";
        throw CLI::Success();
      },
      "Print the command that makes the .glb a Blender cloth scene (scripts/blender/) and exit");
  RetireFlag(cmd, "--first", "--frames A:B");
  RetireFlag(cmd, "--last", "--frames A:B (B exclusive)");
  cmd->add_option(cli::kPatches, options->patches,
                  "Directory of patch .seg files (each follows its own control points)")
      ->check(ExistingDirectoryCheck());
  cmd->add_flag("--velocities", options->velocities,
                "Also node velocities for a contact model: positions/velocities.pc2 point "
                "caches and .vel sidecars beside seg/obj/ply steps (docs/contact.md)");
  cmd->add_flag("--accelerations", options->accelerations,
                "With --velocities: node accelerations too (accelerations.pc2, sidecar columns)");
  OnRun(cmd, options, exit_code, [mannequin, stride](Options& o) {
    if (o.control.empty() && mannequin->count() == 0)
      throw Error(ErrorLocation{"", 0, "--mannequin"}, "needed (or --control)");
    AnimationExportOptions export_options;
    export_options.format = ParseAnimationFormat(o.format);
    export_options.gltf_layout =
        o.layout == "skinned" ? GltfLayout::kSkinned : GltfLayout::kNodePerPart;
    o.animation.frames = o.frames.Range();
    ControlPointSeries data = ReadDataFile(o.data);
    o.rest.ApplyTo(o.animation, data.StepCount());
    export_options.rate_hz = OutputRate(o.fps, data.rate_hz, o.data);
    export_options.Check();
    AnimationParts parts;
    if (o.control.empty()) {
      parts = LoadAnimationParts(o.mannequin, o.patches);
    } else {
      const AnimationControl control = ReadControlFile(o.control);
      if (control.control_point_count != data.point_count || control.time_steps != data.StepCount())
        throw Error(ErrorLocation{o.control, 1, "counts"},
                    "says " + std::to_string(control.control_point_count) + " control points x " +
                        std::to_string(control.time_steps) + " time steps, but " + o.data +
                        " has " + std::to_string(data.point_count) + " x " +
                        std::to_string(data.StepCount()));
      if (stride->count() == 0) o.animation.stride = control.stride;
      parts = LoadControlParts(o.control, o.mannequin, o.patches);
    }
    RigidAnimator animator = [&] {
      try {
        export_options.floor = ChooseFloorShift(parts, data, o.animation, ParseFloorMode(o.floor));
        ApplyFloorShift(export_options.floor, parts, data);
        return RigidAnimator(ToAnimatedParts(parts), data, o.animation);
      } catch (const Error& e) {
        throw Error(o.data + ": " + e.what());
      }
    }();
    const AnimationExportSummary summary =
        WriteAnimation(o.out, animator, parts.segments, export_options);
    if (o.velocities || o.accelerations) {
      // The data's time step is 1/fps: velocities use the data's own steps, not the stride.
      NodeRateOptions rate_options;
      rate_options.fps = export_options.rate_hz;
      rate_options.accelerations = o.accelerations;
      const NodeRates rates(animator, data, rate_options);
      NodeRatesExportOptions rates_export;
      rates_export.format = export_options.format;
      const AnimationExportSummary written =
          WriteNodeRates(o.out, animator, rates, parts.segments, rates_export);
      std::cout << "node velocities" << (o.accelerations ? " and accelerations" : "") << " at "
                << export_options.rate_hz << " Hz: " << written.files.size() << " file(s), "
                << written.bytes << " bytes\n";
    }
    const int first = animator.DataStep(0);
    const int last = animator.DataStep(animator.StepCount() - 1);
    std::cout << "animated " << animator.PartCount() << " parts (" << animator.NodeCount()
              << " nodes) over " << summary.steps << " frames (data frames " << first << ".."
              << last << " at " << export_options.rate_hz
              << " Hz: " << (last - first + 1) / export_options.rate_hz
              << " s): " << summary.files.size() << " file(s), " << summary.bytes << " bytes";
    if (summary.files.size() == 1) std::cout << ": " << summary.files[0];
    std::cout << "\n";
    PrintFloorShift(export_options.floor);
    return 0;
  });
}

}  // namespace mannequin::app
