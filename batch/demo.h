// The built-in demo: the whole pipeline on the project's fixtures as one batch job
// (calibrate the full-body DH model to the fixture mannequin, fk the walking history, align,
// patches, animate to .glb, contact sheet), so the demo and `mannequin batch` share one path.
#pragma once

#include <string>

#include "batch/manifest.h"

namespace mannequin {

// `fixtures` is the fixtures folder; the job writes under `output`/fixture/walk/.
BatchManifest DemoManifest(const std::string& fixtures, const std::string& output);

}  // namespace mannequin
