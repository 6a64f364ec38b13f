#include "retarget/mocap_control_points.h"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "core/error.h"

namespace mannequin {

Eigen::Matrix3d SourceAxes::ScanFromSource() const {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) m(i, axis[i]) = sign[i];
  return m;
}

void SourceAxes::Check() const {
  std::array<int, 3> used = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    if (axis[i] < 0 || axis[i] > 2 || (sign[i] != 1 && sign[i] != -1)) {
      throw Error(ErrorLocation{"", 0, "axes"}, "each axis must be one of x, y, z, -x, -y, -z");
    }
    ++used[axis[i]];
  }
  if (used != std::array<int, 3>{1, 1, 1}) {
    throw Error(ErrorLocation{"", 0, "axes"},
                "frontal, lateral and up must name three different source axes");
  }
  if (ScanFromSource().determinant() < 0) {
    throw Error(ErrorLocation{"", 0, "axes"},
                "frontal, lateral (to the subject's left) and up must form a right-handed "
                "frame (this mapping would mirror left and right)");
  }
}

namespace {

std::string PointName(int index) { return std::string(ControlPointName(index + 1)); }

void CheckExpression(const MocapPointExpression& e, const std::string& where, int depth) {
  using Kind = MocapPointExpression::Kind;
  if (depth > 32) throw Error(ErrorLocation{"", 0, where}, "expression nested too deeply");
  switch (e.kind) {
    case Kind::kLabel:
    case Kind::kOffsetInJoint:
      if (e.name.empty()) throw Error(ErrorLocation{"", 0, where}, "empty label name");
      break;
    case Kind::kControlPoint:
      if (!ControlPointNumber(e.name)) {
        throw Error(ErrorLocation{"", 0, where}, "'" + e.name + "' is not a control point name");
      }
      break;
    case Kind::kWeighted: {
      if (e.operands.empty() || e.operands.size() != e.weights.size()) {
        throw Error(ErrorLocation{"", 0, where}, "a weighted combination needs terms");
      }
      double sum = 0.0;
      for (double w : e.weights) {
        if (!std::isfinite(w)) throw Error(ErrorLocation{"", 0, where}, "weight is not finite");
        sum += w;
      }
      // Affine combination: weights summing to 1 keep the point independent of the origin.
      if (std::abs(sum - 1.0) > 1e-6) {
        throw Error(ErrorLocation{"", 0, where},
                    "weights must sum to 1 (they sum to " + std::to_string(sum) + ")");
      }
      break;
    }
    case Kind::kOffsetInFrame:
      if (e.operands.size() != 4) {
        throw Error(ErrorLocation{"", 0, where}, "an offset needs a point and three frame points");
      }
      break;
  }
  if (!e.offset_m.allFinite()) throw Error(ErrorLocation{"", 0, where}, "offset is not finite");
  for (const auto& op : e.operands) CheckExpression(op, where, depth + 1);
}

void CollectControlPointRefs(const MocapPointExpression& e, std::vector<int>& out) {
  if (e.kind == MocapPointExpression::Kind::kControlPoint) {
    if (auto n = ControlPointNumber(e.name)) out.push_back(*n - 1);
  }
  for (const auto& op : e.operands) CollectControlPointRefs(op, out);
}

// Expression with label names resolved to indices and offsets converted to source units.
struct Compiled {
  MocapPointExpression::Kind kind;
  int index = -1;  // label index, or control point index (0-based)
  std::vector<Compiled> operands;
  std::vector<double> weights;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // source units
};

Compiled Compile(const MocapPointExpression& e, const MocapRecording& recording,
                 double metres_per_unit, const std::string& point, std::vector<int>* labels) {
  using Kind = MocapPointExpression::Kind;
  Compiled c;
  c.kind = e.kind;
  c.weights = e.weights;
  c.offset = e.offset_m / metres_per_unit;
  if (e.kind == Kind::kLabel || e.kind == Kind::kOffsetInJoint) {
    const auto index = recording.LabelIndex(e.name);
    if (!index) {
      throw Error(ErrorLocation{"", 0, "control point " + point},
                  "label '" + e.name + "' is not in " +
                      (recording.source.empty() ? std::string("the recording") : recording.source) +
                      " (" + std::to_string(recording.LabelCount()) +
                      " labels; see `mannequin inspect`)");
    }
    if (e.kind == Kind::kOffsetInJoint && !recording.HasOrientations()) {
      throw Error(ErrorLocation{"", 0, "control point " + point},
                  "a joint offset needs joint orientations, which only BVH provides");
    }
    c.index = *index;
    if (labels) labels->push_back(*index);
  } else if (e.kind == Kind::kControlPoint) {
    c.index = *ControlPointNumber(e.name) - 1;
  }
  for (const auto& op : e.operands) {
    c.operands.push_back(Compile(op, recording, metres_per_unit, point, labels));
  }
  return c;
}

struct FrameEvaluator {
  const MocapRecording& recording;
  const std::vector<Compiled>& points;
  double metres_per_unit;
  int frame = 0;
  std::array<int, kControlPointCount> state{};  // 0 not yet, 2 done
  std::array<std::optional<Eigen::Vector3d>, kControlPointCount> values;

