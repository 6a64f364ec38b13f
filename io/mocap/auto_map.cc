#include "io/mocap/auto_map.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.h"
#include "core/units.h"

namespace mannequin {
namespace {

using Tokens = std::vector<std::string>;

bool Has(const Tokens& tokens, std::string_view word) {
  return std::find(tokens.begin(), tokens.end(), word) != tokens.end();
}

// "lowerarm" -> "lower" "arm", "lknee" -> "l" "knee": compounds some rigs write as one word.
void Push(Tokens& tokens, std::string word) {
  if (word.empty()) return;
  static const std::array<std::string_view, 4> prefixes = {"lower", "upper", "up", "fore"};
  static const std::array<std::string_view, 16> parts = {
      "arm",  "leg",  "knee",  "elbow",   "hip",  "ankle",    "wrist", "shoulder",
      "hand", "foot", "thigh", "forearm", "calf", "clavicle", "shin",  "upleg"};
  auto is_part = [&](std::string_view w) {
    return std::find(parts.begin(), parts.end(), w) != parts.end();
  };
  if ((word[0] == 'l' || word[0] == 'r') && word.size() > 3 && is_part(word.substr(1))) {
    tokens.emplace_back(1, word[0]);
    word.erase(0, 1);
  }
  for (std::string_view prefix : prefixes) {
    if (word.size() > prefix.size() && word.rfind(prefix, 0) == 0 && prefix != "fore" &&
        is_part(word.substr(prefix.size()))) {
      tokens.emplace_back(prefix);
      word.erase(0, prefix.size());
      break;
    }
  }
  tokens.push_back(std::move(word));
}

// Lower-case words of a joint name without its namespace ("mixamorig:LeftUpLeg" -> left up
// leg, "UpperArm_L" -> upper arm l, "Bip01 L Calf" -> bip l calf, "LHipJoint" -> l hip joint).
Tokens NameTokens(std::string_view name) {
  const std::size_t cut = name.find_last_of(":|");
  if (cut != std::string_view::npos) name.remove_prefix(cut + 1);
  Tokens tokens;
  std::string word;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalpha(c)) {
      Push(tokens, std::move(word));
      word.clear();
      continue;
    }
    if (std::isupper(c) && !word.empty()) {
      const bool after_lower = std::islower(static_cast<unsigned char>(name[i - 1]));
      const bool before_lower =
          i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
      if (after_lower || before_lower) {
        Push(tokens, std::move(word));
        word.clear();
      }
    }
    word += static_cast<char>(std::tolower(c));
  }
  Push(tokens, std::move(word));
  return tokens;
}

// 0 right, 1 left (kSides order), nullopt when the name says neither or both.
std::optional<int> SideOf(const Tokens& tokens) {
  const bool left = Has(tokens, "left") || Has(tokens, "l");
  const bool right = Has(tokens, "right") || Has(tokens, "r");
  if (left == right) return std::nullopt;
  return left ? 1 : 0;
}

// Helper, roll and end joints that share a limb's name but are not its joint.
bool IsHelper(const Tokens& tokens) {
  for (std::string_view w :
       {"twist",  "roll",  "end",  "nub",   "site",     "ik",  "fk",  "ctrl", "pole",   "target",
        "helper", "share", "null", "dummy", "effector", "tip", "top", "bend", "offset", "aux"}) {
    if (Has(tokens, w)) return true;
  }
  return false;
}

bool IsKnee(const Tokens& t) {
  if (IsHelper(t) || Has(t, "foot") || Has(t, "ankle") || Has(t, "toe") || Has(t, "thigh")) {
    return false;
  }
  if (Has(t, "knee") || Has(t, "calf") || Has(t, "shin")) return true;
  return Has(t, "leg") && !Has(t, "up") && !Has(t, "upper");
}

bool IsElbow(const Tokens& t) {
  if (IsHelper(t) || Has(t, "hand") || Has(t, "wrist") || Has(t, "up") || Has(t, "upper")) {
    return false;
  }
  return Has(t, "elbow") || Has(t, "forearm") ||
         (Has(t, "arm") && (Has(t, "fore") || Has(t, "lower")));
}

bool IsHead(const Tokens& t) { return !IsHelper(t) && Has(t, "head") && !Has(t, "neck"); }

