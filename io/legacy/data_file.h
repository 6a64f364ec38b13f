// Legacy animation data file (SPEC 4.3): one line per time step, x y z of each control point
// in order, whitespace separated, global scan axes, metres.
#pragma once

#include <string>

#include "body/control_points.h"

namespace mannequin {

// Reads a data file. `expected_points` > 0 requires that many points per line; 0 accepts any
// multiple of 3 as long as every line has the same count. Throws Error{file, line, field}.
ControlPointSeries ReadDataFile(const std::string& path, int expected_points = 0);
ControlPointSeries ParseDataFile(const std::string& name, std::string text,
                                 int expected_points = 0);

std::string FormatDataFile(const ControlPointSeries& series);
void WriteDataFile(const std::string& path, const ControlPointSeries& series);

}  // namespace mannequin
