#include "body/synth_option_fields.h"

#include <cmath>
#include <optional>
#include <string>

namespace mannequin {

const OptionRegistry<SynthOptions>& SynthOptionFields() {
  static const OptionRegistry<SynthOptions> fields = [] {
    OptionRegistry<SynthOptions> r;
    r.Integer(
         "loop_nodes", "Nodes on every limb, neck and hip edge loop (multiple of 8)",
         [](SynthOptions& o) -> int& { return o.loop_nodes; },
         [](double n) -> std::optional<std::string> {
           if (n != std::floor(n) || n < 8 || n > 4096 || std::fmod(n, 8.0) != 0)
             return "expected a multiple of 8 from 8 to 4096";
           return std::nullopt;
         })
        .Length(
            "ring_spacing", "Target distance between cross-section rings along tubes",
            [](SynthOptions& o) -> double& { return o.ring_spacing; },
            [](double m) -> std::optional<std::string> {
              if (!(m >= 0.002 && m <= 0.2)) return "expected a length from 2 mm to 0.2 m";
              return std::nullopt;
            })
        .Integer(
            "annulus_rings", "Quad rings between a hole's edge loop and the surrounding grid",
            [](SynthOptions& o) -> int& { return o.annulus_rings; },
            [](double n) -> std::optional<std::string> {
              if (n != std::floor(n) || n < 1 || n > 64) return "expected a whole number 1 to 64";
              return std::nullopt;
            });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
