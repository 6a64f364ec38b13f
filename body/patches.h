// Joint patches (SPEC 6.6): closed spheres and ellipsoids centred at the joint edges that hide
// the gaps rigid segment motion opens. Each patch is an ordinary body segment: its mesh is in
// the patch's own frame (centre at the origin, semi-axes along x, y, z), the segment's R and t
// place it in the scan (t = the patch centre, as in the method's appendix sphere), and its
// control points are those of the group it follows.
//
// Sizing (from the edge loops of the mannequin, SPEC 6.1 widths = opposite-node distances):
// - shoulders, elbows, knees (and wrists, ankles when asked): a sphere of diameter = mean
//   width, centred at the edge centroid, one identical copy per neighbouring group;
// - pelvis_torso: an ellipsoid at the edge centroid, largest axis = max width along the edge's
//   widest direction (lateral), second = min width, third (normal to the edge, vertical) =
//   pelvis_torso_vertical_ratio * min width; one copy per neighbouring group (torso, pelvis),
//   as the method's 4 ellipsoids suggest;
// - hips: an ellipsoid with a circular transverse section (lateral = frontal = the hip edge's
//   lateral span), vertical axis = hip_vertical_ratio * the pelvis segment's vertical span,
//   at the edge centroid's frontal and vertical coordinates, moved towards the median plane
//   (see PatchOptions::hip_medial_shift); it follows the pelvis.
// "Vertical" is the pelvis_torso edge normal and "lateral" the direction from the right hip
// centroid to the left one, so a mannequin that is not exactly neutral still gets sensible
// frames.
// Through a motion (issue 13) these are starting points: each patch is moved to where it fills
// most of the gap its joint opens and sized as large as staying under the skin in every frame
// allows (PlaceThroughMotion), instead of only shrinking about the rule's centre.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/distance_grid.h"
#include "body/edge_loops.h"
#include "body/segment.h"
#include "body/skin_surface.h"
#include "core/rigid_transform.h"

namespace mannequin {

struct PatchOptions {
  int resolution = 16;  // nodes around a patch's equator (even, >= 4); resolution/2 latitude bands
  double pelvis_torso_vertical_ratio = 0.75;  // pelvis_torso vertical axis / its minor axis, 0.5-1
  double hip_vertical_ratio = 1.5;            // hip vertical axis / pelvis vertical span, 1.5-2
  // Extra move of a hip patch's centre towards the median plane, as a fraction of the patch's
  // lateral semi-axis, after it is placed no further out than the middle of the hip edge's
  // lateral span (so its outer side does not pass the edge's outer side). 0-1.
  double hip_medial_shift = 0.1;
  bool wrists_and_ankles = false;  // also a sphere pair at each wrist and ankle
  // Keep every patch under the skin: after sizing, shrink its axes until no node stands out of
  // its two segments by more than skin_tolerance (see FitUnderSkin).
  bool keep_under_skin = true;
  double skin_tolerance = 0.005;  // m, how far a patch node may stand out of the skin, > 0
  // With a motion: also place each patch (PlaceThroughMotion), not only shrink it about the
  // centre SPEC 6.6's rule gives.
  bool place_through_motion = true;

