// mannequin inspect FILE [--json] [--frame K | --frames A:B] [--units U] [--fps F]: what a mocap
// file (BVH, TRC, C3D) holds, and the positions at the frames asked for (frames from 0, SPEC 7.1).
#include "workflows/inspect.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "io/mocap/map_table.h"
#include "io/report/inspect_report.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {

void AddInspectCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    std::string file;
    JsonOutput json;  // --json
    FrameSelection frames;
    MocapReadOptions read;
    std::string map;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "What a mocap file (BVH, TRC, C3D) holds: format, frames, rate, units, labels, missing "
      "frames per label, and with --frame K or --frames A:B every label's position (file "
      "units and axes)");
  AddRequiredFile(cmd, "file", options->file, "BVH, TRC or C3D file");
  AddOptionFlag(cmd, JsonOutputFields(), "json", options->json, {" instead of a table"});
  AddFrameFlags(cmd, options->frames, ": also print every label's position there");
  AddMocapReadFlags(cmd, options->read);
  cmd->add_option("--map", options->map,
                  std::string("Also print what this joint map takes from the file (control point "
                              "<- labels or joints) and what is missing. ") +
                      kMapHelp);
  OnRun(cmd, options, exit_code, [](Options& o) {
    InspectRequest request{o.file, std::nullopt, "--frames", o.read, o.map};
    if (o.frames.Given()) {
      request.frames = o.frames.Range();
      request.frames_flag = o.frames.Flag();
    }
    const InspectResult r = RunInspect(request, StderrLog());
    std::cout << (o.json.json ? InspectJson(r.recording, r.frames, r.warnings)
                              : InspectText(r.recording, r.frames));
    if (r.map) (o.json.json ? std::cerr : std::cout) << MapTableText(*r.map, r.recording);
    return 0;
  });
}

}  // namespace mannequin::app
