#include "io/cli_values.h"

#include <cmath>
#include <utility>

#include "core/units.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

int ParseFrameIndex(std::string_view text, const std::string& flag) {
  const ErrorLocation where{"", 0, flag};
  const long long k = ParseInteger(Trim(text), where);
  if (k < 0) throw Error(where, "frames count from 0, found " + std::string(text));
  if (k > 1'000'000'000) throw Error(where, "frame " + std::string(text) + " is out of range");
  return static_cast<int>(k);
}

// Splits "10mm" into (10, 0.001); "10" into (10, 1) with `suffixed` false.
struct LengthToken {
  double value = 0.0;
  double metres_per_unit = 1.0;
  bool suffixed = false;
};

LengthToken SplitLength(std::string_view text, const std::string& flag) {
  const ErrorLocation where{"", 0, flag};
  std::string_view s = Trim(text);
  LengthToken token;
  // The longest unit name that ends the text ("mm" before "m"), in any case (core/units.h).
  const LengthUnit* unit = nullptr;
  for (const LengthUnit& u : kLengthUnits) {
    if (s.size() > u.name.size() && FindLengthUnit(s.substr(s.size() - u.name.size())) == &u &&
        (unit == nullptr || u.name.size() > unit->name.size())) {
      unit = &u;
    }
  }
  if (unit != nullptr) {
    s = Trim(s.substr(0, s.size() - unit->name.size()));
    token.metres_per_unit = unit->metres;
    token.suffixed = true;
  }
  if (s.empty()) {
    throw Error(where, "expected a length such as 0.01, 10mm, 1cm or 0.01m, found '" +
                           std::string(text) + "'");
  }
  token.value = ParseFiniteDouble(s, where);
  return token;
}

}  // namespace

FrameRange ParseFrameRange(std::string_view text, const std::string& flag) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) {
    throw Error(ErrorLocation{"", 0, flag},
                "expected A:B (frames from 0, A inclusive, B exclusive, either side may be "
                "open), found '" +
                    std::string(text) + "'; one frame is --frame K");
  }
  FrameRange range;
  const std::string_view a = Trim(text.substr(0, colon));
  const std::string_view b = Trim(text.substr(colon + 1));
  if (!a.empty()) range.begin = ParseFrameIndex(a, flag);
  if (!b.empty()) range.end = ParseFrameIndex(b, flag);
  if (range.begin && range.end && *range.end <= *range.begin) {
    throw Error(ErrorLocation{"", 0, flag},
                "the range '" + std::string(text) + "' holds no frame (B is exclusive)");
  }
  return range;
}

FrameRange ParseSingleFrame(std::string_view text, const std::string& flag) {
  return FrameRange::Single(ParseFrameIndex(text, flag));
}

double ParseLength(std::string_view text, const std::string& flag) {
  return ParseTypedLength(text, flag).metres;
}

TypedLength ParseTypedLength(std::string_view text, const std::string& flag) {
  const LengthToken token = SplitLength(text, flag);
  return {token.value * token.metres_per_unit, token.suffixed, std::string(Trim(text))};
}

Shard ParseShard(std::string_view text, const std::string& flag) {
  const std::string shard(text);
  const auto slash = shard.find('/');
  const ErrorLocation where{flag, 0, ""};
  if (slash == std::string::npos)
    throw Error(where, "expected I/N (0 <= I < N), got '" + shard + "'");
  const long long i = ParseInteger(shard.substr(0, slash), where);
  const long long n = ParseInteger(shard.substr(slash + 1), where);
  if (n < 1 || i < 0 || i >= n)
    throw Error(where, "expected I/N with 0 <= I < N, got '" + shard + "'");
  return {static_cast<int>(i), static_cast<int>(n)};
}

}  // namespace mannequin
