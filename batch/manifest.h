// A batch manifest as plain data: subjects, motions, the steps to run per (subject, motion)
// job, and the gates. io/batch/manifest_file.h turns YAML into it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/quality_gate.h"

namespace mannequin {

struct BatchSubject {
  std::string name;       // unique; names the job folder
  std::string mannequin;  // a mannequin folder of <segment>.seg files, or empty when `mesh`
  std::string mesh;       // a whole-body mesh to segment first (with `landmarks`)
  std::string landmarks;  // landmarks for `segment`
  std::vector<std::string> segment_args;  // extra flags for `segment` (--group, --units, ...)
  std::string model;              // DH template to calibrate (needed for joint-angle motions)
  std::optional<double> stature;  // metres, a prior for `calibrate`
};

enum class MotionKind {
  kAngles,  // joint-angle history through the subject's (calibrated) DH model
  kMocap,   // BVH/TRC/C3D with a joint map
  kData,    // an animation data file used as it is
};

struct BatchMotion {
  std::string name;  // unique; names the job folder
  MotionKind kind = MotionKind::kData;
  std::string path;                             // the history, mocap or data file
  std::string map;                              // joint map (mocap)
  std::vector<std::string> control_point_args;  // extra flags (e.g. --gaps fill:5)
};

// Step names in the order a job runs them; a manifest lists the ones it wants.
inline const std::vector<std::string> kBatchStepOrder = {
    "segment", "calibrate", "retarget", "control-points", "align", "patches", "animate", "render"};

struct BatchManifest {
  std::string path;    // the manifest file (relative paths in it are resolved already)
  std::string output;  // folder receiving one sub-folder per job
  std::vector<BatchSubject> subjects;
  std::vector<BatchMotion> motions;
  std::vector<std::string> steps;       // subset of kBatchStepOrder, kept in that order
  QualityGate gates;                    // max_rms, max_error (m): passed to align
  std::string animate_format = "gltf";  // seg|obj|ply|gltf
  int animate_stride = 1;               // every k-th step
  std::vector<std::string> align_args;  // extra flags for align (e.g. --loss huber)
  // Extra flags for retarget (e.g. --feet free, --frames 0:300).
  std::vector<std::string> retarget_args;
};

}  // namespace mannequin
