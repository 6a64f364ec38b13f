// `mannequin control-points`: an animation data file (SPEC 4.3: 24 control points per frame,
// metres, scan axes, its rate and source in DATA.meta) from mocap (BVH, TRC, C3D through a
// joint map; gaps filled, dropped or refused; the capture's floor in the sidecar, which align
// then stands the feet on) or from a DH model and a joint-angle history (fk's path).
#pragma once

#include <string>
#include <vector>

#include "core/frame_range.h"
#include "io/mocap/mocap_file.h"
#include "retarget/mocap_control_points.h"
#include "workflows/workflow.h"

namespace mannequin {

enum class ControlPointSource { kMocap, kDh };

struct ControlPointsRequest {
  ControlPointSource from = ControlPointSource::kMocap;
  std::string mocap;      // mocap: BVH, TRC or C3D file
  std::string map;        // mocap: joint map, a path or a shipped map's name (or auto)
  GapPolicy gaps;         // mocap: missing points
  MocapReadOptions read;  // mocap: --units, --fps
  std::string model;      // dh: DH model YAML
  std::string angles;     // dh: joint-angle history
  FrameRange frames;      // frames of the file or history used
  int stride = 1;         // every stride-th frame of the range
  std::string out;        // animation data file to write
};

struct ControlPointsResult {
  ControlPointSeries series;       // what was written
  std::vector<int> source_frames;  // the file's (history's) frame of every step
  std::string input;               // the file the frames are of
  // mocap: what the auto map chose (with --map auto), the vertical and heading found, the gaps.
  std::string map_table, orientation_text, gap_text;
  std::vector<std::string> orientation_warnings;  // what finding them noticed, each as found
};

// Reads and checks everything before writing; the reader's warnings go to the log as read.
ControlPointsResult RunControlPoints(const ControlPointsRequest& request,
                                     const WorkflowLog& log = {});

std::vector<WorkflowOutput> ControlPointsOutputs(const ControlPointsRequest& request);

}  // namespace mannequin
