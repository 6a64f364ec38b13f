#include "io/axis_name.h"

#include <Eigen/Geometry>
#include <cctype>
#include <string>

namespace mannequin {

Eigen::Vector3d SignedAxis::Direction() const {
  return static_cast<double>(sign) * Eigen::Vector3d::Unit(index);
}

std::optional<SignedAxis> ParseSignedAxis(std::string_view text,
                                          const std::array<std::string_view, 3>& names) {
  std::string t;
  for (char c : text) {
    if (!std::isspace(static_cast<unsigned char>(c)))
      t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  SignedAxis axis;
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) {
    axis.sign = t[0] == '-' ? -1 : 1;
    t.erase(0, 1);
  }
  for (int k = 0; k < 3; ++k) {
    if (t == names[k]) {
      axis.index = k;
      return axis;
    }
  }
  return std::nullopt;
}

std::optional<std::string> SignedAxisProblem(std::string_view text,
                                             const std::array<std::string_view, 3>& names) {
  if (ParseSignedAxis(text, names)) return std::nullopt;
  std::string expected;
  for (const char* sign : {"", "-"}) {
    for (std::string_view name : names)
      expected += (expected.empty() ? "" : ", ") + (sign + std::string(name));
  }
  return "expected one of " + expected + ", got '" + std::string(text) + "'";
}

Eigen::Matrix3d ScanFromFrontUp(const Eigen::Vector3d& front, const Eigen::Vector3d& up) {
  Eigen::Matrix3d scan_from_input;
  scan_from_input.row(0) = front.transpose();
  scan_from_input.row(1) = up.cross(front).transpose();
  scan_from_input.row(2) = up.transpose();
  return scan_from_input;
}

}  // namespace mannequin
