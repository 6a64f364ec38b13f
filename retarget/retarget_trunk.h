// The target's torso kept as the body's rigid segment (SPEC 6.5: one piece turning about
// pelvis_torso). A DH model bends its spine link by link; a scan cannot, and a spine posture
// that the motion's joints did not pin (a bend about an axis through the subject's neck and
// shoulders) would throw the target's neck and shoulders off its torso. So on the target
// every spine DOF between the pelvis frame and the frame that carries the neck and the
// shoulders is held at 0, except three that turn about the pelvis_torso joint, which are
// solved (Gauss-Newton, from the previous frame) so that the target's torso frame turns
// from its neutral posture as the source's did:
//   F_target(t) = F_source(t) F_source(neutral)^T F_target(neutral),
// F the frame of the joint centres: e1 pelvis_torso -> neck, e2 right -> left shoulder made
// normal to e1, e3 = e1 x e2. F is seen by the joints alone, whatever the source's spine. The
// hip links (each hip's own pelvis DOF) keep the motion's angles: holding them moves the hips
// and with them the feet (measured: planted-foot penetration 4 -> 32 mm on CMU).
#pragma once

#include <array>
#include <vector>

#include "kinematics/dh_model.h"
#include "kinematics/joint_angle_history.h"

namespace mannequin {

struct RigidTrunk {
  std::vector<int> held;            // DOFs held at 0 (the spine but the pivots)
  std::array<int, 3> pivot_dofs{};  // the three spine DOFs turning about pelvis_torso
  // Per arm (right, left) the three DOFs turning about the shoulder joint centre: re-solved so
  // that the upper arm keeps its world orientation when the torso's frame changes (the arms' angles
  // are relative to the spine's last frame, which the source's joints may not have pinned).
  std::array<std::array<int, 3>, 2> shoulder_dofs{};
  bool found = false;  // false: the model has no such trunk (nothing is changed)
};

// The trunk of `model` (found from its structure: the common ancestor of the hips, that of
// the neck and shoulders, and which DOFs' axes pass through pelvis_torso at neutral).
RigidTrunk FindRigidTrunk(const DhModel& model);

// Makes the target's trunk rigid in `history` (rows of both models' DOFs): `source` and
// `source_history` give the torso's turn per frame (source_history may be `history` itself
// before the call). Returns the largest remaining torso-frame error (radians) over the frames.
double MakeTrunkRigid(const DhModel& source, const JointAngleHistory& source_history,
                      const DhModel& target, const RigidTrunk& trunk, JointAngleHistory& history);

}  // namespace mannequin
