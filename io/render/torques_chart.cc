#include "io/render/torques_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>

#include "core/error.h"
#include "io/render/draw_plugin.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

using Json = nlohmann::json;

constexpr Bgr kBackground{255, 255, 255};
constexpr Bgr kInk{40, 40, 40};
constexpr Bgr kGrid{225, 225, 225};
// Tableau 10 (BGR): distinct on white, colour-blind friendlier than pure hues.
constexpr Bgr kPalette[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                            {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                            {34, 189, 188},  {207, 190, 23}};

// The drawing calls (OpenCV in the render plugin, loaded by the first one).
const DrawPlugin& Draw() { return LoadDrawPlugin(); }

void Text(Image& image, const std::string& text, PixelPoint at, double scale = 0.42) {
  Draw().text(image, text.c_str(), at, scale, kInk);
}

void Line(Image& image, PixelPoint from, PixelPoint to, Bgr colour, int thickness = 1) {
  Draw().line(image, from, to, colour, thickness, Stroke::kSharp);
}

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, std::abs(v) >= 10 ? "%.0f" : "%.2g", v);
  return buffer;
}

// A "nice" tick step (1, 2 or 5 x 10^k) giving about `count` ticks over `span`.
double TickStep(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * power) return m * power;
  return 10 * power;
}

}  // namespace

TorqueChartData ParseTorqueChartData(const std::string& name, const std::string& json_text) {
  Json json;
  try {
    json = Json::parse(json_text);
  } catch (const Json::exception& e) {
    throw Error(ErrorLocation{name, 0, "json"}, std::string("not a torques report: ") + e.what());
  }
  TorqueChartData data;
  if (!json.is_object() || !json.contains("frames") || !json["frames"].is_array() ||
      json["frames"].empty())
    throw Error(ErrorLocation{name, 0, "frames"}, "expected a torques report with frames");
  if (json.contains("fps") && json["fps"].is_number()) data.fps = json["fps"].get<double>();
  try {
    const bool dh = json.value("source", std::string("dh")) == "dh";
    data.title = dh ? "clothing torques on the revolute DOFs (N m)"
                    : "clothing moment on each group about its proximal joint (N m)";
    const Json& first = json["frames"][0];
    const Json& series = dh ? first.at("tau") : first.at("groups");
    for (auto it = series.begin(); it != series.end(); ++it) {
      if (dh && json.contains("dofs")) {
        bool revolute = true;
        for (const Json& d : json["dofs"])
          if (d.at("name") == it.key()) revolute = d.at("type") == "revolute";
        if (!revolute) continue;  // N and N m do not share an axis
      }
      data.names.push_back(it.key());
    }
    data.values.resize(data.names.size());
    for (const Json& frame : json["frames"]) {
      data.frames.push_back(frame.at("frame").get<int>());
      for (std::size_t s = 0; s < data.names.size(); ++s) {
        if (dh) {
          data.values[s].push_back(frame.at("tau").at(data.names[s]).get<double>());
        } else {
          const Json& m = frame.at("groups").at(data.names[s]).at("moment");
          data.values[s].push_back(
              std::hypot(m.at(0).get<double>(), m.at(1).get<double>(), m.at(2).get<double>()));
        }
      }
    }
  } catch (const Json::exception& e) {
    throw Error(ErrorLocation{name, 0, "frames"},
                std::string("malformed torques report: ") + e.what());
  }
  return data;
}

TorqueChartData ReadTorqueChartData(const std::string& path) {
  return ParseTorqueChartData(path, ReadTextFile(path));
}

Image RenderTorqueChart(const TorqueChartData& data, int width, int height, int max_series) {
  if (width < 320 || height < 200 || width > 16384 || height > 16384)
    throw Error(ErrorLocation{"", 0, "size"}, "a torque chart needs at least 320 x 200 pixels");
  Image image(width, height, kBackground);
  // The series with the largest peaks, largest first.
  std::vector<double> peak(data.names.size(), 0.0);
  for (std::size_t s = 0; s < data.names.size(); ++s)
    for (double v : data.values[s]) peak[s] = std::max(peak[s], std::abs(v));
  std::vector<int> order(data.names.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return peak[a] > peak[b]; });
  if (static_cast<int>(order.size()) > max_series) order.resize(max_series);
  double low = 0.0, high = 0.0;
  for (int s : order) {
    for (double v : data.values[s]) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (high - low <= 0) high = low + 1.0;  // all zero: an empty but labelled chart
  const double pad = 0.05 * (high - low);
  low -= pad;
  high += pad;
  const int left = 64, right = 170, top = 34, bottom = 40;
  const int plot_w = width - left - right, plot_h = height - top - bottom;
  const double t0 = data.frames.empty() ? 0.0 : data.frames.front() / data.fps;
  const double t1 = data.frames.empty() ? 1.0 : std::max(data.frames.back() / data.fps, t0 + 1e-9);
  auto x_of = [&](double t) { return left + plot_w * (t - t0) / (t1 - t0); };
  auto y_of = [&](double v) { return top + plot_h * (high - v) / (high - low); };
  Text(image, data.title, {left, 22}, 0.5);
  // Grid and ticks.
  const double vstep = TickStep(high - low, 8);
  for (double v = std::ceil(low / vstep) * vstep; v <= high; v += vstep) {
    const int y = static_cast<int>(y_of(v));
    Line(image, {left, y}, {left + plot_w, y}, kGrid);
    Text(image, Number(std::abs(v) < 1e-12 * vstep ? 0.0 : v), {6, y + 4});
  }
  const double tstep = TickStep(t1 - t0, 8);
  for (double t = std::ceil(t0 / tstep) * tstep; t <= t1 + 1e-12; t += tstep) {
    const int x = static_cast<int>(x_of(t));
    Line(image, {x, top}, {x, top + plot_h}, kGrid);
    Text(image, Number(t), {x - 8, top + plot_h + 16});
  }
  Text(image, "time (s)", {left + plot_w / 2 - 24, height - 8});
  Line(image, {left, static_cast<int>(y_of(0))}, {left + plot_w, static_cast<int>(y_of(0))}, kInk);
  DrawRectangle(image, left, top, plot_w, plot_h, kInk, 1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& values = data.values[order[i]];
    const Bgr colour = kPalette[i % std::size(kPalette)];
    std::vector<PixelPoint> line;
    for (std::size_t k = 0; k < values.size(); ++k)
      line.push_back(
          {static_cast<int>(x_of(data.frames[k] / data.fps)), static_cast<int>(y_of(values[k]))});
    if (line.size() == 1) Draw().circle(image, line[0], 3, colour, kFilled, Stroke::kSmooth);
    Draw().polyline(image, line.data(), static_cast<int>(line.size()), colour, 2, Stroke::kSmooth);
    const int y = top + 8 + static_cast<int>(i) * 18;
    Line(image, {width - right + 10, y}, {width - right + 30, y}, colour, 3);
    Text(image, data.names[order[i]], {width - right + 36, y + 4}, 0.4);
  }
  return image;
}

}  // namespace mannequin
