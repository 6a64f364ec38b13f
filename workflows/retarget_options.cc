// The registration of RetargetOptions' user-set fields (workflows/retarget.h).
#include "workflows/retarget.h"

namespace mannequin {

const OptionRegistry<RetargetOptions>& RetargetOptionFields() {
  static const OptionRegistry<RetargetOptions> fields = [] {
    OptionRegistry<RetargetOptions> r;
    r.NamedChoice<bool>(
        "feet",
        "What the feet do (planted: held on the floor where the motion's are planted; free: the "
        "motion's angles as they are)",
        {{"planted", true}, {"free", false}},
        [](RetargetOptions& o) -> bool& { return o.plant_feet; });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