  void Reset(int f) {
    frame = f;
    state.fill(0);
  }

  std::optional<Eigen::Vector3d> Point(int index) {
    if (state[index] == 0) {
      values[index] = Eval(points[index], index);
      state[index] = 2;
    }
    return values[index];
  }

  std::optional<Eigen::Vector3d> Eval(const Compiled& c, int point) {
    using Kind = MocapPointExpression::Kind;
    switch (c.kind) {
      case Kind::kLabel:
        if (recording.IsMissing(frame, c.index)) return std::nullopt;
        return recording.At(frame, c.index);
      case Kind::kControlPoint:
        return Point(c.index);
      case Kind::kOffsetInJoint: {
        if (recording.IsMissing(frame, c.index)) return std::nullopt;
        const auto& world_from_joint = recording.orientations[recording.Index(frame, c.index)];
        return Eigen::Vector3d(recording.At(frame, c.index) + world_from_joint * c.offset);
      }
      case Kind::kWeighted: {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < c.operands.size(); ++i) {
          const auto p = Eval(c.operands[i], point);
          if (!p) return std::nullopt;
          sum += c.weights[i] * *p;
        }
        return sum;
      }
      case Kind::kOffsetInFrame: {
        std::array<Eigen::Vector3d, 4> p;
        for (int i = 0; i < 4; ++i) {
          const auto q = Eval(c.operands[i], point);
          if (!q) return std::nullopt;
          p[i] = *q;
        }
        // SPEC 6.2 frame: e1 along P1->P2, e2 towards P3 orthogonal to e1, e3 = e1 x e2.
        const double tiny = 1e-6 / metres_per_unit;  // 1 micrometre: points coincide
        const Eigen::Vector3d d12 = p[2] - p[1];
        const Eigen::Vector3d d13 = p[3] - p[1];
        if (d12.norm() < tiny) Degenerate(point, "its first two frame points coincide");
        const Eigen::Vector3d e1 = d12.normalized();
        const Eigen::Vector3d perpendicular = d13 - d13.dot(e1) * e1;
        if (perpendicular.norm() < tiny) Degenerate(point, "its three frame points are collinear");
        const Eigen::Vector3d e2 = perpendicular.normalized();
        const Eigen::Vector3d e3 = e1.cross(e2);
        return Eigen::Vector3d(p[0] + c.offset.x() * e1 + c.offset.y() * e2 + c.offset.z() * e3);
      }
    }
    return std::nullopt;
  }

  [[noreturn]] void Degenerate(int point, const std::string& why) const {
    throw Error(ErrorLocation{recording.source, 0, "control point " + PointName(point)},
                "offset frame is degenerate at frame " + std::to_string(frame) + ": " + why);
  }
};

}  // namespace

void MocapJointMap::Check() const {
  axes.Check();
  if (metres_per_unit && !(*metres_per_unit > 0.0 && std::isfinite(*metres_per_unit))) {
    throw Error(ErrorLocation{name, 0, "units"}, "metres per unit must be positive and finite");
  }
  std::array<std::vector<int>, kControlPointCount> refs;
  for (int i = 0; i < kControlPointCount; ++i) {
    try {
      CheckExpression(points[i], "control point " + PointName(i), 0);
    } catch (const Error& e) {
      throw Error(ErrorLocation{name, 0, e.where().field}, e.problem());
    }
    CollectControlPointRefs(points[i], refs[i]);
  }
  // Depth-first search for cycles among control-point references.
  std::array<int, kControlPointCount> state{};  // 0 new, 1 on stack, 2 done
  std::function<void(int)> visit = [&](int i) {
    state[i] = 1;
    for (int j : refs[i]) {
      if (state[j] == 1) {
        throw Error(ErrorLocation{name, 0, "control point " + PointName(i)},
                    "refers back to itself through '" + PointName(j) + "'");
      }
      if (state[j] == 0) visit(j);
    }
    state[i] = 2;
  };
  for (int i = 0; i < kControlPointCount; ++i) {
    if (state[i] == 0) visit(i);
  }
}

