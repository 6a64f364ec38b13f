// The capture's floor height in scan axes (+z up), for `align`'s foot contact: what the file
// type says the floor is.
//  - C3D and TRC: laboratory coordinates with the floor at height 0 (force plates and the
//    calibration wand define the origin on the floor), so the floor is the source origin's
//    height after the map's axes: 0 for a rotation about the origin.
//  - BVH: a skeleton whose root height is arbitrary; the floor is the lowest joint (end sites
//    included) over the whole motion, the toes or heels of a stance foot.
#pragma once

#include <Eigen/Core>

#include "retarget/mocap_recording.h"

namespace mannequin {

// `scan_from_source` maps file coordinates (file units) to scan axes in metres (the joint
// map's axes times its metres per unit). Throws Error when a BVH holds no present joint.
double CaptureFloorHeight(const MocapRecording& recording, const Eigen::Matrix3d& scan_from_source);

}  // namespace mannequin
