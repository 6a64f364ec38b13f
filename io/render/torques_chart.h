// `mannequin render --torques T.json`: a line chart of the clothing's generalised forces over
// the motion (the revolute DOFs with the largest peaks, N m), or for a mocap report the moment
// magnitude on each group (N m), from the JSON `mannequin torques` writes
// (io/report/torques_report.h).
#pragma once

#include <string>
#include <vector>

#include "io/render/image.h"

namespace mannequin {

struct TorqueChartData {
  std::string title;                        // what is drawn
  std::string unit = "N m";                 // of every series
  double fps = 100.0;                       // frames per second (the x axis in seconds)
  std::vector<int> frames;                  // frame index per sample
  std::vector<std::string> names;           // series names
  std::vector<std::vector<double>> values;  // [series][sample]
};

// Throws Error naming the file on a report that is not JSON or has no frames.
TorqueChartData ParseTorqueChartData(const std::string& name, const std::string& json_text);
TorqueChartData ReadTorqueChartData(const std::string& path);

// The `max_series` series with the largest peak |value|, one coloured line each, with a zero
// line, axes in seconds and N m, and a legend. Throws Error on a size below 320 x 200.
Image RenderTorqueChart(const TorqueChartData& data, int width, int height, int max_series = 8);

}  // namespace mannequin
