// The project's one table of units a user or a file may name: lengths (--units, a unit suffix
// on the command line, `units:` of landmarks files and joint maps, C3D POINT:UNITS, TRC
// headers, the units an FBX/Collada scene declares) and angles. Inside, lengths are metres
// and angles radians (CONTRIBUTING.md); the degree factor itself is core/angle_units.h.
//
// Two decisions, the same for every reader:
// - Case and surrounding white space are ignored: "mm", "MM", " Mm " are the millimetre.
//   Mocap writers differ (C3D files say "mm" or "MM"), and no two units differ by case only.
// - `in` is the inch (0.0254 m exactly, 1959), never a word; `ft` the foot (12 in).
#pragma once

#include <array>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "core/angle_units.h"

namespace mannequin {

struct LengthUnit {
  std::string_view name;  // lower case, as printed
  double metres;          // metres per unit
};

inline constexpr std::array<LengthUnit, 6> kLengthUnits = {{{"m", 1.0},
                                                            {"dm", 0.1},
                                                            {"cm", 0.01},
                                                            {"mm", 0.001},
                                                            {"in", 0.0254},    // exact (1959)
                                                            {"ft", 0.3048}}};  // 12 in

struct AngleUnit {
  std::string_view name;  // lower case, as printed
  double radians;         // radians per unit
};

inline constexpr std::array<AngleUnit, 2> kAngleUnits = {
    {{"rad", 1.0}, {"deg", kRadiansPerDegree}}};

// `name` as the table spells it: lower case, surrounding white space removed.
inline std::string UnitKey(std::string_view name) {
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front())))
    name.remove_prefix(1);
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back())))
    name.remove_suffix(1);
  std::string key(name);
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return key;
}

// The table's entry for `name` (any case, white space around ignored); nullptr if none.
inline const LengthUnit* FindLengthUnit(std::string_view name) {
  const std::string key = UnitKey(name);
  for (const LengthUnit& u : kLengthUnits) {
    if (u.name == key) return &u;
  }
  return nullptr;
}

// Metres per unit of `name` (any case); nullopt for a name not in the table.
inline std::optional<double> MetresPerLengthUnit(std::string_view name) {
  if (const LengthUnit* u = FindLengthUnit(name)) return u->metres;
  return std::nullopt;
}

// Radians per unit of `name` ("rad", "deg", any case); nullopt for a name not in the table.
inline std::optional<double> RadiansPerAngleUnit(std::string_view name) {
  const std::string key = UnitKey(name);
  for (const AngleUnit& u : kAngleUnits) {
    if (u.name == key) return u.radians;
  }
  return std::nullopt;
}

// The printer: the name of the unit of `metres_per_unit` (within a relative 1e-6, as files
// store the factor as a float), "" when the table has none.
inline std::string_view LengthUnitName(double metres_per_unit) {
  for (const LengthUnit& u : kLengthUnits) {
    if (std::abs(metres_per_unit / u.metres - 1.0) < 1e-6) return u.name;
  }
  return "";
}

// "m, dm, cm, mm, in, ft", for messages that list what is accepted.
inline std::string LengthUnitNames() {
  std::string out;
  for (const LengthUnit& u : kLengthUnits) out += (out.empty() ? "" : ", ") + std::string(u.name);
  return out;
}

// What is wrong with `name` as a length unit ("expected one of m, dm, cm, mm, in, ft, got
// 'inch'"), or nullopt for a unit of the table: the check of --units and every `units:` key.
inline std::optional<std::string> LengthUnitProblem(std::string_view name) {
  if (FindLengthUnit(name) != nullptr) return std::nullopt;
  return "expected one of " + LengthUnitNames() + ", got '" + std::string(name) + "'";
}

}  // namespace mannequin
