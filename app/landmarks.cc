// mannequin landmarks: estimate the 14 joint centres of a body mesh without a skeleton from its
// geometry (body/auto_landmarks.h) and write them as a landmarks YAML for a person to check.
#include "workflows/landmarks.h"

#include <iostream>
#include <optional>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "io/cli_values.h"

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
    const LandmarksRequest request{
        o.mesh,
        o.group,
        o.part,
        FrameFlags{o.units, o.up, o.front},
        o.height.empty() ? std::nullopt : std::optional(ParseLength(o.height, "--height")),
        o.scale,
        o.out,
        o.png};
    const LandmarksResult r = RunLandmarks(request, StderrLog());
    for (const auto& w : r.warnings) std::cerr << "mannequin: warning: " << w << "\n";
    for (const auto& n : r.notes) std::cerr << "mannequin: note: " << n << "\n";
    for (const auto& n : r.estimate_notes) std::cout << n << "\n";
    std::cout << "wrote " << o.out << " (" << r.frame.units << ", up " << r.frame.up << ", front "
              << r.frame.front << ")\n";
    return 0;
  });
}

}  // namespace mannequin::app
