// The CLI conventions every command shares (SPEC 7.1), wired once: the frame flags
// (`--frames A:B`, `--frame K`, `--rest-frame R`: workflows/frame_fields.h), retired flags that
// name their replacement, and the rate a motion's outputs use (the data's own unless `--fps`
// overrides it).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/option_flags.h"
#include "calib/alignment.h"
#include "core/error.h"
#include "core/frame_range.h"
#include "io/cli_values.h"
#include "io/mocap/map_lookup.h"
#include "retarget/animator.h"
#include "workflows/frame_fields.h"
#include "workflows/shipped_data.h"

namespace mannequin::app {

// --frames A:B and --frame K from their registration (workflows/frame_fields.h), into
// `selection`; they exclude each other. `what` ends the help, e.g. " of the history".
inline void AddFrameFlags(CLI::App* cmd, FrameSelection& selection, const std::string& what = "") {
  auto* range = AddOptionFlag(cmd, FrameSelectionFields(), "frames", selection, {what});
  AddOptionFlag(cmd, FrameSelectionFields(), "frame", selection, {what})->excludes(range);
}

// --rest-frame R from its registration: the data frame the mannequin's meshes are posed in
// (the frame `align --frame` fitted). Not given, the command's default (`unset`): SPEC 6.2's
// first used frame for animate and patches, frame 0 for render.
inline void AddRestFrameFlag(CLI::App* cmd, FrameSelection& selection, const std::string& unset) {
  AddOptionFlag(cmd, FrameSelectionFields(), "rest_frame", selection,
                {" (default: " + unset + ")"});
}

// A flag that was renamed: giving it is a usage error (exit 2) naming the new flag. Hidden
// from --help.
inline void RetireFlag(CLI::App* cmd, const std::string& old_flag, const std::string& now) {
  cmd->add_option_function<std::string>(
         old_flag,
         [old_flag, now](const std::string&) {
           throw Error(ErrorLocation{"", 0, old_flag},
                       "was replaced by " + now + " (SPEC 7.1: frames count from 0)");
         })
      ->group("");
}

inline constexpr const char* kMapHelp =
    "Joint map: a YAML path or a shipped map's name (plugin-gait, cmu, opensim, "
    "plugin-gait-markers; data/maps/), or auto (a humanoid BVH skeleton recognised)";

// The robust loss `--loss` names (none, huber, cauchy), or `fallback` when it was not given.
inline RobustLoss LossFlag(const std::string& name, RobustLoss fallback) {
  if (name.empty()) return fallback;
  const auto loss = RobustLossFromName(name);
  if (!loss) {
    throw Error(ErrorLocation{"", 0, "--loss"},
                "expected none, huber or cauchy, got '" + name + "'");
  }
  return *loss;
}

}  // namespace mannequin::app
