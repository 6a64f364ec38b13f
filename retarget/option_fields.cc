#include "retarget/option_fields.h"

#include <cmath>
#include <optional>
#include <string>

namespace mannequin {
namespace {

std::optional<std::string> WholeAtLeastOne(double n) {
  if (n != std::floor(n) || n < 1) return "expected a whole number >= 1";
  return std::nullopt;
}
std::optional<std::string> Positive(double x) {
  if (!(std::isfinite(x) && x > 0)) return "expected a number > 0";
  return std::nullopt;
}

// "Use every K-th frame": the animator's stride and fk's, one registration.
template <typename Options>
void RegisterStride(OptionRegistry<Options>& r) {
  r.Integer(
      "stride", "Use every K-th frame", [](Options& o) -> int& { return o.stride; },
      WholeAtLeastOne);
}

}  // namespace

// The values' checks are the structs' Check()s, run by the workflows.
const OptionRegistry<ContactTorqueOptions>& ContactTorqueOptionFields() {
  static const OptionRegistry<ContactTorqueOptions> fields = [] {
    OptionRegistry<ContactTorqueOptions> r;
    r.Number("fps", "", "Frames per second of the motion",
             [](ContactTorqueOptions& o) -> double& { return o.fps; });
    return r;
  }();
  return fields;
}

const OptionRegistry<ClearanceOptions>& ClearanceOptionFields() {
  static const OptionRegistry<ClearanceOptions> fields = [] {
    OptionRegistry<ClearanceOptions> r;
    r.Length("contact_distance",
             "Skin within this of the garment is in contact; the penalty's margin",
             [](ClearanceOptions& o) -> double& { return o.contact_distance; })
        .Number("stiffness", "", "Penalty stiffness k, N/m",
                [](ClearanceOptions& o) -> double& { return o.stiffness; });
    return r;
  }();
  return fields;
}

// The checks are the structs' Check()s' (the workflows run those too), said per value.
const OptionRegistry<AnimationOptions>& AnimationOptionFields() {
  static const OptionRegistry<AnimationOptions> fields = [] {
    OptionRegistry<AnimationOptions> r;
    RegisterStride(r);
    return r;
  }();
  return fields;
}

const OptionRegistry<NodeRateOptions>& NodeRateOptionFields() {
  static const OptionRegistry<NodeRateOptions> fields = [] {
    OptionRegistry<NodeRateOptions> r;
    r.Number(
         "fps", "", "Frames per second of the data",
         [](NodeRateOptions& o) -> double& { return o.fps; }, Positive)
        .Bool("accelerations",
              "With --velocities: node accelerations too (accelerations.pc2, sidecar columns)",
              [](NodeRateOptions& o) -> bool& { return o.accelerations; });
    return r;
  }();
  return fields;
}

const OptionRegistry<DhControlPointOptions>& DhControlPointOptionFields() {
  static const OptionRegistry<DhControlPointOptions> fields = [] {
    OptionRegistry<DhControlPointOptions> r;
    r.NamedChoice<bool>("axes",
                        "Axes of the control points (scan: SPEC 2; model: the DH model's own axes)",
                        {{"scan", true}, {"model", false}},
                        [](DhControlPointOptions& o) -> bool& { return o.scan_axes; });
    RegisterStride(r);
    return r;
  }();
  return fields;
}

}  // namespace mannequin
