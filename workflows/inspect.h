// `mannequin inspect`: what a mocap file (BVH, TRC, C3D) holds (format, frames, rate, units,
// labels, missing frames per label), the frames whose positions are shown, and what a joint
// map takes from it. The texts are io/report/inspect_report.h's and io/mocap/map_table.h's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/frame_range.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/mocap_file.h"
#include "workflows/workflow.h"

namespace mannequin {

struct InspectRequest {
  std::string file;                      // BVH, TRC or C3D file
  std::optional<FrameRange> frames;      // frames whose positions are shown; unset: none
  const char* frames_flag = "--frames";  // the flag that chose them, for a message
  MocapReadOptions read;                 // --units, --fps
  std::string map;                       // joint map to show against the file ("" : none)
};

struct InspectResult {
  MocapRecording recording;
  std::optional<MocapJointMap> map;   // when asked for
  std::vector<int> frames;            // the frames shown (file frames, from 0)
  std::vector<std::string> warnings;  // the reader's (also sent to the log)
};

InspectResult RunInspect(const InspectRequest& request, const WorkflowLog& log = {});

}  // namespace mannequin
