// mannequin control-points --from mocap|dh ... --out DATA: an animation data file (SPEC 4.3).
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/mocap/capture_floor.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/map_table.h"
#include "io/mocap/mocap_file.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/report/inspect_report.h"
#include "io/text_reader.h"
#include "retarget/dh_control_points.h"
#include "retarget/mocap_control_points.h"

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

void AddControlPointsCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string from;
    std::string input;
    std::string map;
    std::string out;
    std::string gaps = "fail";
    FrameFlags frames;
    int stride = 1;
    MocapReadOptions read;
    std::string model;
    std::string angles;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, cli::kControlPointsCommand,
      "Animation data file (24 control points per frame, metres, scan axes, its rate in DATA.meta) "
      "from mocap "
      "(BVH, TRC, C3D with a joint map) or from a DH model and a joint-angle history");
  cmd->add_option(cli::kFrom, options->from, "Source: mocap or dh")
      ->required()
      ->check(CLI::IsMember({"mocap", "dh"}));
  // Two options (not one with two names), so that a message names the one the user typed.
  cmd->add_option("--input", options->input, "mocap: BVH, TRC or C3D file")
      ->check(ExistingFileCheck());
  cmd->add_option(cli::kMocap, options->input, "mocap: the same as --input")
      ->check(ExistingFileCheck())
      ->excludes("--input");
  cmd->add_option(cli::kMap, options->map, std::string("mocap: ") + kMapHelp);
  cmd->add_option("--gaps", options->gaps,
                  "mocap: missing points: fail (name them), fill:N (cubic, gaps <= N frames) "
                  "or drop (skip frames)")
      ->capture_default_str();
  options->frames.AddTo(cmd, " of the mocap file or history");
  cmd->add_option(cli::kStride, options->stride, "Use every K-th frame of the range")
      ->capture_default_str();
  AddMocapReadFlags(cmd, options->read);
  cmd->add_option(cli::kModel, options->model, "dh: DH model YAML")->check(ExistingFileCheck());
  cmd->add_option(cli::kAngles, options->angles, "dh: joint-angle history")
      ->check(ExistingFileCheck());
  cmd->add_option(cli::kOut, options->out, "Animation data file to write")->required();
  OnRun(cmd, options, exit_code, [](Options& o) {
    if (o.from == "dh") {
      // The same path as `mannequin fk --out` (io/model + retarget/dh_control_points): all 24
      // control points in scan axes, every stride-th step.
      if (o.model.empty() || o.angles.empty()) {
        throw Error(ErrorLocation{"", 0, "--from dh"}, "needs --model M.yaml and --angles H");
      }
      DhControlPointOptions fk;
      fk.stride = o.stride;
      fk.frames = o.frames.Range();
      fk.points = DhPointSelection::kAll;
      fk.Check();
      const DhModel model = ReadDhModelFile(o.model);
      const JointAngleHistory history = ReadJointAngleHistory(o.angles, model);
      const DhControlPointResult result = DhControlPoints(model, history, fk);
      WriteDataFile(o.out, result.series);
      std::cout << "wrote " << o.out << ": " << result.series.StepCount()
                << " frames x 24 control points (metres, scan axes" << RateText(result.series)
                << ") from frames " << result.steps.front() << ".." << result.steps.back() << " of "
                << o.angles << "\n";
      return 0;
    }
    if (o.input.empty() || o.map.empty()) {
      throw Error(ErrorLocation{"", 0, "--from mocap"}, "needs --input FILE and --map MAP.yaml");
    }
    MocapConversionOptions conversion;
    conversion.gaps = ParseGapPolicy(o.gaps);
    const FrameRange frames = o.frames.Range();
    conversion.first_frame = frames.begin.value_or(0);
    conversion.last_frame = frames.end.value_or(-1);
    conversion.stride = o.stride;
    conversion.Check();
    const std::string map_path = ResolveMap(o.map);  // a bad --map is told before the file
    std::vector<std::string> warnings;
    const MocapRecording recording = ReadMocapFile(o.input, o.read, &warnings);
    const MocapJointMap map = JointMapFor(map_path, recording, {}, &warnings);
    PrintWarnings(warnings);
    if (o.map == kAutoMapName) std::cout << MapTableText(map, recording);  // what auto chose
    MocapConversion result = ConvertMocap(recording, map, conversion);
    for (const std::string& warning : result.points.orientation.warnings) {
      std::cerr << "warning: " << o.map << ": " << warning << "\n";
    }
    // The sidecar says "mocap" (align then scales) and where the capture's floor is.
    result.points.series.floor_z =
        CaptureFloorHeight(recording, result.points.orientation.scan_from_source *
                                          SourceMetresPerUnit(map, recording));
    WriteDataFile(o.out, result.points.series);
    std::cout << MocapOrientationText(result.points.orientation);
    std::cout << GapStatisticsText(recording, result.gaps);
    std::cout << "wrote " << o.out << ": " << result.points.series.StepCount()
              << " frames x 24 control points (metres, scan axes" << RateText(result.points.series)
              << ") from frames " << result.points.source_frames.front() << ".."
              << result.points.source_frames.back() << " of " << o.input << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
