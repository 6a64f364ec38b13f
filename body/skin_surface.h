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
class SurfaceIndex;
// The same part (the same faces in the same order, bit for bit) found through `index`, the
// solid's SurfaceIndex: the faces the ball cannot reach are not visited.
ClosedSkin NearPart(const ClosedSkin& solid, const SurfaceIndex& index,
                    const Eigen::Vector3d& centre, double radius);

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
  // `with_winding` = false leaves out the far-field expansions of WindingNumber (which then sums
  // every face exactly): for an index asked only distances and crossings.
  explicit SurfaceIndex(const ClosedSkin& solid, bool with_winding = true);
  double Distance(const Eigen::Vector3d& p) const;
  // Distance(p) when it is at most `within`, +infinity otherwise: the same faces' same arithmetic
  // where the answer is found, far fewer boxes visited where it is not.
  double DistanceWithin(const Eigen::Vector3d& p, double within) const;
  // The solid's faces (their indices in it: skin, then caps) whose nearest point to `centre` is
  // within `radius`, sorted: NearPart's test, on the faces the ball reaches.
  void FacesWithin(const Eigen::Vector3d& centre, double radius, std::vector<int>& faces) const;
  // The faces (their positions in this index, for DistanceWithinFaces) that come within `within`
  // of `box`, into `faces` (cleared first), in index order: every face the nearest point of a
  // query in the box at distance <= within can lie on.
  void FacesNear(const Eigen::AlignedBox3d& box, double within, std::vector<int>& faces) const;
  // DistanceWithin(p, within) over the given faces only: the same answer, bit for bit, whenever
  // they hold every face within `within` of p (FacesNear of a box around p): the same per-face
  // arithmetic, each face skipped only when its bounding sphere is farther than the best so far.
  // `nearest` (optional): a position in `faces` tried first (a hint, e.g. the nearest face of a
  // nearby point; the answer does not depend on it), set to the nearest face's when found.
  double DistanceWithinFaces(const Eigen::Vector3d& p, double within, const std::vector<int>& faces,
                             int* nearest = nullptr) const;
  std::vector<SurfaceCrossing> Crossings(const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& direction, double t_max) const;
  // The same into `crossings` (cleared first), reusing its storage: for the many rays of a fit.
  void Crossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                 std::vector<SurfaceCrossing>& crossings) const;
  // The faces (positions in this index, for CrossingsOfFaces) that come within `radius` of the
  // segment origin + [0, t_max] direction, in index order: every face that any segment whose
  // points each lie within `radius` of the point at the same t here can cross (the nearby poses
  // of one ray through a motion).
  void FacesNearSegment(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                        double t_max, double radius, std::vector<int>& faces) const;
  // Crossings over the given faces only: the same answer, bit for bit, whenever they hold every
  // face the segment crosses (the same per-face arithmetic, the same order).
  void CrossingsOfFaces(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                        double t_max, const std::vector<int>& faces,
                        std::vector<SurfaceCrossing>& crossings) const;
  // The generalized winding number of p (as ::WindingNumber of the indexed solid), found
  // hierarchically (Barill, Dickson, Schmidt, Levin and Jacobson 2018, "Fast Winding Numbers for
  // Soups and Clouds"): a box whose faces all lie within r of their area centroid x, seen from p
  // at |x - p| > kFarRatio r, adds its expansion about x to second order: with r = x - p, the
  // area vector N = sum of n_t = (b - a) x (c - a) / 2 and C = sum of (c_t - x) n_t^T (c_t the
  // face centroids), r . N / |r|^3 + tr(C) / |r|^3 - 3 r^T C r / |r|^5; nearer boxes are opened,
  // and the faces of a near leaf are summed exactly. Within kWindingError of ::WindingNumber
  // (tests/body/ skin_surface_test.cc measures it), at a cost of about log(faces) instead of every
  // face.
  double WindingNumber(const Eigen::Vector3d& p) const;
  // WindingNumber(p) > 0.5, false outside the faces' box: IsInside's answer wherever the exact
  // winding number is not within kWindingError of 1/2 (everywhere off the surface of a closed
  // solid, whose winding number is 0 or 1).
  bool Inside(const Eigen::Vector3d& p) const;
  // A box this many of its radii away is one dipole (Barill et al.'s beta).
  static constexpr double kFarRatio = 2.0;
  // The largest |WindingNumber - ::WindingNumber| measured on random points near and far from
  // closed and capped skins (the test's bound).
  static constexpr double kWindingError = 0.05;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int begin = 0, end = 0;     // faces_[begin, end) below this node
    int left = -1, right = -1;  // children, -1 for a leaf
  };
  // A node's faces seen from afar (WindingNumber).
  struct Dipole {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();       // area centroid x
    Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();  // N
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();       // C
    double area = 0.0;                                      // sum of |face area vectors|
    double far2 = 0.0;  // (kFarRatio r)^2: p is far when |x - p|^2 exceeds it
  };
  // A face's plane, for a cheap test that a segment cannot cross the face (Crossings skips it
  // only where CrossFace would find no crossing either; see Misses), with the face's first
  // corner, so that the test reads one record per face.
  struct FacePlane {
    Eigen::Vector3d corner;   // f0, the face's first corner
    Eigen::Vector3d normal;   // e1 x e2 (unnormalised), e1 = b - a, e2 = c - a
    double edge_scale = 0.0;  // |e1| |e2|, the scale of CrossFace's rounding
    // Whether the segment origin + [0, t_max] direction stays on one side of the plane by far more
    // than rounding; reach = t_max |direction|_1. Branch-free: the leaves test their faces in a
    // row.
    bool Misses(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                double reach) const;
  };
  // A face's edges from its first corner (e1 = b - a, e2 = c - a, as CrossFace computes them):
  // the crossing test of the faces a segment does not provably miss.
  struct FaceEdges {
    Eigen::Vector3d e1, e2;
  };
  int Build(int begin, int end);
  void BuildDipoles();
  std::vector<Dipole> dipoles_;                        // one per node
  std::vector<std::array<Eigen::Vector3d, 3>> faces_;  // in leaf order
  std::vector<int> index_;                             // faces_[k] is face index_[k] of the solid
  std::vector<FacePlane> planes_;                      // planes_[k] of faces_[k]
  std::vector<FaceEdges> edges_;                       // edges_[k] of faces_[k]
  // Bounding sphere of faces_[k]: its corners' mean and their largest distance from it.
  struct FaceSphere {
    Eigen::Vector3d centre;
    double radius = 0.0;
  };
  std::vector<FaceSphere> spheres_;
  std::vector<Node> nodes_;
  int orientation_ = 1;
  // Faces per leaf at most: kLeafFaces in the .cc with the winding expansions (their boxes are
  // the expansions' clusters), fewer without (the crossings' and distances' walks then test
  // fewer faces per box; the answers do not depend on the tree).
  int leaf_faces_ = 8;
};

// Index into solid.loops of the loop whose centroid is nearest `point`, -1 when none.
int NearestLoop(const ClosedSkin& solid, const Eigen::Vector3d& point);

}  // namespace mannequin
