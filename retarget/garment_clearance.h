// Where a simulated garment lies against the moving mannequin (`mannequin clearance`,
// docs/cloth.md): per frame and per segment, the garment's distance to the skin, the share of
// the skin it touches, the garment vertices inside the body and how deep, and penalty contact
// forces on the body's nodes for `torques` (docs/contact.md section 3).
//
// Each part (segment or patch) is closed once at the animator's rest step (body/skin_surface.h:
// its open joint edges capped); a garment vertex at frame k is carried into each part's rest
// coordinates by the inverse of the part's rigid motion, where distances and inside-ness are
// those of the posed part (rigid motions keep both).
//  - A vertex belongs to the segment whose skin (caps excluded: they lie inside the body) is
//    nearest; its signed distance d is that distance, negative when the vertex is inside the
//    body: inside the capped volume of any segment or patch (IsInside, winding number).
//  - contact: the fraction of the segment's nodes with a garment vertex within
//    contact_distance.
//  - Penalty force: a vertex with penetration e = contact_distance - d > 0 pushes the nearest
//    node of its segment with f = -k e n (n the node's outward skin normal; the body is pushed
//    in, the garment out), summed per node.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "body/segment.h"
#include "retarget/animator.h"
#include "retarget/contact_loads.h"

namespace mannequin {

struct ClearanceOptions {
  double contact_distance = 0.005;  // m: skin within it of the garment is in contact
  double stiffness = 1000.0;        // N/m: penalty force per metre of penetration (k)
  bool forces = false;              // also compute the penalty forces

  void Check() const;  // both finite, contact_distance >= 0, stiffness >= 0
};

struct SegmentClearance {
  int vertices = 0;           // garment vertices nearest this segment
  std::optional<double> min;  // m, signed (negative inside); none without vertices
  std::optional<double> mean;
  double contact = 0.0;  // fraction of the segment's nodes in contact
  int inside = 0;        // of its vertices, how many are inside the body
  double deepest = 0.0;  // m, the deepest of those (0 when none)
};

struct FrameClearance {
  int frame = 0;                           // data frame
  std::vector<SegmentClearance> segments;  // kSegmentNames order
  int inside = 0;                          // garment vertices inside the body
  double deepest = 0.0;                    // m
  std::vector<NodalForce> forces;          // with ClearanceOptions::forces
};

class GarmentClearance {
 public:
  // `parts`: the animator's parts in its order, at the rest step (world, R = I): the 15
  // segments (kSegmentNames order) first, then patches. Throws Error when fewer than 15.
  GarmentClearance(const RigidAnimator& animator, const std::vector<BodySegment>& parts,
                   const ClearanceOptions& options);
  ~GarmentClearance();
  GarmentClearance(const GarmentClearance&) = delete;
  GarmentClearance& operator=(const GarmentClearance&) = delete;

  // Used step k of the animator against the garment's vertices at that frame (scan axes).
  FrameClearance Measure(int k, const Eigen::Matrix3Xd& garment) const;

 private:
  struct Part;
  struct Vertex;
  FrameClearance Summarise(int k, const Eigen::Matrix3Xd& garment,
                           const std::vector<Vertex>& vertices) const;
  std::vector<NodalForce> PenaltyForces(int k, const std::vector<Vertex>& vertices) const;

  const RigidAnimator& animator_;
  ClearanceOptions options_;
  std::vector<Part> parts_;
};

}  // namespace mannequin
