// mannequin landmarks: estimate the 14 joint centres of a body mesh without a skeleton from its
// geometry (body/auto_landmarks.h) and write them as a landmarks YAML for a person to check.
#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "body/auto_landmarks.h"
#include "io/landmarks/landmarks_file.h"
#include "io/landmarks/landmarks_writer.h"
#include "io/mesh/load_mesh.h"
#include "io/render/mannequin_render.h"

namespace mannequin::app {

void AddLandmarksCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string mesh, group, units = "m", up = "z", front = "x", out, png;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, "landmarks",
      "Estimate the 14 joint centres of a standing T- or A-pose body mesh from its shape and "
      "write them as a landmarks .yaml (for `segment --landmarks`)");
  AddRequiredFile(cmd, "--mesh", options->mesh, "Body mesh (.obj, .ply)");
  cmd->add_option("--group", options->group, "OBJ: read only this g/o group (MakeHuman: body)");
  cmd->add_option("--units", options->units, "Units of the mesh: m, dm, cm, mm (default m)");
  cmd->add_option("--up", options->up, "Mesh axis pointing up: x, y, z, -x, -y, -z (default z)");
  cmd->add_option("--front", options->front, "Mesh axis the subject faces (default x)");
  cmd->add_option("--out", options->out, "Landmarks .yaml to write (in the mesh's units and axes)")
      ->required();
  cmd->add_option("--png", options->png, "Picture of the mesh with the estimated landmarks");
  OnRun(cmd, options, exit_code, [](Options& o) {
    const InputFrame frame =
        MakeInputFrame(o.units, o.up, o.front, ErrorLocation{"", 0, "--units/--up/--front"});
    LoadedMesh loaded = LoadMeshFileWithNotes(o.mesh, MeshLoadOptions{o.group});
    for (const auto& n : loaded.notes) std::cerr << "mannequin: note: " << n << "\n";
    for (auto& p : loaded.mesh.nodes) p = frame.ToScan(p);
    const AutoLandmarks found = EstimateLandmarks(loaded.mesh);
    std::vector<std::string> comments = {"estimated by `mannequin landmarks` from " + o.mesh +
                                         "; check and edit before use"};
    comments.insert(comments.end(), found.notes.begin(), found.notes.end());
    WriteLandmarksYaml(o.out, found.landmarks, o.units, o.up, o.front, comments);
    for (const auto& n : found.notes) std::cout << n << "\n";
    if (!o.png.empty()) {
      RenderScene scene;
      scene.parts.push_back({"body", &loaded.mesh, Rgb{0.78, 0.78, 0.78}});
      for (const auto& c : found.landmarks.centres) scene.targets.push_back(*c);
      scene.caption = "estimated landmarks: " + o.mesh;
      scene.targets_label = "landmark";
      WritePng(o.png, RenderScene8(scene, RenderOptions{}));
    }
    return 0;
  });
}

}  // namespace mannequin::app
