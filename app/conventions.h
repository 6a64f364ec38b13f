// The CLI conventions every command shares (SPEC 7.1), wired once: the frame flags
// (`--frames A:B`, `--frame K`), retired flags that name their replacement, and the rate a
// motion's outputs use (the data's own unless `--fps` overrides it).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "calib/alignment.h"
#include "core/error.h"
#include "core/frame_range.h"
#include "io/cli_values.h"
#include "io/mocap/map_lookup.h"
#include "retarget/animator.h"
#include "workflows/shipped_data.h"

namespace mannequin::app {

inline constexpr const char* kFramesHelp =
    "Frames A:B (frames count from 0; A inclusive, B exclusive; A: or :B open)";
inline constexpr const char* kFrameHelp = "One frame K (frames count from 0)";

// The text of --frames and --frame, filled by the parser (the input frame's --units/--up/
// --front are workflows/input_frame_choice.h's FrameFlags).
struct FrameRangeFlags {
  std::string frames;
  std::string frame;

  // Both flags; they exclude each other. `what` ends the help, e.g. " of the history".
  void AddTo(CLI::App* cmd, const std::string& what = "") {
    auto* range = cmd->add_option("--frames", frames, kFramesHelp + what);
    cmd->add_option("--frame", frame, kFrameHelp + what)->excludes(range);
  }
  // The selection: all frames when neither flag was given.
  FrameRange Range() const {
    if (!frame.empty()) return ParseSingleFrame(frame, "--frame");
    if (!frames.empty()) return ParseFrameRange(frames, "--frames");
    return FrameRange::All();
  }
};

// --rest-frame R: the data frame the mannequin's meshes are posed in (the frame `align
// --frame` fitted). Unset (-1), the command's default: SPEC 6.2's first used frame for animate
// and patches, frame 0 for render.
struct RestFrameFlag {
  int frame = -1;

  void AddTo(CLI::App* cmd, const std::string& unset) {
    cmd->add_option("--rest-frame", frame,
                    "Frame of the data the mannequin is posed in (the one `align --frame` "
                    "fitted; default: " +
                        unset + ")")
        ->check(CLI::NonNegativeNumber);
  }
  // Sets options.rest_step when given (or when `fallback` >= 0), checked against the data's
  // `steps`.
  void ApplyTo(AnimationOptions& options, int steps, int fallback = -1) const {
    const int rest = frame >= 0 ? frame : fallback;
    if (rest < 0) return;
    if (rest >= steps) {
      throw Error(ErrorLocation{"", 0, "--rest-frame"}, "frame " + std::to_string(rest) +
                                                            " is beyond the data: it has " +
                                                            std::to_string(steps) + " frames");
    }
    options.rest_step = rest;
  }
};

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

}  // namespace mannequin::app
