#include "io/legacy/data_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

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

std::string DataFileSidecarPath(const std::string& data_path) { return data_path + ".meta"; }

std::string_view MotionSourceName(MotionSource source) {
  switch (source) {
    case MotionSource::kDh:
      return "dh";
    case MotionSource::kMocap:
      return "mocap";
    case MotionSource::kUnknown:
      break;
  }
  return "unknown";
}

void ParseDataFileSidecar(const std::string& name, std::string text, ControlPointSeries& series) {
  TextReader in = TextReader::FromString(name, std::move(text));
  double rate = 0.0;
  long long steps = -1;
  MotionSource source = MotionSource::kUnknown;
  std::optional<double> floor_z;
  while (in.NextNonBlankLine('#')) {
    const std::string_view line = in.line();
    const auto colon = line.find(':');
    if (colon == std::string_view::npos) in.Fail("key", "expected 'key: value'");
    const auto key_tokens = SplitWhitespace(line.substr(0, colon));
    auto value_tokens = SplitWhitespace(line.substr(colon + 1));
    if (key_tokens.size() != 1 || value_tokens.size() != 1) in.Fail("key", "expected 'key: value'");
    const std::string key(key_tokens[0]);
    const std::string_view value = value_tokens[0];
    if (key == "rate_hz") {
      rate = in.ParseDouble(value, "rate_hz");
      if (!(rate > 0)) in.Fail("rate_hz", "must be above 0 (time steps per second)");
    } else if (key == "steps") {
      steps = in.ParseInt(value, "steps");
    } else if (key == "source") {
      if (value == "dh") {
        source = MotionSource::kDh;
      } else if (value == "mocap") {
        source = MotionSource::kMocap;
      } else {
        in.Fail("source", "expected dh or mocap, found '" + std::string(value) + "'");
      }
    } else if (key == "floor_z") {
      floor_z = in.ParseDouble(value, "floor_z");
    } else {
      in.Fail(key, "unknown key (expected rate_hz, steps, source or floor_z)");
    }
  }
  if (steps >= 0 && steps != series.StepCount()) {
    throw Error(ErrorLocation{name, 0, "steps"},
                "says " + std::to_string(steps) + " time steps, but the data file has " +
                    std::to_string(series.StepCount()) + " (a stale sidecar: fix or delete it)");
  }
  series.rate_hz = rate;
  series.source = source;
  series.floor_z = floor_z;
}

ControlPointSeries ReadDataFile(const std::string& path, int expected_points) {
  ControlPointSeries series = ParseDataFile(path, ReadTextFile(path), expected_points);
  const std::string sidecar = DataFileSidecarPath(path);
  std::error_code ec;
  if (std::filesystem::is_regular_file(sidecar, ec))
    ParseDataFileSidecar(sidecar, ReadTextFile(sidecar), series);
  return series;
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

namespace {

bool HasSidecarContent(const ControlPointSeries& series) {
  return (std::isfinite(series.rate_hz) && series.rate_hz > 0) ||
         series.source != MotionSource::kUnknown ||
         (series.floor_z && std::isfinite(*series.floor_z));
}

}  // namespace

std::string FormatDataFileSidecar(const ControlPointSeries& series) {
  std::string out = "# mannequin animation data sidecar (docs/animation_data.md)\n";
  char number[64];
  if (std::isfinite(series.rate_hz) && series.rate_hz > 0) {
    std::snprintf(number, sizeof number, "rate_hz: %.9g\n", series.rate_hz);
    out += number;
  }
  out += "steps: " + std::to_string(series.StepCount()) + "\n";
  if (series.source != MotionSource::kUnknown) {
    out += "source: " + std::string(MotionSourceName(series.source)) + "\n";
  }
  if (series.floor_z && std::isfinite(*series.floor_z)) {
    std::snprintf(number, sizeof number, "floor_z: %.9g\n", *series.floor_z);
    out += number;
  }
  return out;
}

void WriteDataFile(const std::string& path, const ControlPointSeries& series) {
  WriteStringAtomically(path, FormatDataFile(series));
  const std::string sidecar = DataFileSidecarPath(path);
  if (HasSidecarContent(series)) {
    WriteStringAtomically(sidecar, FormatDataFileSidecar(series));
  } else {
    std::error_code ec;
    std::filesystem::remove(sidecar, ec);  // a bare series must not inherit an old rate
  }
}

}  // namespace mannequin
