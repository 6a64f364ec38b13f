#include "batch/demo.h"

#include <filesystem>

namespace mannequin {

BatchManifest DemoManifest(const std::string& fixtures, const std::string& output) {
  namespace fs = std::filesystem;
  const fs::path root(fixtures);
  BatchManifest m;
  m.path = "(built-in demo)";
  m.output = output;
  m.steps = {"calibrate", "control-points", "align", "patches", "animate", "render"};
  BatchSubject subject;
  subject.name = "fixture";
  subject.mannequin = (root / "mannequin").string();
  subject.model = (root / "dh" / "full_body.yaml").string();
  subject.stature = 1.75;
  m.subjects.push_back(subject);
  BatchMotion walk;
  walk.name = "walk";
  walk.kind = MotionKind::kAngles;
  walk.path = (root / "dh" / "walking.angles").string();
  m.motions.push_back(walk);
  // The fixture is exact, so a centimetre is a generous gate that still catches a broken fit.
  m.gates.max_rms = 0.01;
  m.animate_format = "gltf";
  return m;
}

}  // namespace mannequin
