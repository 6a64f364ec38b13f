// A batch manifest as plain data: subjects, motions, the steps to run per (subject, motion)
// job, and the gates. io/batch/manifest_file.h turns YAML into it.
#pragma once

#include <map>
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
  // Flags for `segment`: its `segment:` block's keys as their registered flags
  // (io/batch/step_option_keys.h), then `segment_args` as given.
  std::vector<std::string> segment_flags;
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
  std::string path;  // the history, mocap or data file
  std::string map;   // joint map (mocap)
  // Flags for control-points (or fk): a mocap motion's `control_points:` block's keys as their
  // registered flags, then `args` as given (e.g. --gaps fill:5).
  std::vector<std::string> control_point_args;
};

// Step names in the order a job runs them; a manifest lists the ones it wants.
inline const std::vector<std::string> kBatchStepOrder = {
    "segment", "calibrate", "retarget", "control-points", "align", "patches", "animate", "render"};

// Steps whose options a manifest gives in a top-level block of that name (a subject's mesh
// has its own `segment` block).
inline const std::vector<std::string> kBatchStepBlocks = {"calibrate", "retarget", "align",
                                                          "patches",   "animate",  "render"};

struct BatchManifest {
  std::string path;    // the manifest file (relative paths in it are resolved already)
  std::string output;  // folder receiving one sub-folder per job
  std::vector<BatchSubject> subjects;
  std::vector<BatchMotion> motions;
  std::vector<std::string> steps;       // subset of kBatchStepOrder, kept in that order
  QualityGate gates;                    // max_rms, max_error (m): passed to align
  std::string animate_format = "gltf";  // seg|obj|ply|gltf
  int animate_stride = 1;               // every k-th step
  int render_sheet = 6;                 // render's contact sheet of N frames
  // Flags per step name (kBatchStepBlocks' names): its block's keys as
  // their registered flags (io/batch/step_option_keys.h), then the block's `args` as given.
  std::map<std::string, std::vector<std::string>> step_flags;

  // An options file per step name (align's file-only keys: target_sigma, weights, ...) as YAML
  // text, which the planner hands to the step (`--config`, written into the job's folder).
  std::map<std::string, std::string> step_files;

  // step_flags' entry for `step` (empty when the manifest has none).
  const std::vector<std::string>& FlagsOf(const std::string& step) const {
    static const std::vector<std::string> none;
    const auto it = step_flags.find(step);
    return it == step_flags.end() ? none : it->second;
  }
};

}  // namespace mannequin