// The hierarchy of a BVH recording at its first frame.
class Skeleton {
 public:
  explicit Skeleton(const MocapRecording& recording) : recording_(recording) {
    for (const std::string& label : recording.labels) tokens_.push_back(NameTokens(label));
    children_.resize(recording.labels.size());
    for (int i = 0; i < Count(); ++i) {
      if (Parent(i) >= 0) children_[Parent(i)].push_back(i);
    }
  }
  int Count() const { return recording_.LabelCount(); }
  int Parent(int i) const { return recording_.parents[i]; }
  const Tokens& TokensOf(int i) const { return tokens_[i]; }
  const std::string& Name(int i) const { return recording_.labels[i]; }
  Eigen::Vector3d Position(int i) const { return recording_.At(0, i); }
  Eigen::Matrix3d WorldFromJoint(int i) const {
    return recording_.orientations[recording_.Index(0, i)].toRotationMatrix();
  }
  int Depth(int i) const {
    int depth = 0;
    for (int j = Parent(i); j >= 0; j = Parent(j)) ++depth;
    return depth;
  }
  bool Coincide(int a, int b) const {
    return (Position(a) - Position(b)).norm() <= 1e-9 * (1.0 + Position(a).norm());
  }

  // The shallowest joint of `side` (or any side when nullopt) that `is` accepts, or -1.
  template <typename Predicate>
  int Find(Predicate is, std::optional<int> side) const {
    int best = -1;
    for (int i = 0; i < Count(); ++i) {
      if (!is(tokens_[i]) || (side && SideOf(tokens_[i]) != side)) continue;
      if (best < 0 || Depth(i) < Depth(best)) best = i;
    }
    return best;
  }

  // The joint a limb segment starts at: `joint`'s first ancestor off its position and not a
  // helper joint.
  int Proximal(int joint) const {
    int j = Parent(joint);
    while (j >= 0 && Parent(j) >= 0 && (Coincide(j, joint) || IsHelper(tokens_[j]))) j = Parent(j);
    return j;
  }

  // The joint a limb segment from `joint` ends at: the child named like one of `words`, else
  // the first child that is no helper; past children at `joint`'s own position.
  int Distal(int joint, std::initializer_list<std::string_view> words) const {
    int current = joint;
    for (int guard = 0; guard < 8; ++guard) {
      int chosen = -1;
      for (int c : children_[current]) {
        for (std::string_view w : words) {
          if (chosen < 0 && Has(tokens_[c], w)) chosen = c;
        }
      }
      for (int c : children_[current]) {
        if (chosen < 0 && !IsHelper(tokens_[c])) chosen = c;
      }
      if (chosen < 0 && !children_[current].empty()) chosen = children_[current].front();
      if (chosen < 0) return -1;
      if (!Coincide(chosen, joint)) return chosen;
      current = chosen;
    }
    return -1;
  }

  int CommonAncestor(int a, int b) const {
    std::vector<int> path;
    for (int j = a; j >= 0; j = Parent(j)) path.push_back(j);
    for (int j = b; j >= 0; j = Parent(j)) {
      if (std::find(path.begin(), path.end(), j) != path.end()) return j;
    }
    return -1;
  }

 private:
  const MocapRecording& recording_;
  std::vector<Tokens> tokens_;
  std::vector<std::vector<int>> children_;
};

// The joints a humanoid's control points come from; sides in kSides order (right, left).
struct HumanoidJoints {
  std::array<int, 2> hip{-1, -1}, knee{-1, -1}, ankle{-1, -1};
  std::array<int, 2> shoulder{-1, -1}, elbow{-1, -1}, wrist{-1, -1};
  int head = -1, neck = -1, pelvis = -1, upper_torso = -1;
};

// "left knee (a joint named like LeftLeg, LeftKnee, LowerLeg_L, calf_l)" for messages.
std::string Wanted(const char* what, int side) {
  const std::string s(SideWord(SideAt(side)));
  const std::string S = side ? "Left" : "Right";
  const std::string x = side ? "L" : "R";
  const std::string lo = side ? "l" : "r";
  if (std::string(what) == "knee") {
    return s + " knee (a joint named like " + S + "Leg, " + S + "Knee, LowerLeg_" + x + ", calf_" +
           lo + ")";
  }
  return s + " elbow (a joint named like " + S + "ForeArm, " + S + "Elbow, LowerArm_" + x +
         ", lowerarm_" + lo + ")";
}

