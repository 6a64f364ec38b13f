// mannequin landmarks: estimate the 14 joint centres of a body mesh without a skeleton from its
// geometry (body/auto_landmarks.h) and write them as a landmarks YAML for a person to check.
#include "workflows/landmarks.h"

#include <iostream>
#include <optional>
#include <string>

#include "app/command.h"
#include "app/commands.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "io/mesh/load_mesh.h"

namespace mannequin::app {

void AddLandmarksCommand(CLI::App& root, const std::string& name, int& exit_code) {
  const auto [cmd, request] = AddCommand<LandmarksRequest>(
      root, name,
      "Estimate the 14 joint centres of a standing T- or A-pose body mesh from its shape and "
      "write them as a landmarks .yaml (for `segment --landmarks`)");
  AddRequiredFile(cmd, "--mesh", request->mesh,
                  "Body mesh (" + std::string(kBodyMeshExtensions) + "; a skin is not used)");
  const auto& fields = LandmarksOptionFields();
  LandmarksRequest& r = *request;
  AddOptionFlag(cmd, fields, "group", r);
  AddOptionFlag(cmd, fields, "part", r);
  AddOptionFlag(cmd, fields, "units", r,
                {" (default: the file format's, else from the body's height, as segment "
                 "chooses them)"});
  AddOptionFlag(cmd, fields, "up", r,
                {" (default: the body's shape, else the file format's, else z)"});
  AddOptionFlag(cmd, fields, "front", r,
                {" (default: where the feet point, else the file format's, else x)"});
  AddOptionFlag(cmd, fields, "height", r, {" (as segment --height)"});
  AddOptionFlag(cmd, fields, "scale", r, {" (as segment --scale)"});
  cmd->add_option("--out", r.out, "Landmarks .yaml to write (in the mesh's units and axes)")
      ->required();
  cmd->add_option("--png", r.png, "Picture of the mesh with the estimated landmarks");
  OnRun(cmd, request, exit_code, [](LandmarksRequest& q) {
    const LandmarksResult result = RunLandmarks(q, StderrLog());
    PrintWarnings(result.warnings);
    for (const auto& n : result.notes) PrintNote(n);
    for (const auto& n : result.estimate_notes) std::cout << n << "\n";
    std::cout << "wrote " << q.out << " (" << result.frame.units << ", up " << result.frame.up
              << ", front " << result.frame.front << ")\n";
    return 0;
  });
}

}  // namespace mannequin::app