  void Check() const;  // throws Error on a bad value
};

enum class PatchShape { kSphere, kEllipsoid };

struct JointPatch {
  std::string name;  // file stem: patch_<joint> or patch_<joint>_<group>
  int joint = 0;     // index into kJoints
  int group = 0;     // index into kGroups of the group it follows
  PatchShape shape = PatchShape::kSphere;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // scan frame
  // Full axis lengths (diameters) along the patch frame's x, y, z (world_from_file.linear
  // columns); for a sphere all three equal the diameter.
  Eigen::Vector3d axes = Eigen::Vector3d::Zero();
  // The axes SPEC 6.6's rules gave before FitUnderSkin shrank them (equal to `axes` when the
  // patch did not have to shrink).
  Eigen::Vector3d sized_axes = Eigen::Vector3d::Zero();
  // Where SPEC 6.6's rule put the centre (equal to `centre` unless placement through a motion
  // moved it, see GeneratePatches).
  Eigen::Vector3d rule_centre = Eigen::Vector3d::Zero();
  // Fraction of its joint's gap the joint's patches fill through the motion they were fitted
  // against (MeasureGapFill); -1 when fitted without a motion or the joint opens no gap.
  double gap_fill = -1.0;
  BodySegment segment;  // the closed mesh in the patch frame, placed by R and t
};

// Closed UV ellipsoid mesh centred at the origin with the given semi-axes: `resolution` nodes
// per latitude ring, resolution/2 bands, triangle fans at the poles, quads elsewhere,
// outward winding.
Mesh EllipsoidMesh(const Eigen::Vector3d& semi_axes, int resolution);

// A joint's edge as found on the mannequin: the loop measured on the proximal segment's world
// mesh (R and t applied) and the positions of its nodes in loop order.
struct JointEdge {
  EdgeLoop loop;
  std::vector<Eigen::Vector3d> points;
};

// The edge of every joint (segments in kSegmentNames order): the loop of the proximal segment
// whose centroid is nearest a loop centroid of the distal segment. Throws Error naming the
// joint when either segment has no boundary loop.
std::array<JointEdge, kJointCount> FindJointEdges(
    const std::array<BodySegment, kSegmentCount>& segments);

// Sphere at an edge: centre = edge centroid, diameter = mean opposite-node width, R = I.
JointPatch SpherePatch(const JointEdge& edge, int resolution);

// Ellipsoid at an elliptic planar edge (the pelvis_torso rule): centre = edge centroid; along
// the edge's widest direction (largest in-plane principal axis of its nodes) the max width,
// across it the min width, along `normal` (unit, normal to the edge) vertical_ratio * min.
// The patch frame is (across, widest, normal), with `widest` turned to point along +`lateral`.
JointPatch EllipticEdgePatch(const JointEdge& edge, const Eigen::Vector3d& normal,
                             const Eigen::Vector3d& lateral, double vertical_ratio, int resolution);

// How far a patch stands out of the surface its joint's two segments bound, in any pose: for
// each patch node p (world), 0 when p is inside either closed segment (CloseSkin); when p lies
// beyond both segments' joint-edge planes (the gap a bent joint opens, where no skin is), how
// far p is from the patch centre beyond the farthest joint-edge node; otherwise p's distance
// to the nearer of the two surfaces.
struct StandOut {
  double max = 0.0;  // m, largest over the nodes
  int node = -1;     // index of that node, -1 when no node stands out
};
StandOut MeasureStandOut(const std::vector<Eigen::Vector3d>& patch_nodes,
                         const Eigen::Vector3d& patch_centre, const ClosedSkin& a,
                         const ClosedSkin& b);
// The same with the two solids' indices (SurfaceIndex(a), SurfaceIndex(b)) given, for the many
// patches measured against the same posed segments.
StandOut MeasureStandOut(const std::vector<Eigen::Vector3d>& patch_nodes,
                         const Eigen::Vector3d& patch_centre, const ClosedSkin& a,
                         const SurfaceIndex& index_a, const ClosedSkin& b,
                         const SurfaceIndex& index_b);
// The same with each solid (and its index) in its own coordinates, `a_from_world` and
// `b_from_world` taking the world points there: a rigid segment's solid is built once at rest
// and measured in every pose (distances and inside-ness do not change under a rigid motion).
StandOut MeasureStandOut(const std::vector<Eigen::Vector3d>& patch_nodes,
                         const Eigen::Vector3d& patch_centre, const ClosedSkin& a,
                         const SurfaceIndex& index_a, const RigidTransform<double>& a_from_world,
                         const ClosedSkin& b, const SurfaceIndex& index_b,
                         const RigidTransform<double>& b_from_world);

// Shrinks the patch (axes and mesh, centre and frame kept) until, in the neutral posture, no
// node is more than `tolerance` outside the space it may use in ANY posture of the joint: the
// patch follows `followed`, so where a node lies on the followed segment's side of the joint
// edge it must be inside that segment; beyond the edge's plane the neighbour may rotate away,
// so there a node must lie within the ball about `rotation_centre` (the point the neighbour
// turns about: the joint centre, or the patch centre when it is not known) whose radius is
// that point's distance to the nearest skin of either segment (a ball inside both segments
// that turning the neighbour about the point maps onto itself: the inscribed size). Spheres shrink
// uniformly; an ellipsoid shrinks the axis along which its worst node lies, step by step.
void FitUnderSkin(JointPatch& patch, const ClosedSkin& followed, const ClosedSkin& neighbour,
                  const Eigen::Vector3d& rotation_centre, double tolerance, int resolution);

// The motion patches are fitted against (e.g. the frames of an animation data file): for each
// frame, the rigid motion of every animated group (kGroups order) from the mannequin's own
// posture, which is the motion's first frame, to that frame, as the animator moves it.
struct GroupMotion {
  std::vector<std::array<RigidTransform<double>, kGroupCount>>
      world_from_rest;  // one entry per frame
};

// One way a patch is carried through a motion: rigidly with the `followed` segment (which rides
// with group `followed_group`), next to its joint's other segment `neighbour` (group
// `neighbour_group`). The solids are the closed segments in the mannequin's own posture.
struct PatchCarrier {
  const ClosedSkin* followed = nullptr;
  const ClosedSkin* neighbour = nullptr;
  int followed_group = 0;
  int neighbour_group = 0;
  // The same solids indexed (their inside tests, SurfaceIndex::Inside); each fit builds its
  // own when null.
  const SurfaceIndex* followed_index = nullptr;
  const SurfaceIndex* neighbour_index = nullptr;
  // The solids' distance grids (DistanceGrid over the indices above, spacing
  // kPatchGridSpacingPerTolerance * tolerance): the re-anchoring walks of a fit read distances
  // there instead of measuring them (answers within the grid's interpolation error, ~0.1
  // spacing); exact distances when null.
  const DistanceGrid* followed_grid = nullptr;
  const DistanceGrid* neighbour_grid = nullptr;
};
// The grids' spacing as a fraction of the skin tolerance: interpolation errors ~spacing^2 / (8 R)
// off the surface (R the distance field's curvature radius), well below the tolerance.
constexpr double kPatchGridSpacingPerTolerance = 0.4;
// How far the grids measure distances, in tolerances: a walk re-anchors where the distance is
// within 0.75 tolerance, and the grid answers there only when its cell's 8 nodes, up to
// sqrt(3) spacings farther, are measured: 0.75 + sqrt(3) * 0.4 = 1.44, rounded up.
constexpr double kPatchGridReachPerTolerance = 1.5;

// Sizes the patch (centre and frame kept, axes only shrink) so that in EVERY frame of `motion`,
// carried by each of `carriers` (a sphere pair: one per copy, both copies then identical), no
// node stands out of the joint's two posed segments by more than `tolerance` as
// MeasureStandOut measures it; and not only the nodes: the whole segment from the centre to
// each node stays within the tolerance. Each node direction gets its radial limit from the
// crossings of its ray with the two posed solids, their joint-edge planes and the gap ball
// (an exact walk along the ray, the distance to the skin bounded by the distance to the last
// crossing or to the last point where it was measured, measured again wherever that bound
// reaches the tolerance); a sphere then takes the smallest limit, an ellipsoid the largest volume
// whose extent stays within every limit found (the limits of its new node directions added until
// all hold). A semi-axis is not shrunk below 1 mm.
// An ellipsoid's rounds (`through_binding_frames`, issue 27: the frames that matter): the first
// directions (the sized patch's nodes) are walked through every frame and the frames that bind
// them are kept; later rounds' directions are walked through the kept frames alone, and the
// ellipsoid they settle on is checked along each of its nodes through every frame (a shortfall
// keeps its binding frame and the rounds go on). The ellipsoid returned meets every frame along
// its own nodes' directions as the whole walk's does; false walks every direction through every
// frame (the tests' reference).
void FitUnderSkinThroughMotion(JointPatch& patch, const std::vector<PatchCarrier>& carriers,
                               const GroupMotion& motion, double tolerance, int resolution,
                               bool through_binding_frames = true);

// A patch as a solid, posed: p is inside when |semi^-1 world_from_patch^T (p - centre)| <= 1.
struct PlacedEllipsoid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_from_patch = Eigen::Matrix3d::Identity();
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();
  bool Contains(const Eigen::Vector3d& p) const;
};

