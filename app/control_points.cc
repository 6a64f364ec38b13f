// mannequin control-points --from mocap|dh ... --out DATA: an animation data file (SPEC 4.3).
#include "workflows/control_points.h"

#include <iostream>
#include <sstream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "core/error.h"
#include "retarget/option_fields.h"
#include "workflows/control_point_fields.h"

namespace mannequin::app {
namespace {

// ", 120 Hz" when the series has a rate.
std::string RateText(const ControlPointSeries& series) {
  if (!(series.rate_hz > 0)) return ", no frame rate known";
  std::ostringstream out;
  out << ", " << series.rate_hz << " Hz";
  return out.str();
}

}  // namespace

void AddControlPointsCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    ControlPointsRequest request;
    ControlPointSwitches switches;  // --from, --gaps
    FrameSelection frames;
    AnimationOptions every;  // --stride
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "Animation data file (24 control points per frame, metres, scan axes, its rate in DATA.meta) "
      "from mocap "
      "(BVH, TRC, C3D with a joint map) or from a DH model and a joint-angle history");
  ControlPointsRequest& r = options->request;
  const auto& switches = ControlPointSwitchFields();
  AddOptionFlag(cmd, switches, "from", options->switches)->required();
  // Two options (not one with two names), so that a message names the one the user typed.
  cmd->add_option("--input", r.mocap, "mocap: BVH, TRC or C3D file")->check(ExistingFileCheck());
  cmd->add_option(cli::kMocap, r.mocap, "mocap: the same as --input")
      ->check(ExistingFileCheck())
      ->excludes("--input");
  cmd->add_option(cli::kMap, r.map, std::string("mocap: ") + kMapHelp);
  AddOptionFlag(cmd, switches, "gaps", options->switches, ShowingDefault());
  AddFrameFlags(cmd, options->frames, " of the mocap file or history");
  AddOptionFlag(cmd, AnimationOptionFields(), "stride", options->every,
                ShowingDefault(" of the range"));
  AddMocapReadFlags(cmd, r.read);
  cmd->add_option(cli::kModel, r.model, "dh: DH model YAML")->check(ExistingFileCheck());
  cmd->add_option(cli::kAngles, r.angles, "dh: joint-angle history")->check(ExistingFileCheck());
  cmd->add_option(cli::kOut, r.out, "Animation data file to write")->required();
  OnRun(cmd, options, exit_code, [](Options& o) {
    ControlPointsRequest& request = o.request;
    request.from = o.switches.from;
    if (request.from == ControlPointSource::kMocap) request.gaps = ParseGapPolicy(o.switches.gaps);
    request.frames = o.frames.Range();
    request.stride = o.every.stride;
    const ControlPointsResult result = RunControlPoints(request, StderrLog());
    std::cout << result.map_table;
    for (const std::string& warning : result.orientation_warnings)
      PrintWarning(request.map + ": " + warning);
    std::cout << result.orientation_text << result.gap_text;
    std::cout << "wrote " << request.out << ": " << result.series.StepCount()
              << " frames x 24 control points (metres, scan axes" << RateText(result.series)
              << ") from frames " << result.source_frames.front() << ".."
              << result.source_frames.back() << " of " << result.input << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
