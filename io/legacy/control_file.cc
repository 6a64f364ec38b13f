#include "io/legacy/control_file.h"

#include <filesystem>
#include <unordered_map>

#include "io/atomic_file.h"
#include "io/legacy/number_format.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

// Guards against absurd counts in corrupt files (nothing is allocated from them but the
// segment list, which is bounded by the file's own lines).
constexpr long long kMaxCount = 100'000'000;

std::string_view Trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<int> AnimationControl::UsedSteps() const {
  std::vector<int> steps;
  for (int s = 0; stride > 0 && s < time_steps; s += stride) steps.push_back(s);
  return steps;
}

AnimationControl ParseControlFile(const std::string& name, std::string text) {
  TextReader in = TextReader::FromString(name, std::move(text));
  AnimationControl control;
  const std::string counts = "segment-file count, control-point count, time steps, stride";
  in.RequireLine(counts);
  auto tokens = in.RequireTokens(4, counts);
  const char* names[4] = {"segment-file count", "control-point count", "time steps", "stride"};
  int* values[4] = {&control.segment_count, &control.control_point_count, &control.time_steps,
                    &control.stride};
  for (int k = 0; k < 4; ++k) {
    const long long v = in.ParseInt(tokens[k], names[k]);
    if (v < 1 || v > kMaxCount) {
      in.Fail(names[k], "expected a positive integer up to " + std::to_string(kMaxCount) +
                            ", got " + std::string(tokens[k]));
    }
    *values[k] = static_cast<int>(v);
  }
  if (control.stride > control.time_steps) {
    in.Fail("stride", "expected a stride from 1 to the " + std::to_string(control.time_steps) +
                          " time steps, got " + std::to_string(control.stride));
  }
  for (int r = 0; r < 3; ++r) {
    const std::string field = "matrix row " + std::to_string(r + 1);
    in.RequireLine(field);
    tokens = in.RequireTokens(3, field);
    for (int c = 0; c < 3; ++c) {
      control.world_from_segment.linear(r, c) =
          in.ParseDouble(tokens[c], field + " column " + std::to_string(c + 1));
    }
  }
  in.RequireLine("translation");
  tokens = in.RequireTokens(3, "translation");
  for (int c = 0; c < 3; ++c) {
    control.world_from_segment.translation[c] =
        in.ParseDouble(tokens[c], std::string("translation ") + "xyz"[c]);
  }

  // Optional segment list: nothing more, or exactly segment_count non-blank lines.
  std::unordered_map<std::string, int> line_of;
  while (in.NextNonBlankLine()) {
    const std::string path(Trim(in.line()));
    const std::string field = "segment file " + std::to_string(control.segment_files.size() + 1);
    if (static_cast<int>(control.segment_files.size()) == control.segment_count) {
      in.Fail(field, "the first line announces " + std::to_string(control.segment_count) +
                         " segment files, but more are listed");
    }
    const auto [it, fresh] = line_of.emplace(path, in.line_number());
    if (!fresh) {
      in.Fail(field, "'" + path + "' is already listed on line " + std::to_string(it->second));
    }
    control.segment_files.push_back(path);
  }
  if (!control.segment_files.empty() &&
      static_cast<int>(control.segment_files.size()) != control.segment_count) {
    throw Error(ErrorLocation{name, in.line_number() + 1,
                              "segment file " + std::to_string(control.segment_files.size() + 1)},
                "unexpected end of file: the first line announces " +
                    std::to_string(control.segment_count) + " segment files, " +
                    std::to_string(control.segment_files.size()) + " are listed");
  }
  return control;
}

AnimationControl ReadControlFile(const std::string& path) {
  return ParseControlFile(path, ReadTextFile(path));
}

std::vector<std::string> ResolveSegmentFiles(const std::string& control_path,
                                             const AnimationControl& control) {
  const std::filesystem::path folder = std::filesystem::path(control_path).parent_path();
  std::vector<std::string> out;
  out.reserve(control.segment_files.size());
  for (const std::string& file : control.segment_files) {
    const std::filesystem::path p(file);
    out.push_back(p.is_absolute() ? p.string() : (folder / p).string());
  }
  return out;
}

std::string FormatControlFile(const AnimationControl& control) {
  std::string out = Padded(control.segment_count, 5) + Padded(control.control_point_count, 5) +
                    Padded(control.time_steps, 6) + Padded(control.stride, 4) + "\n";
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      out += "   " + ShortestDecimal(control.world_from_segment.linear(r, c));
    out += '\n';
  }
  for (int c = 0; c < 3; ++c)
    out += "   " + ShortestDecimal(control.world_from_segment.translation[c]);
  out += '\n';
  for (const std::string& file : control.segment_files) out += file + '\n';
  return out;
}

void WriteControlFile(const std::string& path, const AnimationControl& control) {
  WriteStringAtomically(path, FormatControlFile(control));
}

}  // namespace mannequin
