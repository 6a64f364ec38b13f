// One plausibility rule for the size of a standing body, applied by `segment` and `landmarks`
// on every route (skeleton, landmarks file, shape): a body whose stature is far from any
// adult's was read in the wrong units or along the wrong up axis.
#pragma once

#include <string>

#include "body/mesh.h"

namespace mannequin {

struct StatureRule {
  // Outside [usual_min, usual_max] m: a warning. Adults span about 1.45-2.0 m (ANSUR II 2012,
  // 1st-99th percentiles of both sexes: 1.52-1.94 m); the margin admits tall and short adults
  // and teenagers.
  double usual_min = 1.2, usual_max = 2.3;
  // Outside [plausible_min, plausible_max] m: refused unless the user states the size
  // (--height or --scale): a toddler is ~0.8 m, the tallest recorded man 2.72 m.
  double plausible_min = 0.5, plausible_max = 3.0;

  void Check() const;  // throws mannequin::Error
};

enum class StatureVerdict { kUsual, kUnusual, kImplausible };

StatureVerdict JudgeStature(double metres, const StatureRule& rule = {});

// Extent of the mesh along scan z (its stature when it stands in scan axes); 0 when empty.
double HeightAlongZ(const Mesh& mesh);

}  // namespace mannequin
