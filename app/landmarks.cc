// mannequin landmarks: estimate the 14 joint centres of a body mesh without a skeleton from its
// geometry (body/auto_landmarks.h) and write them as a landmarks YAML for a person to check.
#include <iostream>
#include <optional>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "io/cli_values.h"
#include "io/landmarks/body_in_scan.h"
#include "io/landmarks/landmarks_writer.h"
#include "io/render/mannequin_render.h"

namespace mannequin::app {

void AddLandmarksCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string mesh, group, part, units, up, front, out, png, height;
    std::optional<double> scale;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, "landmarks",
      "Estimate the 14 joint centres of a standing T- or A-pose body mesh from its shape and "
      "write them as a landmarks .yaml (for `segment --landmarks`)");
  AddRequiredFile(cmd, "--mesh", options->mesh,
                  "Body mesh (.obj, .ply, .glb, .gltf, .fbx, .dae, .zae; a skin is not used)");
  cmd->add_option("--group", options->group, "OBJ: read only this g/o group (MakeHuman: body)");
  cmd->add_option("--part", options->part, "glTF: read only the mesh nodes of this name");
  cmd->add_option("--units", options->units,
                  "Units of the mesh: m, dm, cm, mm, in, ft (default: the file format's, else "
                  "from the body's height, as segment chooses them)");
  cmd->add_option("--up", options->up,
                  "Mesh axis pointing up: x, y, z, -x, -y, -z (default: the body's shape, else "
                  "the file format's, else z)");
  cmd->add_option("--front", options->front,
                  "Mesh axis the subject faces (default: where the feet point, else the file "
                  "format's, else x)");
  cmd->add_option("--height", options->height,
                  "The body's stature, e.g. 1.75 or 175cm (as segment --height)");
  cmd->add_option("--scale", options->scale, "Factor after --units (as segment --scale)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", options->out, "Landmarks .yaml to write (in the mesh's units and axes)")
      ->required();
  cmd->add_option("--png", options->png, "Picture of the mesh with the estimated landmarks");
  OnRun(cmd, options, exit_code, [](Options& o) {
    // The body as segment reads it (welded, separate parts set aside, units and axes chosen the
    // same way), so that the landmarks written are the estimate segment makes by itself.
    const BodyInScan body = LoadBodyInScan(
        {o.mesh, o.group, FrameFlags{o.units, o.up, o.front}, kEstimateLandmarks, "",
         o.height.empty() ? std::nullopt : std::optional(ParseLength(o.height, "--height")),
         o.scale, o.part});
    // The file is in the mesh's own units: undo --height/--scale (segment applies them again).
    JointLandmarks in_mesh_size = body.landmarks;
    for (auto& c : in_mesh_size.centres) {
      if (c) *c /= body.scale;
    }
    if (in_mesh_size.head_top) *in_mesh_size.head_top /= body.scale;
    for (const auto& w : body.frame.warnings) std::cerr << "mannequin: warning: " << w << "\n";
    std::vector<std::string> comments = {"estimated by `mannequin landmarks` from " + o.mesh +
                                         "; check and edit before use"};
    for (const auto& n : body.notes) {
      if (n.starts_with(kEstimateNote)) continue;  // what this command does anyway
      std::cerr << "mannequin: note: " << n << "\n";
      comments.push_back(n);
    }
    WriteLandmarksYaml(o.out, in_mesh_size, body.frame.units, body.frame.up, body.frame.front,
                       comments);
    for (const auto& n : body.notes) {
      if (n.starts_with("automatic landmarks")) std::cout << n << "\n";
    }
    std::cout << "wrote " << o.out << " (" << body.frame.units << ", up " << body.frame.up
              << ", front " << body.frame.front << ")\n";
    if (!o.png.empty()) {
      RenderScene scene;
      scene.parts.push_back({"body", &body.mesh, Rgb{0.78, 0.78, 0.78}});
      for (const auto& c : body.landmarks.centres) scene.targets.push_back(*c);
      scene.caption = "estimated landmarks: " + o.mesh;
      scene.targets_label = "landmark";
      scene.others_label = "body";
      WritePng(o.png, RenderScene8(scene, RenderOptions{}));
    }
    return 0;
  });
}

}  // namespace mannequin::app
