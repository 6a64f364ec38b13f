// Legacy animation data file (SPEC 4.3): one line per time step, x y z of each control point
// in order, whitespace separated, global scan axes, metres.
//
// The legacy format has no place for the frame rate, so it travels in a sidecar beside the
// data file, `<DATA>.meta` (docs/animation_data.md), which the legacy program never opens:
//
//   # mannequin animation data sidecar (docs/animation_data.md)
//   rate_hz: 120
//   steps: 994
//   source: mocap
//   floor_z: 0
//
// `source` (dh | mocap) says whether the points are DH forward kinematics (the scan's own
// proportions) or motion capture (another person: `align` scales the segments), `floor_z`
// the capture's floor height in scan axes (m). `steps` guards against a stale sidecar: a data file
// rewritten by another tool with a different number of lines makes the sidecar an error, never a
// silently wrong clip length.
#pragma once

#include <string>
#include <string_view>

#include "body/control_points.h"

namespace mannequin {

// "<data>.meta": the sidecar's path.
std::string DataFileSidecarPath(const std::string& data_path);

// Reads a data file and, when present, its sidecar (setting rate_hz). `expected_points` > 0
// requires that many points per line; 0 accepts any multiple of 3 as long as every line has the
// same count. Throws Error{file, line, field}.
ControlPointSeries ReadDataFile(const std::string& path, int expected_points = 0);
ControlPointSeries ParseDataFile(const std::string& name, std::string text,
                                 int expected_points = 0);

// The sidecar's content: sets series.rate_hz, source and floor_z after checking `steps`
// against the series.
void ParseDataFileSidecar(const std::string& name, std::string text, ControlPointSeries& series);

// "dh", "mocap" or "unknown" (the sidecar's `source` values; reports use them too).
std::string_view MotionSourceName(MotionSource source);

std::string FormatDataFile(const ControlPointSeries& series);
std::string FormatDataFileSidecar(const ControlPointSeries& series);
// Writes the data file and, when the series has a rate, a source or a floor, its sidecar (else
// removes a stale one).
void WriteDataFile(const std::string& path, const ControlPointSeries& series);

}  // namespace mannequin