int MocapControlPoints::MissingCount() const {
  int n = 0;
  for (auto m : missing) n += m ? 1 : 0;
  return n;
}

double SourceMetresPerUnit(const MocapJointMap& map, const MocapRecording& recording) {
  if (map.metres_per_unit) return *map.metres_per_unit;
  if (recording.metres_per_unit > 0.0) return recording.metres_per_unit;
  throw Error(ErrorLocation{map.name, 0, "units"},
              "the units of " + (recording.source.empty() ? recording.format : recording.source) +
                  " are not known (" + recording.format +
                  " does not declare them): declare them in the joint map, e.g. `units: cm` or "
                  "`units: {metres_per_unit: 0.05644}`");
}

std::vector<int> ReferencedLabels(const MocapJointMap& map, const MocapRecording& recording) {
  std::vector<int> labels;
  for (int i = 0; i < kControlPointCount; ++i) {
    Compile(map.points[i], recording, 1.0, PointName(i), &labels);
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  return labels;
}

MocapControlPoints ComputeMocapControlPoints(const MocapRecording& recording,
                                             const MocapJointMap& map,
                                             const std::vector<int>& frames) {
  map.Check();
  if (!map.format.empty() && !recording.format.empty() && map.format != recording.format) {
    throw Error(
        ErrorLocation{map.name, 0, "format"},
        "the map is for " + map.format + " files, " + recording.source + " is " + recording.format);
  }
  const double metres_per_unit = SourceMetresPerUnit(map, recording);
  std::vector<Compiled> compiled;
  for (int i = 0; i < kControlPointCount; ++i) {
    compiled.push_back(Compile(map.points[i], recording, metres_per_unit, PointName(i), nullptr));
  }
  const Eigen::Matrix3d scan_from_source = map.axes.ScanFromSource() * metres_per_unit;

  MocapControlPoints out;
  out.series.point_count = kControlPointCount;
  out.series.points.reserve(frames.size() * kControlPointCount);
  out.missing.reserve(frames.size() * kControlPointCount);
  out.source_frames = frames;
  FrameEvaluator evaluator{recording, compiled, metres_per_unit, 0, {}, {}};
  for (int frame : frames) {
    assert(frame >= 0 && frame < recording.frame_count);
    evaluator.Reset(frame);
    for (int i = 0; i < kControlPointCount; ++i) {
      const auto p = evaluator.Point(i);
      out.series.points.push_back(p ? Eigen::Vector3d(scan_from_source * *p)
                                    : Eigen::Vector3d::Zero());
      out.missing.push_back(p ? 0 : 1);
    }
  }
  return out;
}

void MocapConversionOptions::Check() const {
  gaps.Check();
  if (first_frame < 0 || (last_frame >= 0 && last_frame <= first_frame)) {
    throw Error(ErrorLocation{"", 0, "frames"}, "frame range must be A:B with 0 <= A < B");
  }
  if (stride < 1) throw Error(ErrorLocation{"", 0, "stride"}, "stride must be at least 1");
}

MocapConversion ConvertMocap(const MocapRecording& recording, const MocapJointMap& map,
                             const MocapConversionOptions& options) {
  options.Check();
  map.Check();
  const int last = options.last_frame < 0 ? recording.frame_count : options.last_frame;
  if (options.first_frame >= recording.frame_count || last > recording.frame_count) {
    throw Error(ErrorLocation{recording.source, 0, "frames"},
                "frame range " + std::to_string(options.first_frame) + ":" + std::to_string(last) +
                    " is outside the recording's " + std::to_string(recording.frame_count) +
                    " frames (0-based, end exclusive)");
  }
  const MocapRecording slice = SliceFrames(recording, options.first_frame, last);
  const std::vector<int> labels = ReferencedLabels(map, slice);
  GapResult gaps = ApplyGapPolicy(slice, labels, options.gaps);
  std::vector<int> frames;
  for (int f = 0; f < gaps.recording.frame_count; f += options.stride) frames.push_back(f);
  MocapConversion out;
  out.points = ComputeMocapControlPoints(gaps.recording, map, frames);
  for (int& f : out.points.source_frames) f = gaps.kept_frames[f] + options.first_frame;
  // Dropped frames break the even spacing; the nominal rate is still the best there is.
  out.points.series.rate_hz = recording.rate_hz / options.stride;
  out.gaps = std::move(gaps.statistics);
  return out;
}

}  // namespace mannequin
