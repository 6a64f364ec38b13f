// The fields of a command that reads a body mesh (landmarks, segment), registered once
// (core/option_registry.h) for any request that holds them under these names: group, part,
// frame (FrameFlags: units, up, front as given; workflows/input_frame_choice.h parses
// them), height, scale. A command appends its own defaults to the help (the flag's `more`).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/option_registry.h"
#include "core/units.h"
#include "io/axis_name.h"
#include "workflows/input_frame_choice.h"

namespace mannequin {

template <typename Request>
void RegisterMeshInputFields(OptionRegistry<Request>& r) {
  // --up/--front: one of x, y, z, -x, -y, -z (io/axis_name.h).
  const auto axis = [](std::string_view text) { return SignedAxisProblem(text); };
  r.Text("group", "OBJ: read only this g/o group (MakeHuman: body)",
         [](Request& q) -> std::string& { return q.group; })
      .Text("part", "glTF, FBX, Collada: read only the mesh nodes of this name",
            [](Request& q) -> std::string& { return q.part; })
      .Text("units", "Units of the mesh: m, dm, cm, mm, in, ft",
            [](Request& q) -> std::string& { return q.frame.units; })
      .TextCheck(LengthUnitProblem)
      .Text("up", "Mesh axis pointing up: x, y, z, -x, -y, -z",
            [](Request& q) -> std::string& { return q.frame.up; })
      .TextCheck(axis)
      .Text("front", "Mesh axis the subject faces",
            [](Request& q) -> std::string& { return q.frame.front; })
      .TextCheck(axis)
      .OptionalLength("height", "The body's stature, e.g. 1.75 or 175cm",
                      [](Request& q) -> std::optional<double>& { return q.height; })
      .OptionalNumber(
          "scale", "", "Factor on the mesh's coordinates after --units",
          [](Request& q) -> std::optional<double>& { return q.scale; },
          [](double factor) -> std::optional<std::string> {
            if (!(factor > 0.0)) return "expected a factor > 0";
            return std::nullopt;
          });
}

// A request's registry of the mesh input fields alone (landmarks, segment), built once.
template <typename Request>
const OptionRegistry<Request>& MeshInputFields() {
  static const OptionRegistry<Request> fields = [] {
    OptionRegistry<Request> r;
    RegisterMeshInputFields(r);
    return r;
  }();
  return fields;
}

}  // namespace mannequin
