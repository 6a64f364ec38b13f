// mannequin fk --model M --angles H [--out DATA] [--json] [--axes scan|model] [--steps A:B]
// [--stride K]: control points of a DH model for every step of a joint-angle history.
#include <iostream>
#include <optional>

#include "app/commands.h"
#include "app/file_options.h"
#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/progress.h"
#include "io/report/fk_report.h"
#include "io/text_reader.h"
#include "retarget/dh_control_points.h"

namespace mannequin::app {
namespace {

// "A:B", "A:" or ":B": 1-based history steps, both inclusive (line order of the time steps).
void ParseStepRange(const std::string& text, DhControlPointOptions& options) {
  const ErrorLocation where{"", 0, "--steps"};
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    throw Error(where, "expected A:B (1-based time steps, both inclusive), found '" + text + "'");
  }
  const std::string a = text.substr(0, colon);
  const std::string b = text.substr(colon + 1);
  const long long first = a.empty() ? 1 : ParseInteger(a, where);
  const long long last = b.empty() ? 0 : ParseInteger(b, where);
  if (first < 1 || first > 1000000000 || last < 0 || last > 1000000000 ||
      (!b.empty() && last < 1)) {
    throw Error(where, "steps count from 1, found '" + text + "'");
  }
  options.first_step = static_cast<int>(first);
  options.last_step = static_cast<int>(last);
}

}  // namespace

void AddFkCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string model;
    std::string angles;
    std::string out;
    std::string axes = "scan";
    std::string steps;
    int stride = 1;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "fk",
      "Control points for every step of a joint-angle history through a DH model: an "
      "animation data file (24 points per step) and/or JSON");
  cmd->add_option("--model", options->model, "DH model YAML (SPEC 5)")
      ->required()
      ->check(ExistingFileCheck());
  cmd->add_option("--angles", options->angles, "Joint-angle history (SPEC 4.4)")
      ->required()
      ->check(ExistingFileCheck());
  cmd->add_option("--out", options->out,
                  "Animation data file to write (needs all 24 control points in the model)");
  cmd->add_flag("--json", options->json,
                "Print {\"steps\": [{\"control_points\": {name: [x, y, z]}}]} (without --out: "
                "the control points the model defines)");
  cmd->add_option("--axes", options->axes, "scan (SPEC 2) or model (the DH model's own axes)")
      ->check(CLI::IsMember({"scan", "model"}))
      ->capture_default_str();
  cmd->add_option("--steps", options->steps,
                  "Time steps A:B (1-based, both inclusive; A: or :B open-ended)");
  cmd->add_option("--stride", options->stride, "Use every K-th step from the first")
      ->capture_default_str();
  cmd->callback([options, &exit_code] {
    if (options->out.empty() && !options->json) {
      throw Error(ErrorLocation{"", 0, "--out"}, "nothing to do: give --out DATA and/or --json");
    }
    DhControlPointOptions fk;
    fk.scan_axes = options->axes == "scan";
    fk.stride = options->stride;
    if (!options->steps.empty()) ParseStepRange(options->steps, fk);
    // A data file has all 24 points in SPEC 3 order; JSON alone shows what the model has.
    fk.points = options->out.empty() ? DhPointSelection::kDefined : DhPointSelection::kAll;
    fk.Check();
    // Everything is read and checked before anything is written.
    const DhModel model = ReadDhModelFile(options->model);
    const JointAngleHistory history = ReadJointAngleHistory(options->angles, model);
    std::optional<ProgressBar> progress;
    fk.progress = [&progress](int done, int total) {
      if (!progress) progress.emplace("fk", total);
      progress->Update(done);
    };
    const DhControlPointResult result = DhControlPoints(model, history, fk);
    if (progress) progress->Finish();
    if (!options->out.empty()) WriteDataFile(options->out, result.series);
    if (options->json) {
      std::cout << FkJson(result, fk.scan_axes);
    } else {
      std::cout << "wrote " << options->out << ": " << result.series.StepCount() << " steps x "
                << result.series.point_count << " control points (metres, "
                << (fk.scan_axes ? "scan" : "model") << " axes) from steps " << result.steps.front()
                << ".." << result.steps.back() << " of " << options->angles << "\n";
    }
    exit_code = 0;
  });
}

}  // namespace mannequin::app
