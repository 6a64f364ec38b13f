// The names of the files the CLI's commands make beside the one they are asked for (and in
// the folder they are given), spelled once: workflows/ (render, retarget) name their outputs
// with these and batch/plan.cc expects them, so that the CLI and a batch cannot name one
// output two ways (batch/cli_flags.h does the same for flags; the option values a manifest
// shares with the CLI are the registrations', workflows/batch_steps.h).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace mannequin::cli {

// render: a chart drawn beside a mannequin goes to <out>_residuals.png / <out>_torques.png.
inline constexpr const char* kResidualChartSuffix = "_residuals.png";
inline constexpr const char* kTorqueChartSuffix = "_torques.png";

// `<folder of base>/<stem of base><suffix>`: "dir/preview.png" -> "dir/preview_residuals.png".
inline std::string BesideOutput(const std::string& base, std::string_view suffix) {
  const std::filesystem::path path(base);
  return (path.parent_path() / (path.stem().string() + std::string(suffix))).string();
}

// retarget's whole chain: what OUT receives (SPEC 7), for workflows/retarget.cc and the planner.
inline constexpr const char* kRetargetSourceModel = "source_model.yaml";
inline constexpr const char* kRetargetTargetModel = "target_model.yaml";
inline constexpr const char* kRetargetMotion = "motion.angles";
inline constexpr const char* kRetargetData = "target.dat";
inline constexpr const char* kRetargetAligned = "aligned";  // the aligned mannequin folder
inline constexpr const char* kRetargetAnimation = "animation.glb";
inline constexpr const char* kRetargetReport = "report.json";

}  // namespace mannequin::cli
