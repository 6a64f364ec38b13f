// animate's request-level switch, registered once (core/option_registry.h): `velocities`, the
// node velocities a contact model reads. app/animate.cc binds it to --velocities, a batch
// manifest's animate block takes it as a key (workflows/batch_steps.cc).
#pragma once

#include "core/option_registry.h"
#include "workflows/animate.h"

namespace mannequin {

inline const OptionRegistry<AnimateRequest>& AnimateSwitchFields() {
  static const OptionRegistry<AnimateRequest> fields = [] {
    OptionRegistry<AnimateRequest> r;
    r.Bool("velocities",
           "Also node velocities for a contact model: positions/velocities.pc2 point caches and "
           ".vel sidecars beside seg/obj/ply steps (docs/contact.md)",
           [](AnimateRequest& q) -> bool& { return q.velocities; });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
