// The frame a file is in: the length unit of its coordinates and which of its axes is
// frontal, lateral and vertical (SPEC 2 scan axes). Meshes, landmarks files and the
// --units/--up/--front flags give it as a unit and an up and a front axis
// (io/input_frame.h: MakeInputFrame); joint maps and DH models as an `axes:` block
// (io/yaml/axes_block.h). Inside, everything is metres and scan axes.
//
// The frames, named once (every transform is target_from_source in these words):
// - scan axes (SPEC 2): +x frontal, +y lateral (right to left), +z vertical, metres. The
//   program's global frame: meshes, reports, joint targets, animate's outputs. `..._in_scan`,
//   `scan_from_...`.
// - input: a file being read (a mesh, landmarks, a joint map, a DH model's `axes:`), its own
//   unit and axes until it is turned into scan axes: InputFrame::scan_from_input below.
// - body axes: frontal, lateral, vertical of the body itself, whatever frame holds it (offset
//   priors are given in them): `body_from_...`.
// - mannequin: the frame a mannequin's segment files place its segments in (each segment's
//   world_from_file, body/segment.h), neutral. Scan axes when segment wrote it; an align
//   options file's `axes:` names another (calib: body_from_mannequin, world_from_mannequin).
// - model axes (SPEC 2, a DH model): +x lateral, +y vertical, +z frontal; scan_from_model
//   (kinematics/dh_model.h).
// - world: a motion's frame (its targets, the capture's floor), in scan axes.
// - glTF axes: (X, Y, Z)_glTF = (y, z, x)_scan (SPEC 7.1; GltfFromScan).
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
