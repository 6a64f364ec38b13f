// The 24 control points of SPEC 3 from a motion-capture recording, through a joint map: each
// control point is an expression over the recording's labels (a joint or named point, a
// weighted combination of markers, or a point plus an offset in a frame built from other
// points), and the map declares the source's units and axes. Output is in metres and scan
// axes (+x frontal, +y lateral to the left, +z up). The YAML form is read in io/mocap.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/control_points.h"
#include "retarget/mocap_gaps.h"
#include "retarget/mocap_recording.h"

namespace mannequin {

// A point computed from a recording's labels at one frame.
struct MocapPointExpression {
  enum class Kind {
    kLabel,          // the position of label `name` (a BVH joint, a C3D/TRC point or marker)
    kControlPoint,   // another control point of the same map, by canonical name `name`
    kWeighted,       // sum of weights[i] * operands[i]; the weights sum to 1
    kOffsetInFrame,  // operands[0] + E^T offset_m, E the three-point frame of operands[1..3]
    kOffsetInJoint,  // label `name` + world_from_joint * offset_m (BVH joint orientation)
  };
  Kind kind = Kind::kLabel;
  std::string name;
  std::vector<MocapPointExpression> operands;
  std::vector<double> weights;
  // Metres. kOffsetInFrame: along e1 (P1->P2), e2 (towards P3, orthogonal to e1), e3 = e1 x e2
  // of the frame (SPEC 6.2 construction). kOffsetInJoint: in the joint's local axes.
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
};

// Which signed source axis each scan axis is: scan[i] = sign[i] * source[axis[i]].
// Example: CMU BVH (+Y up, facing +Z, +X to the subject's left) is frontal z, lateral x, up y.
struct SourceAxes {
  std::array<int, 3> axis = {0, 1, 2};  // source axis (0 x, 1 y, 2 z) of scan x, y, z
  std::array<int, 3> sign = {1, 1, 1};  // +1 or -1
  Eigen::Matrix3d ScanFromSource() const;
  // Throws Error unless the axes are a permutation with signs forming a rotation (no mirror).
  void Check() const;
};

struct MocapJointMap {
  std::string name;                       // where the map came from, for messages
  std::string format;                     // "bvh", "trc", "c3d", or "" for any
  std::optional<double> metres_per_unit;  // declared source units; else the file's own
  SourceAxes axes;                        // source axes -> scan axes
  // Control point number n (1-based, SPEC 3 order) at index n - 1.
  std::array<MocapPointExpression, kControlPointCount> points;
  // Throws Error on cycles among control-point references, bad weights, empty operands.
  void Check() const;
};

// Control points per step in metres and scan axes, with a missing flag per point.
struct MocapControlPoints {
  ControlPointSeries series;          // 24 points per step
  std::vector<int> source_frames;     // recording frame (0-based) of each step
  std::vector<std::uint8_t> missing;  // same layout as series.points; 1 = not computable
  bool IsMissing(int step, int number) const {
    return missing[static_cast<std::size_t>(step) * series.point_count + (number - 1)] != 0;
  }
  int MissingCount() const;
};

// Indices of the recording labels the map reads; throws Error naming the control point and
// the label when a label is not in the recording (or a joint offset needs BVH orientations).
std::vector<int> ReferencedLabels(const MocapJointMap& map, const MocapRecording& recording);

// Metres per source unit: the map's declaration, else the recording's; throws when neither.
double SourceMetresPerUnit(const MocapJointMap& map, const MocapRecording& recording);

// Control points at the given recording frames. A point is flagged missing when any label it
// reads is missing at that frame; a degenerate offset frame (coincident or collinear points)
// throws Error naming the control point and the frame.
MocapControlPoints ComputeMocapControlPoints(const MocapRecording& recording,
                                             const MocapJointMap& map,
                                             const std::vector<int>& frames);

struct MocapConversionOptions {
  int first_frame = 0;  // first recording frame used (0-based)
  int last_frame = -1;  // one past the last frame used; -1 = to the end
  int stride = 1;       // use every stride-th frame after gap handling
  GapPolicy gaps;       // what to do with missing points
  void Check() const;   // throws Error on a bad range or stride
};

struct MocapConversion {
  MocapControlPoints points;  // nothing missing (the policy removed or filled every gap)
  GapStatistics gaps;         // frames relative to first_frame
};

// The whole pipeline of `control-points --from mocap`: frame range, gap policy on the labels
// the map uses, stride, then the control points. source_frames are recording frames.
MocapConversion ConvertMocap(const MocapRecording& recording, const MocapJointMap& map,
                             const MocapConversionOptions& options);

}  // namespace mannequin
