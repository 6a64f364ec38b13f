// `mannequin render`: PNG previews of a mannequin (front and side views) at one frame of a
// motion, a contact sheet of N evenly spaced frames, a video of every stride-th frame at the
// data's rate, and bar or line charts of an alignment report's residuals and of the torques of
// `mannequin torques`. The motion stands on the same floor as animate's outputs of it.
#pragma once

#include <string>
#include <vector>

#include "core/frame_range.h"
#include "io/mesh/animation_export.h"
#include "io/render/mannequin_render.h"
#include "retarget/animator.h"
#include "workflows/workflow.h"

namespace mannequin {

struct RenderRequest {
  std::string mannequin;  // folder of the 15 <segment>.seg files ("" : charts only)
  std::string data;       // animation data file posing it ("" : the mannequin as it is)
  std::string patches;    // folder of patch .seg files, "" for none
  std::string targets;    // data file of alignment targets drawn as crosses, "" for none
  std::string residuals;  // alignment report JSON: a residual bar chart, "" for none
  std::string torques;    // torques JSON: a line chart of the torques, "" for none
  std::string out;        // PNG: the view, the sheet or (alone) a chart
  std::string video;      // .mp4, .webm or .avi, "" for none
  FrameRange frames;      // the PNG's frame is the first; the sheet and video use them all
  int sheet = 0;          // a contact sheet of N frames instead of one view (0: one view)
  int stride = AnimationOptions{}.stride;  // video: every stride-th frame
  int rest_frame = 0;                      // data frame the mannequin's meshes are posed in
  double fps = 0.0;                        // frames per second of the data; 0: its own rate
  FloorMode floor = FloorMode::kAuto;
  RenderOptions render;  // image size and look
};

struct RenderResult {
  // Each file written with what it shows, e.g. "walk.png (frames 0, 40, 80)".
  std::vector<std::string> written;
};

// Checks the request, then writes the charts, the PNG and the video (progress on a terminal).
RenderResult RunRender(const RenderRequest& request, const WorkflowLog& log = {});

// The files a request writes: charts beside --out (<out>_residuals.png, <out>_torques.png)
// when a mannequin is drawn too, else at --out.
std::vector<WorkflowOutput> RenderOutputs(const RenderRequest& request);

}  // namespace mannequin
