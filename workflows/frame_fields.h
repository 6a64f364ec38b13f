// The frames a command uses (SPEC 7.1: frames count from 0), registered once
// (core/option_registry.h) for every command that takes them: `frames` (A:B, either side open,
// B exclusive), `frame` (one frame K) and `rest_frame` (the data frame the mannequin is posed
// in), each with the shared parser of io/cli_values.h as its check. app/ binds the ones a
// command has to its flags (the help's `more` says what they select there), a batch step block
// takes them as keys (workflows/batch_steps.cc) checked at load with the same check.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/frame_range.h"
#include "core/option_registry.h"

namespace mannequin {

// The frame selection as given (by flags or a manifest's keys); the command turns it into its
// request's FrameRange (Range) and rest frame.
struct FrameSelection {
  std::string frames;   // "A:B" as given; "" not given
  std::string frame;    // "K" as given; "" not given
  int rest_frame = -1;  // the data frame the mannequin is posed in; -1 not given

  // --frame or --frames was given.
  bool Given() const { return !frames.empty() || !frame.empty(); }
  // The flag the selection came from, for messages: "--frame" or "--frames".
  const char* Flag() const { return frame.empty() ? "--frames" : "--frame"; }
  // Frame K, else the range A:B, else every frame.
  FrameRange Range() const;
  // The rest frame when given.
  std::optional<int> RestFrame() const {
    return rest_frame >= 0 ? std::optional<int>(rest_frame) : std::nullopt;
  }
};

// What is wrong with `text` as --frames' A:B or --frame's K (the parsers' messages), or nullopt.
std::optional<std::string> FrameRangeProblem(std::string_view text);
std::optional<std::string> SingleFrameProblem(std::string_view text);

// frames, frame, rest_frame: built once.
const OptionRegistry<FrameSelection>& FrameSelectionFields();

}  // namespace mannequin
