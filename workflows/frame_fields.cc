#include "workflows/frame_fields.h"

#include "core/error.h"
#include "io/cli_values.h"

namespace mannequin {

FrameRange FrameSelection::Range() const {
  if (!frame.empty()) return ParseSingleFrame(frame, "--frame");
  if (!frames.empty()) return ParseFrameRange(frames, "--frames");
  return FrameRange::All();
}

std::optional<std::string> FrameRangeProblem(std::string_view text) {
  try {
    ParseFrameRange(text, "--frames");
  } catch (const Error& e) {
    return e.problem();
  }
  return std::nullopt;
}

std::optional<std::string> SingleFrameProblem(std::string_view text) {
  try {
    ParseSingleFrame(text, "--frame");
  } catch (const Error& e) {
    return e.problem();
  }
  return std::nullopt;
}

const OptionRegistry<FrameSelection>& FrameSelectionFields() {
  static const OptionRegistry<FrameSelection> fields = [] {
    OptionRegistry<FrameSelection> r;
    r.Text("frames", "Frames A:B (frames count from 0; A inclusive, B exclusive; A: or :B open)",
           [](FrameSelection& s) -> std::string& { return s.frames; })
        .TextCheck(FrameRangeProblem)
        .Text("frame", "One frame K (frames count from 0)",
              [](FrameSelection& s) -> std::string& { return s.frame; })
        .TextCheck(SingleFrameProblem)
        .Integer(
            "rest_frame",
            "Frame of the data the mannequin is posed in, the one `align --frame` fitted",
            [](FrameSelection& s) -> int& { return s.rest_frame; },
            [](double k) -> std::optional<std::string> {
              if (k < 0) return "frames count from 0, found " + OptionNumberText(k);
              return std::nullopt;
            });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
