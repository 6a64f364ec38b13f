// `mannequin fk`: control points of a DH model for every frame of a joint-angle history
// (SPEC 6.3), written as an animation data file (SPEC 4.3) with its rate in DATA.meta.
#pragma once

#include <string>
#include <vector>

#include "retarget/dh_control_points.h"
#include "workflows/workflow.h"

namespace mannequin {

struct FkRequest {
  std::string model;         // DH model YAML (SPEC 5)
  std::string angles;        // joint-angle history (SPEC 4.4)
  std::string out;           // animation data file to write; "" writes nothing
  DhControlPointOptions fk;  // axes, frames, stride, which points (its progress is set here)
};

struct FkResult {
  DhControlPointResult points;
};

// Reads and checks everything before writing anything; progress on a terminal.
FkResult RunFk(const FkRequest& request);

std::vector<WorkflowOutput> FkOutputs(const FkRequest& request);

}  // namespace mannequin
