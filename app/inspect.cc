// mannequin inspect FILE [--json] [--frame K] [--units U] [--fps F]: what a mocap file (BVH, TRC,
// C3D) holds.
#include <iostream>
#include <optional>

#include "app/commands.h"
#include "app/file_options.h"
#include "core/error.h"
#include "io/mocap/mocap_file.h"
#include "io/report/inspect_report.h"

namespace mannequin::app {

void AddInspectCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string file;
    bool json = false;
    int frame = -1;
    MocapReadOptions read;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "inspect",
      "What a mocap file (BVH, TRC, C3D) holds: format, frames, rate, units, labels, missing "
      "frames per label, and with --frame K every label's position (file units and axes)");
  cmd->add_option("file", options->file, "BVH, TRC or C3D file")
      ->required()
      ->check(ExistingFileCheck());
  cmd->add_flag("--json", options->json, "Print JSON instead of a table");
  cmd->add_option("--frame", options->frame,
                  "Also print every label's position at frame K (0 = first; -1 = none)")
      ->capture_default_str();
  AddMocapReadFlags(cmd, options->read);
  cmd->callback([options, &exit_code] {
    std::vector<std::string> warnings;
    const MocapRecording recording = ReadMocapFile(options->file, options->read, &warnings);
    PrintWarnings(warnings);
    std::optional<int> frame;
    if (options->frame >= 0) {
      if (options->frame >= recording.frame_count) {
        throw Error(ErrorLocation{options->file, 0, "--frame"},
                    "frame " + std::to_string(options->frame) + " is out of range: the file has " +
                        std::to_string(recording.frame_count) + " frames (0 is the first)");
      }
      frame = options->frame;
    }
    std::cout << (options->json ? InspectJson(recording, frame, warnings)
                                : InspectText(recording, frame));
    exit_code = 0;
  });
}

}  // namespace mannequin::app
