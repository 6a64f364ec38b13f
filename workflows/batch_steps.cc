#include "workflows/batch_steps.h"

#include "batch/cli_flags.h"
#include "body/patch_option_fields.h"
#include "body/segment_option_fields.h"
#include "calib/option_fields.h"
#include "io/mesh/animation_export_fields.h"
#include "io/mocap/mocap_read_fields.h"
#include "io/render/render_option_fields.h"
#include "kinematics/calibration_settings_fields.h"
#include "retarget/option_fields.h"
#include "workflows/retarget.h"
#include "workflows/segment.h"

namespace mannequin {

const BatchStepKeys& BatchStepOptionKeys() {
  static const BatchStepKeys keys = [] {
    BatchStepKeys k;
    k[cli::kSegmentCommand].Add(SegmentOptionFields()).Add(SegmentCutOptionFields());
    k[cli::kCalibrateCommand].Add(CalibrationSettingFields()).Add(LinkLengthOptionFields());
    k[cli::kControlPointsCommand].Add(MocapReadOptionFields());
    k[cli::kRetargetCommand].Add(RetargetOptionFields());
    k[cli::kAlignCommand].Add(AlignOptionFields()).FalseFlag("scale_segments", cli::kNoScale);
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
