#include "body/body_size.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace mannequin {

void StatureRule::Check() const {
  if (!(0.0 < plausible_min && plausible_min <= usual_min && usual_min < usual_max &&
        usual_max <= plausible_max)) {
    throw Error(
        "stature rule: expected 0 < plausible_min <= usual_min < usual_max <= plausible_max");
  }
}

StatureVerdict JudgeStature(double metres, const StatureRule& rule) {
  rule.Check();
  if (!(metres >= rule.plausible_min && metres <= rule.plausible_max)) {
    return StatureVerdict::kImplausible;
  }
  if (metres < rule.usual_min || metres > rule.usual_max) return StatureVerdict::kUnusual;
  return StatureVerdict::kUsual;
}

double HeightAlongZ(const Mesh& mesh) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : mesh.nodes) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
  }
  return mesh.nodes.empty() ? 0.0 : hi - lo;
}

}  // namespace mannequin
