// mannequin inspect FILE [--json] [--frame K | --frames A:B] [--units U] [--fps F]: what a mocap
// file (BVH, TRC, C3D) holds, and the positions at the frames asked for (frames from 0, SPEC 7.1).
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "core/error.h"
#include "io/mocap/mocap_file.h"
#include "io/report/inspect_report.h"

namespace mannequin::app {

void AddInspectCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string file;
    bool json = false;
    FrameFlags frames;
    MocapReadOptions read;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "inspect",
      "What a mocap file (BVH, TRC, C3D) holds: format, frames, rate, units, labels, missing "
      "frames per label, and with --frame K or --frames A:B every label's position (file "
      "units and axes)");
  AddRequiredFile(cmd, "file", options->file, "BVH, TRC or C3D file");
  cmd->add_flag("--json", options->json, "Print JSON instead of a table");
  options->frames.AddTo(cmd, ": also print every label's position there");
  AddMocapReadFlags(cmd, options->read);
  cmd->callback([options, &exit_code] {
    std::vector<std::string> warnings;
    const MocapRecording recording = ReadMocapFile(options->file, options->read, &warnings);
    PrintWarnings(warnings);
    std::vector<int> frames;
    if (!options->frames.frame.empty() || !options->frames.frames.empty()) {
      const FrameRange::Resolved range = [&] {
        try {
          return options->frames.Range().Resolve(
              recording.frame_count, options->frames.frame.empty() ? "--frames" : "--frame");
        } catch (const Error& e) {
          throw Error(options->file + ": " + e.what());
        }
      }();
      for (int f = range.begin; f < range.end; ++f) frames.push_back(f);
    }
    std::cout << (options->json ? InspectJson(recording, frames, warnings)
                                : InspectText(recording, frames));
    exit_code = 0;
  });
}

}  // namespace mannequin::app
