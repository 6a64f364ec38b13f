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

// A length in metres: constant + sum of factor * parameter (parameters by name, resolved per
// recording from the map's `parameters`), e.g. 0.5 * left_knee_width + marker_radius.
struct MocapLength {
  double constant_m = 0.0;
  std::vector<std::pair<double, std::string>> terms;  // factor, parameter name
  bool IsSet() const { return constant_m != 0.0 || !terms.empty(); }
};

// A point computed from a recording's labels at one frame.
struct MocapPointExpression {
  enum class Kind {
    kLabel,          // the position of label `name` (a computed point of the map, else a
                     // BVH joint, a C3D/TRC point or marker)
    kControlPoint,   // another control point of the same map, by canonical name `name`
    kWeighted,       // sum of weights[i] * operands[i]; the weights sum to 1
    kOffsetInFrame,  // operands[0] + E^T offset_m, E the three-point frame of operands[1..3]
    kOffsetInJoint,  // label `name` + world_from_joint * offset_m (BVH joint orientation)
    kChord,          // Plug-in Gait's chord function on operands [A, B, C] and `distance`
    kDavisHip,       // Davis et al. (1991) hip centre from operands [RASI, LASI, RPSI, LPSI]
  };
  Kind kind = Kind::kLabel;
  std::string name;
  std::vector<MocapPointExpression> operands;
  std::vector<double> weights;
  // Metres. kOffsetInFrame: along e1 (P1->P2), e2 (towards P3, orthogonal to e1), e3 = e1 x e2
  // of the frame (SPEC 6.2 construction). kOffsetInJoint: in the joint's local axes.
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
  // Parameter terms added to offset_m's components (e.g. 0.5 * right_wrist_width).
  std::array<MocapLength, 3> offset_terms;
  // kChord: distance from C. kDavisHip: leg length (distance = its `leg_length`).
  MocapLength distance;
  // kDavisHip only: which hip; inter-ASIS distance and ASIS-trochanter distance (unset:
  // measured from the markers / Davis' regression on the leg length); marker radius.
  Side side = Side::kLeft;
  MocapLength inter_asis;
  MocapLength asis_trochanter;
  MocapLength marker_radius;
};

// A direction in the data: from one point to another (evaluated per frame).
struct MocapDirection {
  MocapPointExpression from;
  MocapPointExpression to;
};

// How a trial's vertical and heading are found from its data (defaults: SPEC 3 names).
struct MocapOrientationSpec {
  // Standing subject: from the mid-ankle towards the neck; averaged over the trial and snapped
  // to the nearest source axis when within 30 degrees (labs record along an axis).
  MocapDirection up;
  // Towards the subject's left: right hip centre -> left hip centre. Frontal = left x up.
  MocapDirection left;
  // Optional check (e.g. mid-PSIS -> mid-ASIS): a warning when it points backwards.
  std::optional<MocapDirection> front;
  MocapOrientationSpec();
};

// A named subject measurement: the file's value (C3D PROCESSING group, file units; the first
// of file_names present and positive), else the default (metres), else unset (a length that
// uses it is then an error, or measured/regressed where the expression allows that).
struct MocapParameter {
  std::vector<std::string> file_names;  // e.g. {"LKneeWidth", "LeftKneeWidth"}
  std::optional<double> default_m;      // metres
};

struct MocapJointMap {
  std::string name;                       // where the map came from, for messages
  std::string format;                     // "bvh", "trc", "c3d", or "" for any
  std::string marker_set;                 // what the map is for (free text, for messages)
  std::optional<double> metres_per_unit;  // declared source units; else the file's own
  // Declared axes (io/yaml/axes_block.h; row k = scan axis k in source axes, a right-handed
  // signed permutation): a check against the data's.
  std::optional<Eigen::Matrix3d> scan_from_source;
  MocapOrientationSpec orientation;  // how the vertical and heading are found
  std::vector<std::pair<std::string, MocapParameter>> parameters;
  // Other names of a label (marker-set synonyms, e.g. LASI: LFWT), tried in order when the
  // label itself matches nothing in the recording.
  std::vector<std::pair<std::string, std::vector<std::string>>> synonyms;
  // Named computed points, referenced like labels (they shadow the recording's labels).
  std::vector<std::pair<std::string, MocapPointExpression>> computed;
  // Control point number n (1-based, SPEC 3 order) at index n - 1.
  std::array<MocapPointExpression, kControlPointCount> points;
  // Throws Error on cycles among control-point or computed-point references, bad weights,
  // empty operands, unknown parameters.
  void Check() const;
};

