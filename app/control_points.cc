// mannequin control-points --from mocap|dh ... --out DATA: an animation data file (SPEC 4.3).
#include "workflows/control_points.h"

#include <iostream>
#include <sstream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "core/error.h"
#include "io/text_reader.h"

namespace mannequin::app {
namespace {

GapPolicy ParseGapPolicy(const std::string& text) {
  GapPolicy policy;
  if (text == "fail") return policy;
  if (text == "drop") {
    policy.kind = GapPolicyKind::kDrop;
    return policy;
  }
  if (text.rfind("fill:", 0) == 0) {
    policy.kind = GapPolicyKind::kFill;
    const long long n = ParseInteger(text.substr(5), ErrorLocation{"", 0, "--gaps"});
    if (n < 1 || n > 1000000)
      throw Error(ErrorLocation{"", 0, "--gaps"}, "fill length must be 1 or more frames");
    policy.max_fill_frames = static_cast<int>(n);
    return policy;
  }
  throw Error(ErrorLocation{"", 0, "--gaps"},
              "expected fail, drop or fill:N, found '" + text + "'");
}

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
    std::string from, gaps = "fail";
    FrameRangeFlags frames;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "Animation data file (24 control points per frame, metres, scan axes, its rate in DATA.meta) "
      "from mocap "
      "(BVH, TRC, C3D with a joint map) or from a DH model and a joint-angle history");
  ControlPointsRequest& r = options->request;
  cmd->add_option(cli::kFrom, options->from, "Source: mocap or dh")
      ->required()
      ->check(CLI::IsMember({"mocap", "dh"}));
  // Two options (not one with two names), so that a message names the one the user typed.
  cmd->add_option("--input", r.mocap, "mocap: BVH, TRC or C3D file")->check(ExistingFileCheck());
  cmd->add_option(cli::kMocap, r.mocap, "mocap: the same as --input")
      ->check(ExistingFileCheck())
      ->excludes("--input");
  cmd->add_option(cli::kMap, r.map, std::string("mocap: ") + kMapHelp);
  cmd->add_option("--gaps", options->gaps,
                  "mocap: missing points: fail (name them), fill:N (cubic, gaps <= N frames) "
                  "or drop (skip frames)")
      ->capture_default_str();
  options->frames.AddTo(cmd, " of the mocap file or history");
  cmd->add_option(cli::kStride, r.stride, "Use every K-th frame of the range")
      ->capture_default_str();
  AddMocapReadFlags(cmd, r.read);
  cmd->add_option(cli::kModel, r.model, "dh: DH model YAML")->check(ExistingFileCheck());
  cmd->add_option(cli::kAngles, r.angles, "dh: joint-angle history")->check(ExistingFileCheck());
  cmd->add_option(cli::kOut, r.out, "Animation data file to write")->required();
  OnRun(cmd, options, exit_code, [](Options& o) {
    ControlPointsRequest& request = o.request;
    request.from = o.from == "dh" ? ControlPointSource::kDh : ControlPointSource::kMocap;
    if (request.from == ControlPointSource::kMocap) request.gaps = ParseGapPolicy(o.gaps);
    request.frames = o.frames.Range();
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
