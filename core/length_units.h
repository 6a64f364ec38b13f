// The project's one table of length units a user may name (--units, `units:` of landmarks files
// and joint maps, C3D POINT:UNITS): name -> metres per unit. Lengths inside are metres.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace mannequin {

struct LengthUnit {
  std::string_view name;
  double metres;  // metres per unit
};

inline constexpr std::array<LengthUnit, 6> kLengthUnits = {{{"m", 1.0},
                                                            {"dm", 0.1},
                                                            {"cm", 0.01},
                                                            {"mm", 0.001},
                                                            {"in", 0.0254},    // exact (1959)
                                                            {"ft", 0.3048}}};  // 12 in

// Metres per unit of `name` (exact spelling, lower case); nullopt for a name not in the table.
inline std::optional<double> MetresPerLengthUnit(std::string_view name) {
  for (const LengthUnit& u : kLengthUnits) {
    if (u.name == name) return u.metres;
  }
  return std::nullopt;
}

// "m, dm, cm, mm, in, ft", for messages that list what is accepted.
inline std::string LengthUnitNames() {
  std::string out;
  for (const LengthUnit& u : kLengthUnits) out += (out.empty() ? "" : ", ") + std::string(u.name);
  return out;
}

}  // namespace mannequin
