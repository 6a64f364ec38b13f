// `mannequin retarget` (SPEC 6.9, 7): a motion recorded on one person drives another body in
// its own shape, through a joint-angle history (docs/retargeting.md).
//
// The whole chain (`mocap` set): read the motion's control points through the joint map;
// calibrate the motion's subject (its joint centres over an evenly spread subset of frames)
// and the target body (its scan's edge centroids) from the same DH template; ik of the motion
// on the subject (calib/inverse_kinematics.h): the history; the target's control points from
// that history through the target's own model, its root translation scaled by the ratio of the
// hip heights (retarget/retarget_root.h) and its planted feet held on the floor by re-solving
// the leg chains (retarget/retarget_feet.h, the ik with one leg's DOFs free); the mannequin
// aligned to the target's first frame without scaling (calib/alignment.h); an animated .glb.
// OUT receives source_model.yaml, target_model.yaml, motion.angles, target.dat (+ .meta),
// aligned/, animation.glb and report.json.
//
// The motion part alone (`angles` set): a history that exists, the target's calibrated model
// (`model`) and optionally the subject's (`source_model`: root scale and stances from it;
// without it the scale is 1 and the stances are the target's own), written to the data file
// `out`.
//
// Everything is read, checked and computed before anything is written.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/alignment.h"
#include "calib/inverse_kinematics.h"
#include "calib/link_lengths.h"
#include "core/frame_range.h"
#include "core/option_registry.h"
#include "kinematics/joint_angle_history.h"
#include "retarget/retarget_feet.h"
#include "retarget/retarget_root.h"
#include "workflows/workflow.h"

namespace mannequin {

struct RetargetOptions {
  // Hold planted feet on the floor (`--feet planted`); false leaves the motion's angles.
  bool plant_feet = true;
  // Frames of the motion the subject's link lengths are calibrated on, evenly spread over the
  // frames that hold all 14 joints (the lengths are shared; more frames cost time, not
  // accuracy, on a clean capture).
  int calibration_frames = 12;
  // Weight (1/m) of the left/right ties in the body's calibration: low, so that the scan's own
  // asymmetry (measured on both sides) is kept; the template's (10) is for motion subjects.
  double body_symmetry_weight = 0.1;
  StanceOptions stance;
  FootPlantOptions plant;
  // The ik of the motion on the subject (its progress is set by the workflow).
  IkOptions ik;
  // A DOF that turns no joint centre of the motion's subject by more than this (m per rad) at
  // neutral, but the target's by at least as much, is set to neutral (0) on the target: its
  // angle came from an offset point's twist alone (retarget/retarget_root.h, DofsUnseenBySource).
  double unseen_lever = 0.02;
  // Keep the target's torso rigid as its scan's segment: the spine's turn carried about
  // pelvis_torso (retarget/retarget_trunk.h).
  bool rigid_trunk = true;
  // Weight (m) of the leg re-solve's twist residuals on the two leg groups: they keep the
  // knee's swivel where the motion had it while the ankle is moved.
  double plant_twist_weight = 0.05;

  void Check() const;  // throws Error on a bad value (naming it)
};

// The RetargetOptions a user sets (core/option_registry.h; workflows/retarget_options.cc):
// feet (planted or free: plant_feet).
const OptionRegistry<RetargetOptions>& RetargetOptionFields();

struct RetargetRequest {
  // The whole chain.
  std::string mocap;      // BVH, TRC or C3D
  std::string map;        // joint map: a path or a shipped map's name
  std::string mannequin;  // the target body: folder of the 15 <segment>.seg files
  std::string model;      // DH template ("" : the shipped fixtures/dh/full_body.yaml); with
                          // `angles`: the target's calibrated model
  FrameRange frames;      // frames of the motion
  std::string out;        // OUT folder; with `angles`: the animation data file
  // The motion part alone.
  std::string angles;        // joint-angle history (SPEC 4.4) of the motion's subject
  std::string source_model;  // the subject's calibrated model ("" : none)
  RetargetOptions options;
};

struct RetargetResult {
  bool whole_chain = false;
  LinkLengthResult source_calibration;  // chain only
  LinkLengthResult target_calibration;  // chain only
  DhModel source_model, target_model;
  IkResult ik;                            // chain only
  std::vector<std::string> neutral_dofs;  // DOFs set to 0 on the target: unseen by the source
  JointAngleHistory motion;               // the source's history
  JointAngleHistory target_history;       // root scaled, feet planted
  RootScale root;
  double trunk_error_rad = 0.0;  // largest torso-frame error the rigid trunk left (rad)
  RetargetedFeet feet;
  ControlPointSeries target_points;  // 24 control points per frame, scan axes
  AlignmentResult alignment;         // chain only: the body onto target frame 0, s = 1
  int animated_frames = 0;
  std::vector<std::pair<std::string, double>> stage_seconds;  // wall time per stage
};

// Throws Error (exit 2) naming the file and field on bad input (a body that is not segmented,
// a history whose dofs differ from the model, a motion with no frame holding all 14 joints);
// nothing is written then.
RetargetResult RunRetarget(const RetargetRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> RetargetOutputs(const RetargetRequest& request);

// The shipped full-body DH template (fixtures/dh/full_body.yaml): installed beside the binary
// (share/mannequin/dh/), else in the source tree the binary was built from.
std::string DefaultRetargetTemplate();

}  // namespace mannequin
