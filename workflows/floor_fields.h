// The floor a motion's outputs stand on (`--floor auto|keep`: workflows/animation_parts.h
// chooses the shift), registered once (core/option_registry.h) for any request that holds a
// FloorMode `floor`: animate, render and clearance bind their --floor from it, each appending
// what it means there.
#pragma once

#include <string>
#include <string_view>

#include "core/option_registry.h"
#include "io/mesh/animation_export.h"

namespace mannequin {

template <typename Request>
void RegisterFloorField(OptionRegistry<Request>& r) {
  r.template NamedChoice<FloorMode>(
      "floor",
      "Where the motion stands (auto: on the ground, z = 0 and glTF y = 0, at the capture's "
      "floor from the data's sidecar, else at the lowest sole over the motion; keep: at the "
      "data's heights)",
      {{"auto", FloorMode::kAuto}, {"keep", FloorMode::kKeep}},
      [](Request& q) -> FloorMode& { return q.floor; });
}

// A request's registry of the floor field alone, built once.
template <typename Request>
const OptionRegistry<Request>& FloorFields() {
  static const OptionRegistry<Request> fields = [] {
    OptionRegistry<Request> r;
    RegisterFloorField(r);
    return r;
  }();
  return fields;
}

}  // namespace mannequin
