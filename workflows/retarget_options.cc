// The registration of RetargetOptions' user-set fields (workflows/retarget.h).
#include "workflows/retarget.h"

namespace mannequin {

const OptionRegistry<RetargetOptions>& RetargetOptionFields() {
  static const OptionRegistry<RetargetOptions> fields = [] {
    OptionRegistry<RetargetOptions> r;
    r.Choice(
        "feet",
        "What the feet do (planted: held on the floor where the motion's are planted; free: the "
        "motion's angles as they are)",
        {"planted", "free"},
        [](RetargetOptions& o, std::string_view name) {
          if (name != "planted" && name != "free") return false;
          o.plant_feet = name == "planted";
          return true;
        },
        [](RetargetOptions& o) { return std::string(o.plant_feet ? "planted" : "free"); });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
