// Values typed on the command line, parsed once for every command (SPEC 7.1): frame ranges,
// single frames and lengths with a unit suffix. Errors name the flag the user typed.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/frame_range.h"
#include "core/option_registry.h"
#include "io/text_reader.h"

namespace mannequin {

// "A:B", "A:", ":B" or ":" (A inclusive, B exclusive, frames from 0). A lone "K" is refused
// with a hint to use --frame K, so that a range is never mistaken for a single frame.
FrameRange ParseFrameRange(std::string_view text, const std::string& flag = "--frames");

// A frame index >= 0, as given to --frame K.
FrameRange ParseSingleFrame(std::string_view text, const std::string& flag = "--frame");

// A length in metres from "0.01", "0.01m", "10mm", "1cm", "1.5 dm". A bare number is metres.
double ParseLength(std::string_view text, const std::string& flag);

// A length as typed: its metres, and whether a unit was written ("10mm") or not ("0.01"), with
// the text trimmed (a check of bare numbers names it: core/option_registry.h check_bare).
struct TypedLength {
  double metres = 0.0;
  bool has_unit = false;
  std::string text;
};
TypedLength ParseTypedLength(std::string_view text, const std::string& flag);

// The one reading of a registered field's flag text (core/option_registry.h), for the CLI
// (app/option_flags.h) and a batch manifest's args (io/batch/step_option_keys.h): sets `field`
// in `options` from `text` and returns nullopt, or returns what is wrong (the field keeps its
// value). A length takes its unit suffix (ParseTypedLength), a bare one is checked by
// check_bare too; a choice is one of the registered names ("expected A, B or C, got 'x'"); a
// text runs check_text; a plain or whole number is read by ParseFiniteDouble/ParseInteger, the
// manifest's reading (the CLI lets CLI11 read those, with CLI11's messages, and calls
// OptionField::SetNumber); each value then runs the field's registered check. A yes/no field
// takes no text.
template <typename Options>
std::optional<std::string> SetFieldFromFlagText(const OptionField<Options>& field, Options& options,
                                                std::string_view text) {
  const ErrorLocation where{"", 0, field.Flag()};
  try {
    switch (field.kind) {
      case OptionKind::kLength: {
        const TypedLength length = ParseTypedLength(text, field.Flag());
        if (field.check_bare && !length.has_unit) {
          if (auto why = field.check_bare(length.text, length.metres)) return why;
        }
        return field.SetNumber(options, length.metres);
      }
      case OptionKind::kInteger:
        return field.SetNumber(options, static_cast<double>(ParseInteger(text, where)));
      case OptionKind::kNumber:
        return field.SetNumber(options, ParseFiniteDouble(text, where));
      case OptionKind::kChoice:
        if (field.choose(options, text)) return std::nullopt;
        return "expected " + OptionChoiceNames(field.choices) + ", got '" + std::string(text) + "'";
      case OptionKind::kText:
        return field.SetText(options, text);
      case OptionKind::kBool:
      case OptionKind::kStructured:
        return std::nullopt;
    }
  } catch (const Error& e) {
    return e.problem();
  }
  return std::nullopt;
}

// "I/N" (0 <= I < N) of --shard: shard I of N.
struct Shard {
  int index = 0;
  int count = 1;
};
Shard ParseShard(std::string_view text, const std::string& flag = "--shard");

}  // namespace mannequin
