// `mannequin animate`: every node of a mannequin (and of its patches, or of a legacy control
// file's segments) moved rigidly with its group's three-point frame (SPEC 6.2), stood on the
// floor (workflows/animation_parts.h) and written in one of the layouts of
// io/mesh/animation_export.h, with node velocities (and accelerations) on request.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/frame_range.h"
#include "io/mesh/animation_export.h"
#include "workflows/workflow.h"

namespace mannequin {

struct AnimateRequest {
  std::string mannequin;  // folder of the 15 <segment>.seg files ("" with `control`)
  std::string control;    // legacy control file (SPEC 4.2), "" for none
  std::string data;       // animation data file (SPEC 4.3), 24 control points
  std::string out;        // output folder (gltf: also a .glb path)
  std::string patches;    // folder of patch .seg files, "" for none
  // The registered defaults (io/mesh/animation_export_fields.h: --format, --layout).
  AnimationFormat format = AnimationExportOptions{}.format;
  GltfLayout layout = AnimationExportOptions{}.gltf_layout;  // gltf: a node per part, or skinned
  FrameRange frames;                                         // data frames used
  std::optional<int> stride;      // every stride-th frame; unset: the control file's, or 1
  std::optional<int> rest_frame;  // frame the meshes are posed in; unset: the first used
  double fps = 0.0;               // frames per second of the data; 0: its own rate
  FloorMode floor = FloorMode::kAuto;
  bool velocities = false;     // also node velocities (point caches, sidecars)
  bool accelerations = false;  // also node accelerations (implies velocities)
};

struct AnimateResult {
  AnimationExportSummary animation;             // the animation's files
  std::optional<AnimationExportSummary> rates;  // the node velocity files, when asked for
  FloorShift floor;                             // how the motion was stood on z = 0
  double rate_hz = 0.0;                         // frames per second of the outputs
  int part_count = 0;
  int node_count = 0;
  int first_frame = 0;  // data frame of the first and last used step
  int last_frame = 0;
};

// Reads and checks the data and the parts before writing anything (a bad frame fails first).
AnimateResult RunAnimate(const AnimateRequest& request, const WorkflowLog& log = {});

// The .glb for gltf, else the output folder; the velocity caches' folder with velocities.
std::vector<WorkflowOutput> AnimateOutputs(const AnimateRequest& request);

// The command line that makes an animate .glb a Blender cloth scene (scripts/blender/).
std::string BlenderSceneCommand();

}  // namespace mannequin
