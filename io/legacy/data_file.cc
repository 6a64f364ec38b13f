#include "io/legacy/data_file.h"

#include <algorithm>

#include "io/atomic_file.h"
#include "io/legacy/number_format.h"
#include "io/text_reader.h"

namespace mannequin {

ControlPointSeries ParseDataFile(const std::string& name, std::string text, int expected_points) {
  TextReader in = TextReader::FromString(name, std::move(text));
  ControlPointSeries series;
  series.point_count = expected_points;
  int step = 0;
  while (in.NextNonBlankLine()) {
    const auto tokens = in.Tokens();
    if (series.point_count == 0) {
      if (tokens.size() % 3 != 0) {
        in.Fail("time step 1", "expected x y z per control point (a multiple of 3 values), got " +
                                   std::to_string(tokens.size()));
      }
      series.point_count = static_cast<int>(tokens.size() / 3);
    }
    if (tokens.size() != static_cast<std::size_t>(series.point_count) * 3) {
      in.Fail("time step " + std::to_string(step + 1),
              "expected " + std::to_string(series.point_count * 3) + " values (" +
                  std::to_string(series.point_count) + " control points x y z), got " +
                  std::to_string(tokens.size()));
    }
    for (int p = 0; p < series.point_count; ++p) {
      Eigen::Vector3d v;
      for (int c = 0; c < 3; ++c) {
        v[c] = in.ParseDouble(tokens[3 * p + c], "control point " + std::to_string(p + 1) + " " +
                                                     std::string(1, "xyz"[c]));
      }
      series.points.push_back(v);
    }
    ++step;
  }
  if (step == 0) {
    throw Error(ErrorLocation{name, std::max(1, in.line_number()), "time step 1"},
                "no time steps (empty data file)");
  }
  return series;
}

ControlPointSeries ReadDataFile(const std::string& path, int expected_points) {
  return ParseDataFile(path, ReadTextFile(path), expected_points);
}

std::string FormatDataFile(const ControlPointSeries& series) {
  std::string out;
  out.reserve(series.points.size() * 3 * 14);
  for (int s = 0; s < series.StepCount(); ++s) {
    for (int p = 1; p <= series.point_count; ++p) {
      const Eigen::Vector3d& v = series.At(s, p);
      for (int c = 0; c < 3; ++c) {
        if (p > 1 || c > 0) out += ' ';
        out += Fixed(v[c], 0, 9);
      }
    }
    out += '\n';
  }
  return out;
}

void WriteDataFile(const std::string& path, const ControlPointSeries& series) {
  WriteStringAtomically(path, FormatDataFile(series));
}

}  // namespace mannequin
