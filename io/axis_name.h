// Signed axis names (SPEC 7.1 --up/--front; the `axes:` of align options, landmarks, joint
// maps and DH models): one of three names, optionally signed, e.g. "x", "+y", "-z" or
// "-frontal"; and the scan frame an input's up and front define.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace mannequin {

// The three axis names of an input's own frame.
inline constexpr std::array<std::string_view, 3> kInputAxisNames = {"x", "y", "z"};

struct SignedAxis {
  int index = 0;  // 0, 1, 2: which of the three names
  int sign = 1;   // +1 or -1
  // sign times the unit vector along `index`.
  Eigen::Vector3d Direction() const;
};

// "x", "+y", "-z" (case and white space ignored), each name one of `names`; nullopt when the
// text is not one of them. Callers turn nullopt into an Error naming their field.
std::optional<SignedAxis> ParseSignedAxis(
    std::string_view text, const std::array<std::string_view, 3>& names = kInputAxisNames);

// What is wrong with `text` as a signed axis of `names` ("expected one of x, y, z, -x, -y, -z,
// got 'w'"), or nullopt when ParseSignedAxis reads it: the check of --up/--front and of every
// `up:`/`front:` key.
std::optional<std::string> SignedAxisProblem(
    std::string_view text, const std::array<std::string_view, 3>& names = kInputAxisNames);

// The rotation scan_from_input of an input whose subject faces `front` with `up` vertical
// (unit directions in the input's axes, perpendicular): its rows are scan x = front, scan y =
// up x front (towards the subject's left) and scan z = up (SPEC 2, scan axes).
Eigen::Matrix3d ScanFromFrontUp(const Eigen::Vector3d& front, const Eigen::Vector3d& up);

}  // namespace mannequin