// An adult's stature range (m): a subject outside it is a warning (wrong units, or offsets
// read twice), and its shank + thigh + hips-to-neck is about this fraction of the stature.
inline constexpr std::array<double, 2> kPlausibleStatureM = {1.2, 2.3};
inline constexpr double kLegAndTrunkPerStature = 0.78;

// The rotation from a trial's source axes to scan axes, found from its data.
struct MocapOrientation {
  Eigen::Matrix3d scan_from_source = Eigen::Matrix3d::Identity();  // a rotation
  Eigen::Vector3d up_in_source = Eigen::Vector3d::UnitZ();         // unit
  Eigen::Vector3d front_in_source = Eigen::Vector3d::UnitX();      // unit, horizontal
  bool up_on_axis = true;    // the vertical was snapped to a source axis
  std::string heading_from;  // "hip centres", "progression" or "first frame"
  int frames_used = 0;       // frames the estimate averaged
  // Contradictions with declared axes or the front check; a subject of implausible stature.
  std::vector<std::string> warnings;
};

// Control points per step in metres and scan axes, with a missing flag per point.
struct MocapControlPoints {
  ControlPointSeries series;          // 24 points per step
  MocapOrientation orientation;       // source -> scan axes used
  std::vector<int> source_frames;     // recording frame (0-based) of each step
  std::vector<std::uint8_t> missing;  // same layout as series.points; 1 = not computable
  bool IsMissing(int step, int number) const {
    return missing[static_cast<std::size_t>(step) * series.point_count + (number - 1)] != 0;
  }
  int MissingCount() const;
};

// How a map's label name found a recording's label, most exact first: the same name; in
// another case ("c7" for "C7"); past a subject prefix or namespace ("Subject:C7",
// "mixamorig:Hips"); past that and a number suffix as well ("mixamorig:Hips_01").
enum class LabelRule { kExact, kCase, kPrefix, kPrefixAndNumber, kSynonym };
const char* LabelRuleName(LabelRule rule);  // "exact", "case-insensitive", ...

struct LabelMatch {
  int index = -1;  // into recording.labels
  LabelRule rule = LabelRule::kExact;
};

// The recording label `name` stands for: the first rule above with exactly one match.
std::optional<LabelMatch> MatchLabel(const MocapRecording& recording, std::string_view name);
// Same, then the map's synonyms of `name` in order (rule kSynonym).
std::optional<LabelMatch> MatchLabel(const MocapRecording& recording, const MocapJointMap& map,
                                     std::string_view name);

// Up to `count` recording labels nearest to `name` (edit distance, ignoring case, prefixes
// and number suffixes), for "did you mean" messages.
std::vector<std::string> NearestLabels(const MocapRecording& recording, std::string_view name,
                                       int count = 3);

// Every label the map reads that the recording lacks, as "control point <- label (did you
// mean A, B?)" lines; empty when none is missing.
std::vector<std::string> MissingLabels(const MocapJointMap& map, const MocapRecording& recording);

// Indices of the recording labels the map reads; throws Error naming the control point and
// the labels when labels are not in the recording (every one missing, with the nearest labels
// of the recording), or a joint offset needs BVH orientations.
std::vector<int> ReferencedLabels(const MocapJointMap& map, const MocapRecording& recording);

// Metres per source unit: the map's declaration, else the recording's; throws when neither.
double SourceMetresPerUnit(const MocapJointMap& map, const MocapRecording& recording);

// The trial's vertical and heading from the map's orientation spec over (a sample of) all
// frames; throws Error naming the points when the heading or vertical is degenerate in every
// frame (coincident hips, neck at the ankles).
MocapOrientation EstimateMocapOrientation(const MocapRecording& recording,
                                          const MocapJointMap& map);

// Control points at the given recording frames. A point is flagged missing when any label it
// reads is missing at that frame; a degenerate offset frame (coincident or collinear points)
// throws Error naming the control point and the frame.
// The orientation is estimated from the whole recording (EstimateMocapOrientation).
MocapControlPoints ComputeMocapControlPoints(const MocapRecording& recording,
                                             const MocapJointMap& map,
                                             const std::vector<int>& frames);
// Same, with a given orientation (e.g. estimated before slicing the recording).
MocapControlPoints ComputeMocapControlPoints(const MocapRecording& recording,
                                             const MocapJointMap& map,
                                             const std::vector<int>& frames,
                                             const MocapOrientation& orientation);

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
