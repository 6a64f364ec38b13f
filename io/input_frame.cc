#include "io/input_frame.h"

#include <cmath>
#include <optional>

#include "core/units.h"
#include "io/axis_name.h"

namespace mannequin {
namespace {

Eigen::Vector3d AxisVector(const std::string& axis, const ErrorLocation& where,
                           const std::string& what) {
  if (const auto problem = SignedAxisProblem(axis)) throw Error(where, what + ": " + *problem);
  return ParseSignedAxis(axis)->Direction();
}

}  // namespace

double MetresPerUnit(const std::string& units, const ErrorLocation& where) {
  if (const std::optional<double> metres = MetresPerLengthUnit(units)) return *metres;
  ErrorLocation w = where;
  if (w.field.empty()) w.field = "units";
  throw Error(w, *LengthUnitProblem(units));
}

InputFrame MakeInputFrame(const std::string& units, const std::string& up, const std::string& front,
                          const ErrorLocation& where) {
  InputFrame frame;
  frame.metres_per_unit = MetresPerUnit(units, where);
  ErrorLocation w = where;
  w.field = where.field.empty() ? "up" : where.field;
  const Eigen::Vector3d u = AxisVector(up, w, "up");
  w.field = where.field.empty() ? "front" : where.field;
  const Eigen::Vector3d f = AxisVector(front, w, "front");
  if (std::abs(u.dot(f)) > 0.5) {
    throw Error(w, "up '" + up + "' and front '" + front + "' must be different axes");
  }
  frame.scan_from_input = ScanFromFrontUp(f, u);
  return frame;
}

std::string InputAxisAlong(const InputFrame& frame, int scan_axis) {
  const auto row = frame.scan_from_input.row(scan_axis);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(row[k]) - 1.0) < 1e-9) {
      return std::string(row[k] < 0 ? "-" : "") + std::string(kInputAxisNames[k]);
    }
  }
  return "";
}

}  // namespace mannequin
