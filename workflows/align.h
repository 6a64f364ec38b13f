// `mannequin align`: fits a mannequin to one frame of a motion (SPEC 6.5, calib/alignment.h)
// and writes the aligned segment files, the report (JSON; JUnit and Markdown on request).
//
// Scaling and floor by target kind (docs/real_data.md): mocap is another person than the
// scan, so the per-axis scale factors are fitted and the feet put on the capture's floor
// (workflows/capture_floor.h). Mocap is a file read through a joint map, or an animation data
// file whose sidecar says `source: mocap` (control-points --from mocap writes it, with the
// floor as `floor_z`); a data file of DH FK (`source: dh`) or of unstated source is the
// scan's own model: s = 1, no floor. The request's options (scale, floor, loss) override; an align
// YAML
// (`config`, or align.yaml beside the mannequin) comes between the defaults and them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/alignment.h"
#include "calib/loss_and_priors.h"
#include "core/frame_range.h"
#include "core/option_registry.h"
#include "io/report/align_report.h"
#include "workflows/workflow.h"

namespace mannequin {

struct AlignRequest {
  std::string mannequin;  // folder of the 15 <segment>.seg files
  std::string targets;    // animation data file, or mocap (BVH, TRC, C3D) with `map`
  std::string map;        // joint map: a path or a shipped map's name; "" for a data file
  FrameRange frame = FrameRange::Single(0);  // the one frame to fit
  std::string out;                           // folder for the aligned <segment>.seg files
  std::string report;                        // report JSON (SPEC 7)
  std::string junit;                         // JUnit XML, one testcase per joint ("" none)
  std::string markdown;                      // Markdown table of the residuals ("" none)
  std::string config;  // alignment YAML ("" : align.yaml beside the mannequin, if present)
  QualityGate gate;    // --max-rms, --max-error (m)
  // Options given over the defaults by target kind and the YAML (calib/option_fields.h:
  // scale_segments, floor_height, loss, loss_scale; the flags of the same names).
  OptionOverrides<AlignOptions> options;
};

struct AlignResult {
  AlignmentResult fit;
  AlignOptions options;  // what the solve used
  QualityGateResult gate;
  std::vector<std::string> warnings;  // the reader's and the orientation's, as reported
};

// Reads the targets and the mannequin, solves, writes the outputs. Throws Error (exit 2) on
// bad input; a failed gate is `gate.passed == false` (exit 1).
AlignResult RunAlign(const AlignRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> AlignOutputs(const AlignRequest& request);

}  // namespace mannequin
