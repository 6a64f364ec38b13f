// mannequin fk --model M --angles H [--out DATA] [--json] [--axes scan|model]
// [--frames A:B | --frame K] [--stride K]: control points of a DH model for every frame of a
// joint-angle history (frames count from 0, SPEC 7.1).
#include "workflows/fk.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "core/error.h"
#include "io/report/fk_report.h"
#include "retarget/option_fields.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {

void AddFkCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    std::string model;
    std::string angles;
    std::string out;
    DhControlPointOptions fk;  // --axes, --stride
    FrameSelection frames;
    JsonOutput json;  // --json
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "Control points for every frame of a joint-angle history through a DH model: an "
      "animation data file (24 points per frame, metres) and/or JSON");
  AddRequiredFile(cmd, cli::kModel, options->model, "DH model YAML (SPEC 5)");
  AddRequiredFile(cmd, cli::kAngles, options->angles,
                  "Joint-angle history (SPEC 4.4; its '# rate: R' line gives the rate)");
  cmd->add_option(cli::kOut, options->out,
                  "Animation data file to write (needs all 24 control points in the model); "
                  "its rate goes to DATA.meta");
  AddOptionFlag(
      cmd, JsonOutputFields(), "json", options->json,
      {" {\"units\": \"m\", \"steps\": [{\"frame\", \"control_points\": {name: [x, y, z]}}]} "
       "(without --out: the control points the model defines)"});
  AddOptionFlag(cmd, DhControlPointOptionFields(), "axes", options->fk, ShowingDefault());
  AddFrameFlags(cmd, options->frames, " of the history");
  AddOptionFlag(cmd, DhControlPointOptionFields(), "stride", options->fk,
                ShowingDefault(" of the range"));
  RetireFlag(cmd, "--steps", "--frames A:B");
  OnRun(cmd, options, exit_code, [](Options& o) {
    if (o.out.empty() && !o.json.json) {
      throw Error(ErrorLocation{"", 0, "--out"}, "nothing to do: give --out DATA and/or --json");
    }
    FkRequest request{o.model, o.angles, o.out, o.fk};
    request.fk.frames = o.frames.Range();
    // A data file has all 24 points in SPEC 3 order; JSON alone shows what the model has.
    request.fk.points = o.out.empty() ? DhPointSelection::kDefined : DhPointSelection::kAll;
    const DhControlPointResult result = RunFk(request).points;
    if (o.json.json) {
      std::cout << FkJson(result, request.fk.scan_axes);
    } else {
      std::cout << "wrote " << o.out << ": " << result.series.StepCount() << " frames x "
                << result.series.point_count << " control points (metres, "
                << (request.fk.scan_axes ? "scan" : "model") << " axes";
      if (result.series.rate_hz > 0) std::cout << ", " << result.series.rate_hz << " Hz";
      std::cout << ") from frames " << result.steps.front() << ".." << result.steps.back() << " of "
                << o.angles << "\n";
    }
    return 0;
  });
}

}  // namespace mannequin::app
