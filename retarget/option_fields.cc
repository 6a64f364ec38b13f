#include "retarget/option_fields.h"

namespace mannequin {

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

}  // namespace mannequin
