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
#include "workflows/animate_fields.h"
#include "workflows/control_point_fields.h"
#include "workflows/frame_fields.h"
#include "workflows/render_fields.h"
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
    const auto& frames = FrameSelectionFields();
    const std::vector<std::string> range = {"frames", "frame"};
    const std::vector<std::string> posed = {"frames", "frame", "rest_frame"};
    k[cli::kControlPointsCommand]
        .Add(MocapReadOptionFields())
        .Add(frames, range)
        .Add(ControlPointSwitchFields(), {"gaps"})  // the planner passes --from itself
        .Add(AnimationOptionFields());              // stride
    k[cli::kRetargetCommand].Add(RetargetOptionFields()).Add(frames, range);
    k[cli::kAlignCommand]
        .Add(AlignOptionFields())
        .Add(frames, {"frame"})
        .FalseFlag("scale_segments", cli::kNoScale)
        .AddFileKeys(AlignFileOnlyNames(), [](const std::string& name, const std::string& text) {
          ParseAlignOptionsFile(name, text);
        });
    k[cli::kPatchesCommand]
        .Add(PatchOptionFields())
        .Add(frames, posed)
        .Add(AnimationOptionFields());  // stride
    k[cli::kAnimateCommand]
        .Add(AnimationExportOptionFields())
        .Add(AnimationOptionFields())
        .Add(NodeRateOptionFields())
        .Add(frames, posed)
        .Add(AnimateSwitchFields());  // velocities
    k[cli::kRenderCommand]
        .Add(RenderOptionFields())
        .Add(frames, posed)
        .Add(RenderSwitchFields());  // sheet: the planner's value
    return k;
  }();
  return keys;
}

}  // namespace mannequin