HumanoidJoints Recognise(const Skeleton& skeleton, const std::string& source) {
  HumanoidJoints h;
  std::vector<std::string> missing;
  for (int side = 0; side < 2; ++side) {
    h.knee[side] = skeleton.Find(IsKnee, side);
    h.elbow[side] = skeleton.Find(IsElbow, side);
    if (h.knee[side] < 0) missing.push_back(Wanted("knee", side));
    if (h.elbow[side] < 0) missing.push_back(Wanted("elbow", side));
  }
  h.head = skeleton.Find(IsHead, std::nullopt);
  if (h.head < 0) missing.push_back("head (a joint named like Head)");
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : "; ") + m;
    std::string names;
    for (int i = 0; i < std::min(skeleton.Count(), 12); ++i) {
      names += (i ? ", " : "") + skeleton.Name(i);
    }
    if (skeleton.Count() > 12) names += ", ...";
    throw Error(ErrorLocation{source, 0, "--map auto"},
                "not a humanoid skeleton: no " + list + " among its " +
                    std::to_string(skeleton.Count()) + " joints (" + names +
                    "); write a joint map for it (docs/real_data.md)");
  }
  for (int side = 0; side < 2; ++side) {
    h.hip[side] = skeleton.Proximal(h.knee[side]);
    h.ankle[side] = skeleton.Distal(h.knee[side], {"foot", "ankle"});
    h.shoulder[side] = skeleton.Proximal(h.elbow[side]);
    h.wrist[side] = skeleton.Distal(h.elbow[side], {"hand", "wrist"});
  }
  h.pelvis = skeleton.CommonAncestor(h.hip[0], h.hip[1]);
  h.upper_torso = skeleton.CommonAncestor(h.shoulder[0], h.shoulder[1]);
  for (int j : {h.hip[0], h.hip[1], h.ankle[0], h.ankle[1], h.shoulder[0], h.shoulder[1],
                h.wrist[0], h.wrist[1], h.pelvis, h.upper_torso}) {
    if (j < 0) {
      throw Error(ErrorLocation{source, 0, "--map auto"},
                  "not a humanoid skeleton: its knees and elbows are not inside limbs (a limb "
                  "needs a joint above and below its knee or elbow, under one pelvis and chest)");
    }
  }
  return h;
}

// The neck control point is the head/torso junction, some way up the neck above the
// shoulders (the fixture mannequin's is 0.07 m above them). Skeletons put their neck joints
// anywhere from the upper back to the skull: the lowest joint of the chain from the upper
// torso to the head that stands at least 0.04 m above the shoulders, else the head joint.
int NeckJoint(const Skeleton& s, const HumanoidJoints& h, double metres_per_unit) {
  const Eigen::Vector3d mid_hip = 0.5 * (s.Position(h.hip[0]) + s.Position(h.hip[1]));
  const Eigen::Vector3d up = (s.Position(h.head) - mid_hip).normalized();
  const Eigen::Vector3d mid_shoulder =
      0.5 * (s.Position(h.shoulder[0]) + s.Position(h.shoulder[1]));
  std::vector<int> chain;  // head first, down to the upper torso (or the root)
  for (int j = h.head; j >= 0; j = s.Parent(j)) {
    chain.push_back(j);
    if (j == h.upper_torso) break;
  }
  int neck = h.head;
  for (int j : chain) {
    if ((s.Position(j) - mid_shoulder).dot(up) * metres_per_unit >= 0.04) neck = j;
  }
  return neck;
}

MocapPointExpression Label(const std::string& name) {
  MocapPointExpression e;
  e.name = name;
  return e;
}

MocapPointExpression InJoint(const Skeleton& skeleton, int joint, const Eigen::Vector3d& point,
                             double metres_per_unit) {
  MocapPointExpression e;
  e.kind = MocapPointExpression::Kind::kOffsetInJoint;
  e.name = skeleton.Name(joint);
  e.offset_m = metres_per_unit *
               (skeleton.WorldFromJoint(joint).transpose() * (point - skeleton.Position(joint)));
  return e;
}

