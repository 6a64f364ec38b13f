// mannequin inspect FILE [--json] [--frame K | --frames A:B] [--units U] [--fps F]: what a mocap
// file (BVH, TRC, C3D) holds, and the positions at the frames asked for (frames from 0, SPEC 7.1).
#include <iostream>
#include <optional>
#include <vector>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "core/error.h"
#include "io/mocap/map_lookup.h"
#include "io/mocap/map_table.h"
#include "io/mocap/mocap_file.h"
#include "io/report/inspect_report.h"

namespace mannequin::app {

void AddInspectCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string file;
    bool json = false;
    FrameFlags frames;
    MocapReadOptions read;
    std::string map;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, "inspect",
      "What a mocap file (BVH, TRC, C3D) holds: format, frames, rate, units, labels, missing "
      "frames per label, and with --frame K or --frames A:B every label's position (file "
      "units and axes)");
  AddRequiredFile(cmd, "file", options->file, "BVH, TRC or C3D file");
  cmd->add_flag("--json", options->json, "Print JSON instead of a table");
  options->frames.AddTo(cmd, ": also print every label's position there");
  AddMocapReadFlags(cmd, options->read);
  cmd->add_option("--map", options->map,
                  std::string("Also print what this joint map takes from the file (control point "
                              "<- labels or joints) and what is missing. ") +
                      kMapHelp);
  OnRun(cmd, options, exit_code, [](Options& o) {
    std::vector<std::string> warnings;
    const MocapRecording recording = ReadMocapFile(o.file, o.read, &warnings);
    std::optional<MocapJointMap> map;
    if (!o.map.empty()) map = JointMapFor(ResolveMap(o.map), recording, {}, &warnings);
    PrintWarnings(warnings);
    std::vector<int> frames;
    if (!o.frames.frame.empty() || !o.frames.frames.empty()) {
      const FrameRange::Resolved range = [&] {
        try {
          return o.frames.Range().Resolve(recording.frame_count,
                                          o.frames.frame.empty() ? "--frames" : "--frame");
        } catch (const Error& e) {
          throw Error(o.file + ": " + e.what());
        }
      }();
      for (int f = range.begin; f < range.end; ++f) frames.push_back(f);
    }
    std::cout << (o.json ? InspectJson(recording, frames, warnings)
                         : InspectText(recording, frames));
    if (map) (o.json ? std::cerr : std::cout) << MapTableText(*map, recording);
    return 0;
  });
}

}  // namespace mannequin::app
