#include "io/mocap/mocap_read_fields.h"

#include "core/units.h"

namespace mannequin {

const OptionRegistry<MocapReadOptions>& MocapReadOptionFields() {
  static const OptionRegistry<MocapReadOptions> fields = [] {
    OptionRegistry<MocapReadOptions> r;
    r.Text("units", "Length unit of a file that does not declare one (BVH): m|dm|cm|mm|in",
           [](MocapReadOptions& o) -> std::string& { return o.units; })
        .TextCheck(LengthUnitProblem)
        .Number("rate_hz", "",
                "Frame rate (Hz) overriding the file's; needed when a BVH's Frame Time is 0 or "
                "missing (0 = the file's)",
                [](MocapReadOptions& o) -> double& { return o.rate_hz; })
        .FlagName("--fps");
    return r;
  }();
  return fields;
}

}  // namespace mannequin
