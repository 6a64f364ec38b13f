// `mannequin clearance`: where a simulated garment lies against the moving mannequin and how
// hard it presses (docs/cloth.md). The garment is a point cache (PC2: sample i is data frame
// start_frame + i * sample_rate) and its mesh (OBJ, the cache's vertex order); the body is the
// mannequin (and patches) moved by the animation data as `animate` moves it, on the same floor.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/mesh/animation_export.h"
#include "retarget/garment_clearance.h"
#include "workflows/workflow.h"

namespace mannequin {

// The frame a garment cache is in: the scan axes of the animated outputs (positions.pc2), a
// glTF viewer's (+Y up, the glb's) or Blender's world (+Z up, after its glTF import).
enum class GarmentAxes { kScan, kGltf, kBlender };
inline constexpr GarmentAxes kGarmentAxes[] = {GarmentAxes::kScan, GarmentAxes::kGltf,
                                               GarmentAxes::kBlender};
// "scan", "gltf", "blender": the names clearance --axes takes (workflows/run_switch_fields.h).
std::string_view GarmentAxesName(GarmentAxes axes);
// scan_from_garment for those axes (a rotation).
Eigen::Matrix3d ScanFromGarment(GarmentAxes axes);

struct ClearanceRequest {
  std::string mannequin;                  // directory of the 15 segment files
  std::string patches;                    // directory of patch .seg files ("" none)
  std::string data;                       // animation data file the garment was simulated against
  std::string garment;                    // PC2 cache of the garment's vertices
  std::string garment_mesh;               // OBJ of the garment (vertex count = the cache's points)
  std::string out;                        // clearance JSON to write
  std::string forces;                     // penalty forces file to write ("" none)
  GarmentAxes axes = GarmentAxes::kScan;  // the cache's frame
  FloorMode floor = FloorMode::kAuto;     // as `animate --floor` made the garment's body
  int rest_frame = 0;                     // data frame the mannequin is posed in
  ClearanceOptions clearance;             // contact distance, stiffness
};

struct ClearanceResult {
  std::vector<FrameClearance> frames;
  int garment_vertices = 0;
  FloorShift floor;
  int forces_written = 0;  // nodal force lines
};

ClearanceResult RunClearance(const ClearanceRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> ClearanceOutputs(const ClearanceRequest& request);

}  // namespace mannequin
