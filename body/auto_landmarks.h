// Joint landmarks estimated from the geometry of a standing body in a T- or A-pose, for meshes
// that come without a skeleton (scans, SMPL, bare OBJ/PLY).
//
// Input: a closed whole-body mesh in scan axes (x front, y left, z up) and metres. The method
// slices the mesh with planes (body/plane_cut.h) and follows the limbs' cross-sections:
//  - legs: horizontal sections from the shank upwards, each leg tracked by continuity, until
//    the two legs merge at the crotch;
//  - ankle: the narrowest section of the leg in the lower shank; knee: midway between the
//    leg's waist below the knee and the popliteal hollow behind it (else the leg section at its
//    anthropometric fraction between hip and ankle); hip: above the crotch, at the thigh's
//    section centroid;
//  - arms: sections perpendicular to the arm, from the fingertip towards the body, along the
//    track of section centroids, until the arm's section merges with the torso (the armpit);
//    wrist: the narrowest section of the distal forearm; shoulder: just lateral of the
//    armpit station; elbow: the arm's waist, the narrowest section after the forearm muscles'
//    belly (else its anthropometric fraction between shoulder and wrist);
//  - neck: the narrowest section of the neck; pelvis_torso: the torso section at its
//    anthropometric height between hips and shoulders.
// Anthropometric fractions: segment lengths as fractions of stature H from Drillis & Contini
// (1966), as tabulated in D. A. Winter, "Biomechanics and Motor Control of Human Movement"
// (4th ed. 2009), fig. 4.1: upper arm 0.186 H, forearm 0.146 H, hand 0.108 H, thigh 0.245 H,
// leg 0.246 H, ankle height 0.039 H, shoulder (acromion) height 0.818 H, hip (greater
// trochanter) height 0.530 H, chin 0.870 H.
//
// The estimate is a starting point a person checks (`mannequin landmarks --png`); a mesh that
// is no standing T/A-pose body surface is refused with an Error saying what was not found.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "body/mesh.h"
#include "body/segmentation.h"

namespace mannequin {

struct AutoLandmarkOptions {
  double step_fraction = 0.004;  // slice spacing as a fraction of stature (0.001-0.02)

  void Check() const;  // throws mannequin::Error
};

struct AutoLandmarks {
  JointLandmarks landmarks;  // 14 centres and head_top, scan axes, metres
  double stature = 0.0;      // m, floor to head top
  Eigen::Vector3d crotch = Eigen::Vector3d::Zero();
  std::array<double, 2> arm_elevation_deg{};  // right, left: arm below horizontal (T ~0, A ~45)
  std::string posture;                        // "T-pose" or "A-pose"
  std::vector<std::string> notes;             // what was found, one line each
};

// Throws mannequin::Error when the mesh is not a standing body in a T- or A-pose (no two legs,
// no arms apart from the torso, implausible height or proportions).
AutoLandmarks EstimateLandmarks(const Mesh& mesh, const AutoLandmarkOptions& options = {});

}  // namespace mannequin
