#include "workflows/batch_steps.h"

#include "batch/cli_flags.h"
#include "body/patch_option_fields.h"
#include "calib/option_fields.h"
#include "io/config/align_options_file.h"
#include "io/mesh/animation_export_fields.h"
#include "io/mocap/mocap_read_fields.h"
#include "io/render/render_option_fields.h"
#include "kinematics/calibration_settings_fields.h"
#include "retarget/option_fields.h"
#include "workflows/retarget.h"
#include "workflows/segment.h"

namespace mannequin {

namespace {

// Align's keys that only its options file reads (target_sigma, weights, ...; io/config).
std::vector<std::string> AlignFileOnlyNames() {
  std::vector<std::string> names;
  for (const auto& field : AlignOptionFields().fields())
    if (field.InFile() && !field.OnCli()) names.push_back(field.name);
  return names;
}

}  // namespace

const BatchStepKeys& BatchStepOptionKeys() {
  static const BatchStepKeys keys = [] {
    BatchStepKeys k;
    k[cli::kSegmentCommand].Add(SegmentOptionFields());  // the mesh input and the cut's
    k[cli::kCalibrateCommand].Add(CalibrationSettingFields()).Add(LinkLengthOptionFields());
    k[cli::kControlPointsCommand].Add(MocapReadOptionFields());
    k[cli::kRetargetCommand].Add(RetargetOptionFields());
    k[cli::kAlignCommand]
        .Add(AlignOptionFields())
        .FalseFlag("scale_segments", cli::kNoScale)
        .AddFileKeys(AlignFileOnlyNames(), [](const std::string& name, const std::string& text) {
          ParseAlignOptionsFile(name, text);
        });
    k[cli::kPatchesCommand].Add(PatchOptionFields());
    k[cli::kAnimateCommand]
        .Add(AnimationExportOptionFields())
        .Add(AnimationOptionFields())
        .Add(NodeRateOptionFields());
    k[cli::kRenderCommand].Add(RenderOptionFields());
    return k;
  }();
  return keys;
}

}  // namespace mannequin
