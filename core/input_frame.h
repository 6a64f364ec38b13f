// The frame a file is in: the length unit of its coordinates and which of its axes is
// frontal, lateral and vertical (SPEC 2 scan axes). Meshes, landmarks files and the
// --units/--up/--front flags give it as a unit and an up and a front axis
// (io/input_frame.h: MakeInputFrame); joint maps and DH models as an `axes:` block
// (io/yaml/axes_block.h). Inside, everything is metres and scan axes.
#pragma once

#include <Eigen/Core>

namespace mannequin {

// p_in_scan = metres_per_unit * scan_from_input * p_in_input.
struct InputFrame {
  double metres_per_unit = 1.0;  // metres per unit of the file's coordinates
  // A rotation (a signed permutation for files): row k is scan axis k (frontal, lateral
  // towards the left, vertical) in the file's axes.
  Eigen::Matrix3d scan_from_input = Eigen::Matrix3d::Identity();

  Eigen::Vector3d ToScan(const Eigen::Vector3d& p_in_input) const {
    return metres_per_unit * (scan_from_input * p_in_input);
  }
};

}  // namespace mannequin
