// The names of the CLI's commands and flags that the batch planner passes (SPEC 7), spelled
// once: app/ declares its options with these and batch/plan.cc builds each step's arguments
// from them, so that renaming a flag cannot leave the planner behind.
#pragma once

namespace mannequin::cli {

// Commands a batch job runs.
inline constexpr const char* kSegmentCommand = "segment";
inline constexpr const char* kCalibrateCommand = "calibrate";
inline constexpr const char* kFkCommand = "fk";
inline constexpr const char* kControlPointsCommand = "control-points";
inline constexpr const char* kAlignCommand = "align";
inline constexpr const char* kPatchesCommand = "patches";
inline constexpr const char* kAnimateCommand = "animate";
inline constexpr const char* kRenderCommand = "render";
inline constexpr const char* kRetargetCommand = "retarget";

// Inputs.
inline constexpr const char* kMesh = "--mesh";
inline constexpr const char* kLandmarks = "--landmarks";
inline constexpr const char* kMannequin = "--mannequin";
inline constexpr const char* kModel = "--model";
inline constexpr const char* kAngles = "--angles";
inline constexpr const char* kFrom = "--from";
inline constexpr const char* kMocap = "--mocap";
inline constexpr const char* kMap = "--map";
inline constexpr const char* kTargets = "--targets";
inline constexpr const char* kData = "--data";
inline constexpr const char* kPatches = "--patches";
inline constexpr const char* kResiduals = "--residuals";
inline constexpr const char* kStature = "--stature";
inline constexpr const char* kConfig = "--config";     // align's options file
inline constexpr const char* kNoScale = "--no-scale";  // align: scale_segments false

// Outputs.
inline constexpr const char* kOut = "--out";
inline constexpr const char* kReport = "--report";
inline constexpr const char* kJunit = "--junit";
inline constexpr const char* kFormat = "--format";
inline constexpr const char* kStride = "--stride";
inline constexpr const char* kSheet = "--sheet";

// Quality gates.
inline constexpr const char* kMaxRms = "--max-rms";
inline constexpr const char* kMaxError = "--max-error";

}  // namespace mannequin::cli