// How much of a joint's gap its patches fill (issue 13). In one frame the joint edge exists
// twice, posed with each of its two segments: rims a and b, node i of one at node i of the
// other at rest, each with its centroid (node mean) and the unit normal of its cap plane
// pointing out of its segment. Where rim nodes a_i, b_i are more than `open_gap` apart the
// joint has opened; the gap there is sampled between the two caps,
//   q(r, s) = (1 - s) (c_a + r (a_i - c_a)) + s (c_b + r (b_i - c_b)),
//   r in {1/2, 3/4, 1} (from the cap centre to the rim), s in {1/4, 1/2, 3/4} (across the gap),
// and a sample is a gap point when it lies beyond both cap planes (outside both segments,
// where no skin is). `covered` counts the gap points inside any of `patches`.
struct GapFill {
  int gap_points = 0;
  int covered = 0;
  double Fraction() const { return gap_points > 0 ? double(covered) / gap_points : 1.0; }
  void Add(const GapFill& other) {
    gap_points += other.gap_points;
    covered += other.covered;
  }
};
struct PosedRim {
  std::vector<Eigen::Vector3d> nodes;
  Eigen::Vector3d out = Eigen::Vector3d::UnitZ();  // unit, out of its segment
};
GapFill CountGapFill(const PosedRim& a, const PosedRim& b,
                     const std::vector<PlacedEllipsoid>& patches, double open_gap);
