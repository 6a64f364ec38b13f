// `mannequin synth`: the built-in synthetic mannequin (body/synth_mannequin.h) as the 15
// `<segment>.seg` files, the `joints.yaml` sidecar (true joint centres, edge centroids, spine
// base) and `control_points.dat` (the 24 neutral control points, one data-file line).
#pragma once

#include <string>
#include <vector>

#include "body/synth_mannequin.h"
#include "workflows/workflow.h"

namespace mannequin {

struct SynthRequest {
  std::string out;     // folder (created if missing)
  SynthOptions synth;  // loop nodes, ring spacing, annulus rings
};

struct SynthResult {
  int node_count = 0;  // over the 15 segments
  int polygon_count = 0;
};

SynthResult RunSynth(const SynthRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> SynthOutputs(const SynthRequest& request);

}  // namespace mannequin
