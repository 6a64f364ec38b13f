// render's request-level switch, registered once (core/option_registry.h): `sheet`, a contact
// sheet of N evenly spaced frames instead of one view. app/render.cc binds it to --sheet; the
// batch planner passes render's --sheet itself (the manifest's render.sheet, default 6:
// batch/plan.cc). Its --video's switches are the animator's stride and the data's fps
// (retarget/option_fields.h), its frames workflows/frame_fields.h's.
#pragma once

#include <optional>
#include <string>

#include "core/option_registry.h"
#include "workflows/render.h"

namespace mannequin {

inline const OptionRegistry<RenderRequest>& RenderSwitchFields() {
  static const OptionRegistry<RenderRequest> fields = [] {
    OptionRegistry<RenderRequest> r;
    r.Integer(
        "sheet", "Contact sheet of N evenly spaced frames",
        [](RenderRequest& q) -> int& { return q.sheet; },
        [](double n) -> std::optional<std::string> {
          if (n < 0) return "must be 1 or more";  // the workflow's message (0: one view)
          return std::nullopt;
        });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
