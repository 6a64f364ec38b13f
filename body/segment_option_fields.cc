#include "body/segment_option_fields.h"

namespace mannequin {

const OptionRegistry<SegmentOptions>& SegmentCutOptionFields() {
  static const OptionRegistry<SegmentOptions> fields = [] {
    OptionRegistry<SegmentOptions> r;
    r.Bool("cap_holes", "Close holes of the input (eyes, mouth) first",
           [](SegmentOptions& o) -> bool& { return o.cap_holes; })
        .NegatedBool("keep_posture",
                     "Do not rotate the arms to horizontal (the mesh is already neutral)",
                     [](SegmentOptions& o) -> bool& { return o.neutral_posture; });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
