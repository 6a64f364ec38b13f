// The motion of the animated groups through an animation data file, as the animator moves
// them: what joint patches are fitted against (body/patches.h, GroupMotion).
#pragma once

#include "body/control_points.h"
#include "body/patches.h"
#include "retarget/animator.h"

namespace mannequin {

// For every used step of `data` (options: stride and frames; the rest step, by default the first
// used step, is the mannequin's own posture), each SPEC 3 group's rigid motion from the rest
// step. Throws what RigidAnimator throws (a degenerate frame, control points beyond the data's
// columns).
GroupMotion GroupMotionOf(const ControlPointSeries& data, const AnimationOptions& options = {});

}  // namespace mannequin
