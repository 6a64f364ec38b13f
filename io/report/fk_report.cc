#include "io/report/fk_report.h"

#include <nlohmann/json.hpp>

namespace mannequin {

std::string FkJson(const DhControlPointResult& result, bool scan_axes) {
  // ordered_json keeps the control points in SPEC 3 order rather than sorting them.
  using Json = nlohmann::ordered_json;
  Json steps = Json::array();
  for (int s = 0; s < result.series.StepCount(); ++s) {
    Json points = Json::object();
    for (int p = 0; p < result.series.point_count; ++p) {
      const Eigen::Vector3d& v = result.series.At(s, p + 1);
      points[result.names[p]] = Json::array({v.x(), v.y(), v.z()});
    }
    steps.push_back(Json{{"frame", result.steps[s]}, {"control_points", std::move(points)}});
  }
  Json out{{"units", "m"}, {"axes", scan_axes ? "scan" : "model"}};
  if (result.series.rate_hz > 0) out["rate_hz"] = result.series.rate_hz;
  out["steps"] = std::move(steps);
  return out.dump(2) + "\n";
}

}  // namespace mannequin