// The subject's own axes at the first frame, from its trunk and hips (any pose but lying).
struct BodyAxes {
  Eigen::Vector3d front, left, up;
};

BodyAxes AxesOf(const Skeleton& s, const HumanoidJoints& h, const std::string& source) {
  const Eigen::Vector3d mid_hip = 0.5 * (s.Position(h.hip[0]) + s.Position(h.hip[1]));
  BodyAxes axes;
  axes.up = s.Position(h.head) - mid_hip;
  axes.left = s.Position(h.hip[1]) - s.Position(h.hip[0]);
  axes.left -= axes.left.dot(axes.up.normalized()) * axes.up.normalized();
  if (axes.up.norm() == 0.0 || axes.left.norm() < 1e-6 * axes.up.norm()) {
    throw Error(ErrorLocation{source, 0, "--map auto"},
                "the hips (" + s.Name(h.hip[0]) + ", " + s.Name(h.hip[1]) + ") and head (" +
                    s.Name(h.head) + ") do not span the body's axes in the first frame");
  }
  axes.up.normalize();
  axes.left.normalize();
  axes.front = axes.left.cross(axes.up);
  return axes;
}

// The middle of a group's two end joints plus 0.10 m across its line (frontal, or up when
// the line points forward), fixed in `joint` (the BVH joint that rotates the group).
MocapPointExpression OffsetPoint(const Skeleton& s, int joint, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b, const BodyAxes& axes,
                                 double metres_per_unit) {
  const Eigen::Vector3d line = (b - a).normalized();
  Eigen::Vector3d across = axes.front - axes.front.dot(line) * line;
  if (across.norm() < 0.3) across = axes.up - axes.up.dot(line) * line;
  const Eigen::Vector3d point = 0.5 * (a + b) + (0.10 / metres_per_unit) * across.normalized();
  return InJoint(s, joint, point, metres_per_unit);
}

// Shanks, thighs (averaged over the sides) and hips to the head joint (source units).
double LegAndTrunkLength(const Skeleton& s, const HumanoidJoints& h) {
  double legs = 0.0;
  for (int side = 0; side < 2; ++side) {
    legs += 0.5 * ((s.Position(h.hip[side]) - s.Position(h.knee[side])).norm() +
                   (s.Position(h.knee[side]) - s.Position(h.ankle[side])).norm());
  }
  const Eigen::Vector3d mid_hip = 0.5 * (s.Position(h.hip[0]) + s.Position(h.hip[1]));
  return legs + (s.Position(h.head) - mid_hip).norm();
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

void SetPoints(MocapJointMap& map, const Skeleton& s, const HumanoidJoints& h, const BodyAxes& axes,
               double mpu) {
  // Control point j + 1 is joint j; a group's offset point is its third control point.
  auto joint = [&](int j) -> MocapPointExpression& { return map.points[j]; };
  auto offset_point = [&](int group) -> MocapPointExpression& {
    return map.points[kGroups[group].control_points[2] - 1];
  };
  for (int side = 0; side < kSideCount; ++side) {
    joint(kHipJoints[side]) = Label(s.Name(h.hip[side]));
    joint(kKneeJoints[side]) = Label(s.Name(h.knee[side]));
    joint(kAnkleJoints[side]) = Label(s.Name(h.ankle[side]));
    joint(kShoulderJoints[side]) = Label(s.Name(h.shoulder[side]));
    joint(kElbowJoints[side]) = Label(s.Name(h.elbow[side]));
    joint(kWristJoints[side]) = Label(s.Name(h.wrist[side]));
    const auto position = [&](const std::array<int, 2>& j) { return s.Position(j[side]); };
    offset_point(SidedGroup("upper_leg", side)) =
        OffsetPoint(s, h.hip[side], position(h.hip), position(h.knee), axes, mpu);
    offset_point(SidedGroup("lower_leg", side)) =
        OffsetPoint(s, h.knee[side], position(h.knee), position(h.ankle), axes, mpu);
    offset_point(SidedGroup("upper_arm", side)) =
        OffsetPoint(s, h.shoulder[side], position(h.shoulder), position(h.elbow), axes, mpu);
    offset_point(SidedGroup("lower_arm", side)) =
        OffsetPoint(s, h.elbow[side], position(h.elbow), position(h.wrist), axes, mpu);
  }
  joint(kNeckJoint) = Label(s.Name(h.neck));
  // pelvis_torso is the lumbar junction, above the hip centres: the pelvis joint when it is
  // (CMU, Mixamo), else 0.09 m above the hips' middle, fixed in the pelvis.
  const Eigen::Vector3d mid_hip = 0.5 * (s.Position(h.hip[0]) + s.Position(h.hip[1]));
  Eigen::Vector3d pelvis_torso = s.Position(h.pelvis);
  if ((pelvis_torso - mid_hip).dot(axes.up) * mpu >= 0.04) {
    joint(kPelvisTorsoJoint) = Label(s.Name(h.pelvis));
  } else {
    pelvis_torso = mid_hip + (0.09 / mpu) * axes.up;
    joint(kPelvisTorsoJoint) = InJoint(s, h.pelvis, pelvis_torso, mpu);
  }
  offset_point(kPelvisGroup) =
      OffsetPoint(s, h.pelvis, s.Position(h.hip[0]), s.Position(h.hip[1]), axes, mpu);
  offset_point(kTorsoGroup) =
      OffsetPoint(s, h.upper_torso, pelvis_torso, s.Position(h.neck), axes, mpu);
}

}  // namespace

