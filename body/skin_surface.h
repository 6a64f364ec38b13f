// The solid a body segment bounds: its skin triangles (world frame) with every open edge loop
// closed by a fan cap from the loop centroid, so that inside-ness is defined (winding number)
// and distances to the surface can be measured. Used to keep joint patches under the skin.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "body/edge_loops.h"
#include "body/mesh.h"

namespace mannequin {

struct ClosedSkin {
  std::vector<std::array<Eigen::Vector3d, 3>> skin;       // the mesh's own faces, fan-triangulated
  std::vector<std::array<Eigen::Vector3d, 3>> caps;       // fans closing its open loops
  std::vector<EdgeLoop> loops;                            // the open loops the caps close
  std::vector<std::vector<Eigen::Vector3d>> loop_points;  // their node positions
  // +1 when the faces (skin and caps) wind outwards (the enclosed signed volume is positive),
  // -1 when inwards: which way a ray crossing a face goes, into or out of the solid.
  int orientation = 1;
  Eigen::AlignedBox3d box;  // the faces' bounding box (CloseSkin and NearPart set it)
  // Mean of the skin triangles' corners (CloseSkin sets it, NearPart keeps the whole solid's):
  // which side of a joint edge the segment's body lies on, asked once per frame of a motion.
  Eigen::Vector3d skin_mean = Eigen::Vector3d::Zero();
};

// Closes `mesh` (positions in the frame wanted, e.g. a segment's WorldMesh()). Caps are wound
// against the skin's side at each boundary edge, so the winding number is +-1 inside and 0
// outside whatever the skin's orientation.
ClosedSkin CloseSkin(const Mesh& mesh);

// |generalized winding number| of p (sum of signed solid angles / 4 pi, Van Oosterom and
// Strackee 1983): ~1 inside, ~0 outside, robust to small cracks.
double WindingNumber(const ClosedSkin& solid, const Eigen::Vector3d& p);
// WindingNumber > 0.5, the sum skipped for a point outside the faces' bounding box (`box`): there
// the winding number of a closed surface is 0, and that of one with holes (|the holes' solid angle|
// / 4 pi, each hole's rim lying beyond a box plane that p is not beyond) below 1/2.
bool IsInside(const ClosedSkin& solid, const Eigen::Vector3d& p);

// Distance from p to the nearest triangle (Ericson, Real-Time Collision Detection, 5.1.5);
// `with_caps` = false measures to the skin alone.
double DistanceToSurface(const ClosedSkin& solid, const Eigen::Vector3d& p, bool with_caps = true);

// The part of `solid` a ball sees: its skin and cap triangles that come within `radius` of
// `centre` (loops and orientation kept). Every crossing of a ray that stays in the ball, and
// an upper bound of the distance to the surface from any point in it, are found on this part
// alone, at the cost of its size; inside-ness (winding numbers) needs the whole solid.
ClosedSkin NearPart(const ClosedSkin& solid, const Eigen::Vector3d& centre, double radius);

// Where the segment origin + t * direction, t in [0, t_max], crosses the faces of `solid`
// (Moller and Trumbore 1997), sorted by t; `entering` says whether it goes into the solid there.
struct SurfaceCrossing {
  double t = 0.0;
  bool entering = false;
};
std::vector<SurfaceCrossing> RayCrossings(const ClosedSkin& solid, const Eigen::Vector3d& origin,
                                          const Eigen::Vector3d& direction, double t_max);

// A bounding-box hierarchy over a solid's faces (skin, then caps), for the queries that are
// asked of one solid many times: the same answers as DistanceToSurface (with caps) and
// RayCrossings, bit for bit (the same per-face arithmetic on the same faces, crossings in the
// same order), visiting only the boxes a query can reach. Copies the faces.
class SurfaceIndex {
 public:
  SurfaceIndex() = default;  // no faces
  explicit SurfaceIndex(const ClosedSkin& solid);
  double Distance(const Eigen::Vector3d& p) const;
  // Distance(p) when it is at most `within`, +infinity otherwise: the same faces' same arithmetic
  // where the answer is found, far fewer boxes visited where it is not.
  double DistanceWithin(const Eigen::Vector3d& p, double within) const;
  std::vector<SurfaceCrossing> Crossings(const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& direction, double t_max) const;
  // The same into `crossings` (cleared first), reusing its storage: for the many rays of a fit.
  void Crossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                 std::vector<SurfaceCrossing>& crossings) const;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int begin = 0, end = 0;     // faces_[begin, end) below this node
    int left = -1, right = -1;  // children, -1 for a leaf
  };
  int Build(int begin, int end);
  std::vector<std::array<Eigen::Vector3d, 3>> faces_;  // in leaf order
  std::vector<int> index_;                             // faces_[k] is face index_[k] of the solid
  std::vector<Node> nodes_;
  int orientation_ = 1;
};

// Index into solid.loops of the loop whose centroid is nearest `point`, -1 when none.
int NearestLoop(const ClosedSkin& solid, const Eigen::Vector3d& point);

}  // namespace mannequin
