// The built-in synthetic fixture mannequin: 15 segment meshes (SPEC 3) in the neutral posture,
// built from simple closed shapes (elliptic and superelliptic tubes, rounded boxes, an
// ellipsoid head) with the proportions agreed in the team's proportions sheet (stature 1.75 m).
//
// Every joint edge lies exactly in the plane SPEC 3 gives it, and the two segments of a joint
// share the same loop nodes (identical coordinates). Each segment is closed except at its
// joint edges, with outward polygon orientation. Coordinates are rounded to 1e-8 m when they
// are made, so the meshes in memory equal what the legacy segment file (%16.8f) holds.
//
// Hip edges: on the vertical thigh tube the tilted plane (normal (0, -+1, -1) through the hip
// centre) and the transverse plane meet along a line parallel to x, so the loop splits at the
// thigh's front and back points at the hip centre's lateral coordinate: the medial half (towards
// the crotch) lies in the tilted plane, the lateral half in the transverse plane z = 0.890.
// Its centroid sits nearer the median plane and slightly below the true hip centre.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "body/mannequin_joints.h"
#include "body/mesh.h"
#include "body/segment.h"

namespace mannequin {

struct SynthOptions {
  int loop_nodes = 24;         // nodes on every limb, neck and hip edge loop (multiple of 8, >= 8)
  double ring_spacing = 0.03;  // target distance between cross-section rings along tubes, m
  int annulus_rings = 3;       // quad rings between a hole's edge loop and its surrounding grid

  void Check() const;  // throws Error on a bad value
};

struct SyntheticMannequin {
  std::array<BodySegment, kSegmentCount> segments;  // kSegmentNames order, R = I, t = 0
  MannequinJoints joints;                           // edge centroids, true centres, 24 points
  // By joint number - 1: the edge loop's node positions in loop order (shared by both sides).
  std::array<std::vector<Eigen::Vector3d>, kJointCount> edge_loops;
};

SyntheticMannequin GenerateSyntheticMannequin(const SynthOptions& options = {});

// The true skeletal joint centres of the proportions sheet, by joint number - 1, and the
// spine base (root of the DH spine).
std::array<Eigen::Vector3d, kJointCount> SyntheticJointCentres();
Eigen::Vector3d SyntheticSpineBase();

// Signed volume of a mesh whose boundary loops are closed by fans from each loop's centroid
// (positive for an outward-oriented surface). For a closed mesh it is the enclosed volume.
double CappedSignedVolume(const Mesh& mesh);

// Makes polygon winding consistent across shared sides and outward (CappedSignedVolume > 0).
void OrientOutward(Mesh& mesh);

}  // namespace mannequin
