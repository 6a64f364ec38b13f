// `mannequin patches`: sphere and ellipsoid patches over the joint gaps of a mannequin (SPEC
// 6.6, body/patches.h), one legacy segment file per patch; with a motion (an animation data
// file), sized to stay under the skin in every used frame of it (the motion `animate
// --patches` then plays), not only in the mannequin's own posture.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "body/patches.h"
#include "core/frame_range.h"
#include "io/report/patches_report.h"
#include "workflows/workflow.h"

namespace mannequin {

struct PatchesRequest {
  std::string mannequin;  // folder of the 15 <segment>.seg files
  std::string out;        // folder for the patch_<joint>[_<group>].seg files
  std::string report;     // the patch sizes as JSON ("" none)
  std::string data;       // animation data file to fit through ("" the mannequin's posture)
  // With `data` only (each is refused without it): the frames used (unset: all), every
  // stride-th of them, and the frame the mannequin is posed in (unset: the first used).
  std::optional<FrameRange> frames;
  int stride = 1;
  std::optional<int> rest_frame;
  PatchOptions patches;
};

// What was fitted and written, as the report and the CLI's table say it.
using PatchesResult = PatchesReportInput;

// Reads the mannequin (and the motion), fits the patches, writes one file per patch and the
// report. Throws Error (exit 2) on bad input, a frame option without `data` included.
PatchesResult RunPatches(const PatchesRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> PatchesOutputs(const PatchesRequest& request);

}  // namespace mannequin
