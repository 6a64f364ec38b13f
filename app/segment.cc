// mannequin segment: cut a whole-body mesh into the 15 segment files (SPEC 6.7, 7).
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/file_options.h"
#include "body/auto_landmarks.h"
#include "body/segmentation.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/landmarks/input_frame_choice.h"
#include "io/landmarks/landmarks_file.h"
#include "io/landmarks/rig_maps.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/body_mesh.h"
#include "io/mesh/segment_colours.h"
#include "io/render/mannequin_render.h"
#include "io/report/segment_report.h"

namespace mannequin::app {

void AddSegmentCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string mesh, group, units, up, front, landmarks, joint_map, out, report, png;
    bool cap_holes = false;
    bool keep_posture = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "segment",
      "Cut a whole-body mesh into the 15 segment files (SPEC 6.7), posed to neutral first");
  cmd->add_option("--mesh", o->mesh, "Body mesh (.obj, .ply, .glb, .gltf, .fbx, .dae, .zae)")
      ->required()
      ->check(ExistingFileCheck());
  cmd->add_option("--group", o->group, "OBJ: read only this g/o group (MakeHuman: body)");
  cmd->add_option("--units", o->units,
                  "Units of the mesh: m, dm, cm, mm (default: landmarks "
                  "file's, else m)");
  cmd->add_option("--up", o->up,
                  "Mesh axis pointing up: x, y, z, -x, -y, -z (default: from the skeleton, "
                  "else the file format's, else z)");
  cmd->add_option("--front", o->front,
                  "Mesh axis the subject faces (default: from the skeleton, else the file "
                  "format's, else x)");
  cmd->add_option("--landmarks", o->landmarks,
                  "Joint landmarks: landmarks .yaml, MakeHuman .mhskel, or a rigged mesh "
                  "(default: the mesh's own skin, else estimated from the mesh's shape, see "
                  "`mannequin landmarks`)")
      ->check(ExistingFileCheck());
  cmd->add_option("--joint-map", o->joint_map,
                  "Canonical joint -> skeleton joint names (default: MakeHuman's rig for "
                  ".mhskel; for a skin, the built-in rig map its joint names fit)")
      ->check(ExistingFileCheck());
  cmd->add_option("--out", o->out, "Output folder for the 15 <segment>.seg files")->required();
  cmd->add_option("--report", o->report, "Write the JSON report here");
  cmd->add_flag("--cap-holes", o->cap_holes, "Close holes of the input (eyes, mouth) first");
  cmd->add_flag("--keep-posture", o->keep_posture,
                "Do not rotate the arms to horizontal (the mesh is already neutral)");
  cmd->add_option("--png", o->png,
                  "Picture of the segmented mannequin (front and side, a colour per segment, "
                  "edge centroids as dots, landmarks as crosses)");
  cmd->callback([o, &exit_code] {
    const std::optional<JointNameMap> map =
        o->joint_map.empty() ? std::nullopt : std::optional(ReadJointNameMap(o->joint_map));
    LoadedMesh loaded = LoadBodyMesh(o->mesh, BodyMeshOptions{o->group});
    // Landmarks: the file given, else the mesh's own skin, else (below) the mesh's shape.
    const std::optional<LandmarkSource> found =
        LandmarksForMesh(o->landmarks, o->mesh, loaded, map);
    const LandmarkSource source = found.value_or(LandmarkSource{});
    const ChosenFrame frame = ChooseMeshFrame(FrameFlags{o->units, o->up, o->front}, loaded.frame,
                                              found ? &source : nullptr);
    const InputFrame mesh_frame =
        MakeInputFrame(frame.units, frame.up, frame.front, ErrorLocation{"", 0, "--up/--front"});
    // Landmarks: in the frame their file declares, else in the mesh's.
    const InputFrame landmark_frame = MakeInputFrame(
        source.units.value_or(frame.units), source.up.value_or(frame.up),
        source.front.value_or(frame.front),
        ErrorLocation{o->landmarks.empty() ? o->mesh : o->landmarks, 0, "landmarks"});

    SegmentInputs inputs{o->mesh,
                         o->group,
                         frame.units,
                         frame.up,
                         frame.front,
                         static_cast<int>(loaded.mesh.nodes.size()),
                         static_cast<int>(loaded.mesh.polygons.size()),
                         o->landmarks.empty() ? o->mesh : o->landmarks,
                         {}};
    for (const auto& n : loaded.notes) inputs.notes.push_back(n);
    for (const auto& n : source.notes) inputs.notes.push_back(n);
    for (const auto& n : frame.notes) inputs.notes.push_back(n);
    for (const auto& w : frame.warnings) {
      inputs.notes.push_back("warning: " + w);
      std::cerr << "mannequin: warning: " << w << "\n";
    }
    for (auto& p : loaded.mesh.nodes) p = mesh_frame.ToScan(p);
    JointLandmarks landmarks;
    if (!found) {
      const AutoLandmarks estimated = EstimateLandmarks(loaded.mesh);
      landmarks = estimated.landmarks;
      inputs.notes.push_back(
          "no --landmarks and no skin: joint centres estimated from the mesh's shape");
      for (const auto& n : estimated.notes) inputs.notes.push_back(n);
    } else {
      landmarks = ToScan(source, landmark_frame);
    }
    for (const auto& n : inputs.notes) std::cerr << "mannequin: note: " << n << "\n";

    SegmentOptions options;
    options.cap_holes = o->cap_holes;
    options.neutral_posture = !o->keep_posture;
    const Segmentation result = SegmentBody(loaded.mesh, landmarks, options);

    WriteMannequinDirectory(o->out, result.segments);
    if (!o->report.empty()) WriteStringAtomically(o->report, SegmentReportJson(inputs, result));
    if (!o->png.empty()) {
      std::vector<Mesh> meshes;
      meshes.reserve(kSegmentCount);
      RenderScene scene;
      for (int s = 0; s < kSegmentCount; ++s) meshes.push_back(result.segments[s].WorldMesh());
      for (int s = 0; s < kSegmentCount; ++s) {
        scene.parts.push_back({std::string(kSegmentNames[s]), &meshes[s],
                               SegmentColour(kSegmentNames[s], result.segments[s].control_points)});
      }
      for (const JointCut& j : result.joints) {
        scene.joint_centres.push_back(j.centroid);
        scene.targets.push_back(j.landmark);
      }
      scene.caption = "segmented: " + o->mesh;
      scene.joint_centres_label = "edge centroid";
      scene.targets_label = "landmark";
      WritePng(o->png, RenderScene8(scene, RenderOptions{}));
    }
    std::cout << SegmentSummary(result);
    for (const auto& w : result.warnings) std::cerr << "mannequin: warning: " << w << "\n";
    // Quality gate: every joint edge must be one closed loop.
    exit_code = 0;
    for (const JointCut& j : result.joints) {
      if (!j.closed) {
        std::cerr << "mannequin: " << j.name << " edge is not one closed loop\n";
        exit_code = 1;
      }
    }
  });
}

}  // namespace mannequin::app