GuessedUnits GuessBvhUnits(double leg_and_trunk_length_in_units) {
  // An adult's shank + thigh + hips-to-head-joint is some 1.45 m (the head joint sits
  // between the neck's base and the skull's, by rig).
  const double adult_m = 1.45;
  // The candidates: units of the one table (core/units.h) and CMU's own.
  static const std::array<GuessedUnits, 5> units = {{{"m", *MetresPerLengthUnit("m")},
                                                     {"cm", *MetresPerLengthUnit("cm")},
                                                     {"mm", *MetresPerLengthUnit("mm")},
                                                     {"in", *MetresPerLengthUnit("in")},
                                                     {"CMU units (1/0.45 in)", 0.05644}}};
  GuessedUnits best = units[0];
  double best_error = std::numeric_limits<double>::infinity();
  for (const GuessedUnits& u : units) {
    const double error =
        std::abs(std::log(leg_and_trunk_length_in_units * u.metres_per_unit / adult_m));
    if (error < best_error) {
      best_error = error;
      best = u;
    }
  }
  return best;
}

MocapJointMap AutoJointMap(const MocapRecording& recording, std::vector<std::string>* warnings) {
  const std::string source = recording.source.empty() ? "recording" : recording.source;
  if (recording.format != "bvh" || recording.parents.size() != recording.labels.size() ||
      !recording.HasOrientations()) {
    throw Error(ErrorLocation{source, 0, "--map auto"},
                "recognises BVH skeletons only; for " + recording.format +
                    " markers give a map (e.g. --map plugin-gait-markers)");
  }
  if (recording.frame_count < 1) {
    throw Error(ErrorLocation{source, 0, "--map auto"}, "the file holds no frame");
  }
  const Skeleton skeleton(recording);
  HumanoidJoints joints = Recognise(skeleton, source);
  const BodyAxes axes = AxesOf(skeleton, joints, source);
  const double length = LegAndTrunkLength(skeleton, joints);
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw Error(ErrorLocation{source, 0, "--map auto"},
                "the legs and trunk have no length in the first frame");
  }
  MocapJointMap map;
  map.name = source + " (--map auto)";
  map.format = "bvh";
  map.marker_set =
      "humanoid skeleton recognised by joint names (knee '" + skeleton.Name(joints.knee[1]) + "')";
  double mpu = recording.metres_per_unit;
  if (!(mpu > 0.0)) {
    const GuessedUnits guess = GuessBvhUnits(length);
    mpu = guess.metres_per_unit;
    map.metres_per_unit = mpu;
    if (warnings) {
      warnings->push_back(source + ": units: the file states none; guessed " + guess.name +
                          " from the skeleton (legs and trunk " + Format("%.4g", length) +
                          " units = " + Format("%.2f", length * mpu) +
                          " m); give --units when that is wrong");
    }
  }
  joints.neck = NeckJoint(skeleton, joints, mpu);
  SetPoints(map, skeleton, joints, axes, mpu);
  map.Check();
  return map;
}

}  // namespace mannequin
