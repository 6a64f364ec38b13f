// mannequin calibrate --model TEMPLATE.yaml --mannequin DIR --out MODEL.yaml --report R.json:
// DH link lengths from the scan's edge centroids (SPEC 6.4, calib/link_lengths.h).
#include <iostream>
#include <map>

#include "app/commands.h"
#include "app/file_options.h"
#include "calib/link_lengths.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/model/dh_model_file.h"
#include "io/report/calibrate_report.h"

namespace mannequin::app {

void AddCalibrateCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string model, mannequin, out, report, markdown, loss = "none";
    std::optional<double> stature, symmetry_weight;
    double loss_scale = 0.02;
    bool fixed_origin = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "calibrate",
      "DH link lengths from a scan's edge centroids (anthropometry, SPEC 6.4): calibrated model "
      "YAML and a report with residuals, standard deviations and closed-form lengths");
  cmd->add_option("--model", options->model, "DH template (YAML with a calibration: section)")
      ->required()
      ->check(ExistingFileCheck());
  cmd->add_option("--mannequin", options->mannequin, "Mannequin directory (<segment>.seg files)")
      ->required()
      ->check(ExistingDirectoryCheck());
  cmd->add_option("--out", options->out, "Calibrated model YAML to write")->required();
  cmd->add_option("--report", options->report, "Report JSON to write")->required();
  cmd->add_option("--markdown", options->markdown, "Also write a Markdown summary");
  cmd->add_option("--stature", options->stature,
                  "Stature H (m): enables the Winter ratio priors (overrides the model file)");
  cmd->add_option("--symmetry-weight", options->symmetry_weight,
                  "Weight (1/m) of the left/right ties (overrides the model file)");
  cmd->add_option("--loss", options->loss, "Robust loss on joint residuals: none, huber, cauchy")
      ->capture_default_str();
  cmd->add_option("--loss-scale", options->loss_scale, "Robust loss scale (m)")
      ->capture_default_str();
  cmd->add_flag("--fixed-origin", options->fixed_origin,
                "The scan stands on z = 0 at the model base: fit no global translation, so the "
                "global chain's height is observable");
  cmd->callback([options, &exit_code] {
    const DhModel model = ReadDhModelFile(options->model);
    if (!model.calibration) {
      throw Error(ErrorLocation{options->model, 0, "calibration"},
                  "the template has no calibration: section (which d/a are free)");
    }
    DhCalibrationSettings settings = *model.calibration;
    if (options->stature) settings.stature = *options->stature;
    if (options->symmetry_weight) settings.symmetry_weight = *options->symmetry_weight;

    LinkLengthOptions solve;
    static const std::map<std::string, RobustLoss> kLosses = {{"none", RobustLoss::kNone},
                                                              {"huber", RobustLoss::kHuber},
                                                              {"cauchy", RobustLoss::kCauchy}};
    const auto loss = kLosses.find(options->loss);
    if (loss == kLosses.end()) {
      throw Error(ErrorLocation{"", 0, "--loss"},
                  "expected none, huber or cauchy, got '" + options->loss + "'");
    }
    solve.loss = loss->second;
    solve.loss_scale = options->loss_scale;
    solve.fit_translation = !options->fixed_origin;

    const MannequinSegments segments = ReadMannequinDirectory(options->mannequin);
    const ScanJoints scan =
        FindScanJoints(std::vector<BodySegment>(segments.begin(), segments.end()));
    const LinkLengthResult result = CalibrateLinkLengths(model, settings, scan, solve);

    const CalibrateReportInputs inputs{options->model, options->mannequin, options->out};
    WriteDhModelFile(options->out, result.calibrated);
    WriteStringAtomically(options->report,
                          CalibrateReportJson(result, inputs, solve.correlation_threshold));
    if (!options->markdown.empty()) {
      WriteStringAtomically(options->markdown, CalibrateReportMarkdown(result, inputs));
    }
    std::cerr << "mannequin: calibrate: " << result.lengths.size() << " lengths, joint RMS "
              << result.rms * 1000.0 << " mm, " << result.unobservable.size()
              << " unobservable parameters, " << result.solver.iterations << " iterations\n";
    exit_code = 0;
  });
}

}  // namespace mannequin::app
