#include "io/yaml/axes_block.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <optional>
#include <string_view>

#include "core/units.h"
#include "io/axis_name.h"

namespace mannequin {
namespace {

// Scan axis names as SPEC 5 writes them (row order of scan_from_file).
constexpr std::array<std::string_view, 3> kScanAxisNames = {"frontal", "lateral", "vertical"};

constexpr const char* kSpellings =
    "expected {x: lateral, y: vertical, z: frontal} (file axis: scan axis), or the older "
    "{frontal: z, lateral: x, up: y} or {front: z, up: y}";

SignedAxis AxisValue(const YamlReader& r, const YAML::Node& value, const std::string& field,
                     const std::array<std::string_view, 3>& names, const std::string& expected) {
  const std::string text = r.Scalar(value, field);
  const std::optional<SignedAxis> axis = ParseSignedAxis(text, names);
  if (!axis) r.Fail(value, field, "expected " + expected + ", got '" + text + "'");
  return *axis;
}

// {x: lateral, y: vertical, z: frontal}: column c (file axis c) gets its scan axis.
Eigen::Matrix3d FileToScan(const YamlReader& r, const YAML::Node& node, const std::string& field) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  std::array<bool, 3> used = {false, false, false};
  for (int c = 0; c < 3; ++c) {
    const std::string key(kInputAxisNames[c]);
    const std::string key_field = field + "." + key;
    if (!node[key]) r.Fail(node, key_field, "missing file axis '" + key + "'; " + kSpellings);
    const SignedAxis scan = AxisValue(r, node[key], key_field, kScanAxisNames,
                                      "frontal, lateral or vertical (optionally with '-')");
    if (used[scan.index]) {
      r.Fail(node[key], key_field,
             "scan axis '" + std::string(kScanAxisNames[scan.index]) + "' is used twice");
    }
    used[scan.index] = true;
    m(scan.index, c) = scan.sign;
  }
  return m;
}

// {frontal: z, lateral: x, up: y}: row k (scan axis k) gets its file axis.
Eigen::Matrix3d ScanToFile(const YamlReader& r, const YAML::Node& node, const std::string& field) {
  constexpr std::array<const char*, 3> keys = {"frontal", "lateral", "up"};
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  std::array<bool, 3> used = {false, false, false};
  for (int k = 0; k < 3; ++k) {
    const std::string key_field = field + "." + keys[k];
    if (!node[keys[k]]) r.Fail(node, key_field, std::string("missing '") + keys[k] + "'");
    const SignedAxis file =
        AxisValue(r, node[keys[k]], key_field, kInputAxisNames, "x, y, z, -x, -y or -z");
    if (used[file.index]) {
      r.Fail(node[keys[k]], key_field,
             "file axis '" + std::string(kInputAxisNames[file.index]) +
                 "' is used twice (frontal, lateral and up must name different file axes)");
    }
    used[file.index] = true;
    m(k, file.index) = file.sign;
  }
  return m;
}

// {front: z, up: y}: the lateral axis is up x front.
Eigen::Matrix3d FrontUp(const YamlReader& r, const YAML::Node& node, const std::string& field) {
  for (const char* key : {"front", "up"}) {
    if (!node[key]) r.Fail(node, field + "." + key, "expected front and up");
  }
  const char* expected = "x, y, z, -x, -y or -z";
  const Eigen::Vector3d f =
      AxisValue(r, node["front"], field + ".front", kInputAxisNames, expected).Direction();
  const Eigen::Vector3d u =
      AxisValue(r, node["up"], field + ".up", kInputAxisNames, expected).Direction();
  if (f.cross(u).norm() == 0.0) r.Fail(node, field, "front and up must be different axes");
  return ScanFromFrontUp(f, u);
}

}  // namespace

Eigen::Matrix3d ParseAxesBlock(const YamlReader& r, const YAML::Node& node,
                               const std::string& field) {
  const auto keys =
      r.Keys(node, field, {"x", "y", "z", "frontal", "lateral", "up", "front", "vertical"});
  const bool file_keys = keys.count("x") + keys.count("y") + keys.count("z") > 0;
  const bool scan_keys = keys.count("frontal") + keys.count("lateral") > 0;
  const bool front_key = keys.count("front") > 0;
  if (keys.count("vertical")) {
    r.Fail(keys.at("vertical"), field + ".vertical",
           "a scan axis is a value, not a key, in this direction; " + std::string(kSpellings));
  }
  if (file_keys + scan_keys + front_key != 1) r.Fail(node, field, kSpellings);
  const Eigen::Matrix3d m = file_keys   ? FileToScan(r, node, field)
                            : scan_keys ? ScanToFile(r, node, field)
                                        : FrontUp(r, node, field);
  if (m.determinant() < 0) {
    r.Fail(node, field,
           "the mapping is left-handed (it would mirror left and right): frontal x lateral "
           "(towards the left) must be vertical");
  }
  return m;
}

std::string AxesBlockText(const Eigen::Matrix3d& scan_from_file) {
  std::string out = "{";
  for (int c = 0; c < 3; ++c) {
    std::string name;
    int nonzero = 0;
    for (int k = 0; k < 3; ++k) {
      const double v = scan_from_file(k, c);
      if (v != 0.0) ++nonzero;
      if (std::abs(v) == 1.0) name = (v < 0 ? "-" : "") + std::string(kScanAxisNames[k]);
    }
    if (name.empty() || nonzero != 1) {
      throw Error("an axes mapping that is not a signed permutation cannot be written");
    }
    out += (c == 0 ? "" : ", ") + std::string(kInputAxisNames[c]) + ": " + name;
  }
  return out + "}";
}

double ParseUnitsName(const YamlReader& r, const YAML::Node& node, const std::string& field) {
  const std::string name = r.Scalar(node, field);
  if (const std::optional<double> metres = MetresPerLengthUnit(name)) return *metres;
  r.Fail(node, field, "expected one of " + LengthUnitNames() + ", got '" + name + "'");
}

}  // namespace mannequin
