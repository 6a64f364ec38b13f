// Up and front of a standing body read from its shape alone (no skeleton, no flags): the up
// axis is the end with two legs at the bottom and one head at the top, the front is where the
// feet point and where the face looks (the two cues combined; unset when they disagree). `segment`
// uses it to tell a mesh's axes when a file's format or the user does not, and to check what they
// say (a glTF facing -Z, an OBJ in +Y up).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "body/mesh.h"

namespace mannequin {

struct BodyShapeAxesOptions {
  // Bands (fractions of the extent from an end) whose cross-sections are counted: two
  // separate pieces (the shins) at the feet end, one (the head) at the other. Winter (2009)
  // puts the ankle at 0.039 H and the knee at 0.285 H, the chin at 0.87 H: 5-15 % is shin at
  // one end, skull at the other.
  double end_band_from = 0.05, end_band_to = 0.15;
  // A piece of the band counts when it holds at least this share of the band's area (toes,
  // fingers or a pony tail do not).
  double min_piece_share = 0.1;
  // Feet band (soles to about the ankle) and shin band, fractions of the height from the
  // lowest point; the feet's centre lies forward of the shins' by about a third of a foot's
  // length (0.152 H, Drillis & Contini), i.e. ~0.04 H.
  double foot_band_to = 0.035, shin_band_from = 0.08, shin_band_to = 0.14;
  // The feet must lie forward of the shins by at least this fraction of the height to tell
  // the front (below it the front is not told).
  double min_foot_offset = 0.01;
  // Head band (chin 0.870 H to above the eyes 0.936 H, Winter) and neck band (above the
  // shoulders 0.818 H, below the chin), fractions of the height from the lowest point. The
  // head's centre of mass lies in front of the cervical spine, so the head band's centre lies
  // forward of the neck's: measured 0.018 H on the SMPL man, 0.020 H on MakeHuman, 0.006 H on
  // the low-poly male_base_mesh.glb (too little to tell: its feet do).
  double head_band_from = 0.88, head_band_to = 0.95, neck_band_from = 0.84, neck_band_to = 0.87;
  // The head must lie forward of the neck by at least this fraction of the height.
  double min_face_offset = 0.01;

  void Check() const;  // throws mannequin::Error
};

struct BodyShapeAxes {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // unit, in the mesh's own axes
  // Unit, perpendicular to up: the feet's and the face's fronts combined (their mean direction
  // when they lie within 90 deg, else unset), or the one that tells; unset when neither does.
  std::optional<Eigen::Vector3d> front;
  std::optional<Eigen::Vector3d> feet_front;  // where the feet point, when they tell
  std::optional<Eigen::Vector3d> face_front;  // where the face looks, when it tells
  double height = 0.0;                        // extent along up, mesh units
  double foot_offset = 0.0;  // how far the feet lie forward of the shins, mesh units
  double face_offset = 0.0;  // how far the head lies forward of the neck, mesh units
};

// Tries each axis of the mesh whose extent is at least half the largest; unset (with `why`)
// when no axis, or more than one, has two legs at one end and one head at the other.
std::optional<BodyShapeAxes> AxesFromBodyShape(const Mesh& mesh, std::string* why = nullptr,
                                               const BodyShapeAxesOptions& options = {});

}  // namespace mannequin