constexpr double kOpenGap = 0.005;  // m, rim nodes this far apart have opened a gap

// CountGapFill summed over every `stride`-th frame of `motion` for joint `joint` of the
// mannequin: `edge` and `proximal_out` (unit, out of the proximal segment) in the mannequin's
// own posture, the rims posed by the groups of the joint's two segments, each patch of the
// joint (`patches` may hold others; they are skipped) by the group it follows.
GapFill MeasureGapFill(int joint, const JointEdge& edge, const Eigen::Vector3d& proximal_out,
                       const std::vector<JointPatch>& patches, const GroupMotion& motion,
                       int stride = 1);

// Places and sizes `patch` (SPEC 6.6's centre, frame and axes given; `joint` set) for
// `motion`, carried by `carriers` as FitUnderSkinThroughMotion is: candidate centres lie on the
// segment from the rule's centre to the joint's functional centre (the least-squares fixed
// point of the neighbour's motion relative to the followed segment, at most twice the edge's
// mean radius away), each also moved +-half that radius along `proximal_out` (the joint edge's
// unit normal out of the proximal segment). Each candidate, its axes capped by the rule's
// grown by twice its move, is fitted under the skin and scored by MeasureGapFill on a few
// evenly spaced frames; the one filling most of the gap (then the largest) is fitted on every
// frame. Sets `gap_fill`. Frame kept; the every-frame under-the-skin rule is that of
// FitUnderSkinThroughMotion. With `give_up_losing_spheres`, a sphere candidate's fit stops as
// soon as the limits it has found show it can no longer beat a candidate scored before it (its
// radius is at most the smallest limit, and a smaller sphere covers no more of the gap): the
// same choice, for less work; false fits every candidate whole (the tests' reference).
void PlaceThroughMotion(JointPatch& patch, const std::vector<PatchCarrier>& carriers,
                        const JointEdge& edge, const Eigen::Vector3d& proximal_out,
                        const GroupMotion& motion, double tolerance, int resolution,
                        bool give_up_losing_spheres = true);

// All patches of the mannequin, in kJoints order (per joint the proximal group's copy first).
// `joint_centres` (scan frame, kJoints order; e.g. the joint control points of the first step
// of the motion the mannequin is aligned to) are the points the segments turn about, used by
// FitUnderSkin; without them each patch's own centre stands in. With `motion` (the mannequin
// being in its first frame's posture), every patch is fitted against that motion instead
// (FitUnderSkinThroughMotion): under the skin in each of its frames, not in any posture; and,
// with options.place_through_motion, placed where it fills most of its joint's gap
// (PlaceThroughMotion; a hip ellipsoid also tried in its edge's own frame), with `gap_fill` set.
std::vector<JointPatch> GeneratePatches(
    const std::array<BodySegment, kSegmentCount>& segments, const PatchOptions& options = {},
    const std::array<Eigen::Vector3d, kJointCount>* joint_centres = nullptr,
    const GroupMotion* motion = nullptr);

}  // namespace mannequin
