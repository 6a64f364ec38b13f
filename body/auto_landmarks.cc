#include "body/auto_landmarks.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "body/body_model.h"
#include "body/edge_loops.h"
#include "body/plane_cut.h"
#include "core/error.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

// Drillis & Contini (1966) via Winter (2009) fig. 4.1, fractions of stature H.
constexpr double kUpperArm = 0.186, kForearm = 0.146, kHand = 0.108;
constexpr double kThigh = 0.245, kLeg = 0.246;
constexpr double kAnkleHeight = 0.039, kShoulderHeight = 0.818, kHipHeight = 0.530;
constexpr double kShoulderHalfWidth = 0.259 / 2, kChinHeight = 0.870;
// The neck's base: where its section has grown by a fifth over the narrowest.
constexpr double kNeckBaseGrowth = 1.2;

std::string Cm(double metres) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << metres * 100.0 << " cm";
  return s.str();
}

// One connected piece of a plane's intersection with the mesh.
struct Section {
  Vector3d centroid = Vector3d::Zero();
  double length = 0.0;
  std::vector<std::pair<Vector3d, Vector3d>> sides;
};

// Cuts the (unchanged) mesh by planes; only the polygons that straddle a plane are analysed.
class Slicer {
 public:
  explicit Slicer(const Mesh& mesh) : mesh_(mesh), distance_(mesh.nodes.size()) {}

  std::vector<Section> Slice(const Plane& plane) {
    for (std::size_t v = 0; v < mesh_.nodes.size(); ++v)
      distance_[v] = plane.SignedDistance(mesh_.nodes[v]);
    std::vector<int> piece;
    for (int pi = 0; pi < static_cast<int>(mesh_.polygons.size()); ++pi) {
      const Polygon& p = mesh_.polygons[pi];
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int k = 0; k < p.size; ++k) {
        lo = std::min(lo, distance_[p.nodes[k]]);
        hi = std::max(hi, distance_[p.nodes[k]]);
      }
      if (lo < 0.0 && hi > 0.0) piece.push_back(pi);
    }
    PlaneCutOptions options;
    options.snap_tolerance = 0.0;
    const CutAnalysis analysis = AnalyseCut(mesh_, piece, CutSurface::FromPlane(plane), options);
    std::vector<Section> out(analysis.sections.size());
    for (std::size_t s = 0; s < out.size(); ++s) {
      out[s].centroid = analysis.sections[s].centroid;
      out[s].length = analysis.sections[s].length;
      for (const auto& [a, b] : analysis.sections[s].sides) {
        out[s].sides.emplace_back(analysis.points[a].position, analysis.points[b].position);
      }
    }
    return out;
  }

 private:
  Mesh mesh_;  // a copy: AnalyseCut may snap nodes (not with tolerance 0, but it takes Mesh&)
  std::vector<double> distance_;
};

// Whether `p` (on the plane with unit `normal`) lies inside the section: ray crossings.
bool Encloses(const Section& section, const Vector3d& p, const Vector3d& normal) {
  const Vector3d u = normal.unitOrthogonal(), w = normal.cross(u);
  int crossings = 0;
  for (const auto& [a, b] : section.sides) {
    const double au = u.dot(a - p), aw = w.dot(a - p), bu = u.dot(b - p), bw = w.dot(b - p);
    if ((aw > 0.0) == (bw > 0.0)) continue;
    if (au + (bu - au) * (-aw) / (bw - aw) > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

// The section that encloses `p`, else the one whose centroid is nearest; -1 if none.
int SectionAt(const std::vector<Section>& sections, const Vector3d& p, const Vector3d& normal) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  bool best_in = false;
  for (int s = 0; s < static_cast<int>(sections.size()); ++s) {
    const bool in = Encloses(sections[s], p, normal);
    const double d = (sections[s].centroid - p).norm();
    if (best < 0 || (in && !best_in) || (in == best_in && d < best_d)) {
      best = s;
      best_d = d;
      best_in = in;
    }
  }
  return best;
}

struct Station {
  Vector3d point = Vector3d::Zero();  // where the plane was put
  Vector3d normal = Vector3d::UnitZ();
  Vector3d centroid = Vector3d::Zero();
  double length = 0.0;
  double along = 0.0;  // distance from the start of the track
  double back = 0.0;   // legs: the section's rearmost point (least scan x)
};

// The rearmost point of a section (least scan x): the back of a leg.
double Back(const Section& section) {
  double back = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : section.sides) back = std::min({back, a.x(), b.x()});
  return back;
}

class Estimator {
 public:
  Estimator(const Mesh& mesh, const AutoLandmarkOptions& options)
      : mesh_(mesh), slicer_(mesh), options_(options) {}

  AutoLandmarks Run() {
    MeasureBox();
    TrackLegs();
    for (int side = 0; side < 2; ++side) TrackArm(side);
    PlaceLegJoints();
    PlaceTrunkJoints();
    for (int side = 0; side < 2; ++side) PlaceArmJoints(side);
    const double worst = std::max(out_.arm_elevation_deg[0], out_.arm_elevation_deg[1]);
    out_.posture = worst < 20.0 ? "T-pose" : "A-pose";
    out_.notes.insert(out_.notes.begin(),
                      "automatic landmarks: " + out_.posture + ", stature " + Cm(height_) +
                          ", crotch at " + Cm(out_.crotch.z() - floor_) + ", arms " +
                          Degrees(out_.arm_elevation_deg[0]) + " (right) and " +
                          Degrees(out_.arm_elevation_deg[1]) + " (left) below horizontal");
    return std::move(out_);
  }

 private:
  static std::string Degrees(double d) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(1);
    s << d << " deg";
    return s.str();
  }

  double Step() const { return options_.step_fraction * height_; }
  void Set(int joint, const Vector3d& p) { out_.landmarks.centres[joint] = p; }

  void MeasureBox() {
    Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    Vector3d sum = Vector3d::Zero();
    for (const Vector3d& p : mesh_.nodes) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      sum += p;
    }
    floor_ = lo.z();
    height_ = hi.z() - lo.z();
    out_.stature = height_;
    if (!(height_ >= 0.3 && height_ <= 3.0)) {
      std::ostringstream tall;
      tall.precision(4);
      tall << height_;
      throw Error("landmarks: the mesh is " + tall.str() +
                  " m tall in the units and up axis used; a standing body is 0.3-3 m (check "
                  "--units and --up)");
    }
    centre_ = sum / static_cast<double>(mesh_.nodes.size());
    top_ = hi.z();
    // The median plane: middle of the lateral extent of the lower half (the legs), which is
    // not moved by an arm held differently from the other.
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
    for (const Vector3d& p : mesh_.nodes) {
      if (p.z() > floor_ + 0.4 * height_) continue;
      ylo = std::min(ylo, p.y());
      yhi = std::max(yhi, p.y());
    }
    median_y_ = 0.5 * (ylo + yhi);
  }

  std::vector<Section> Horizontal(double z) {
    return slicer_.Slice(Plane{Vector3d(0, 0, z), Vector3d::UnitZ()});
  }

  // Legs: horizontal sections from just above the feet, one per leg, followed upwards by
  // continuity of their centroids until both legs are the same section (the crotch).
  void TrackLegs() {
    const double z_start = floor_ + 0.05 * height_;
    std::vector<Section> first = Horizontal(z_start);
    std::array<int, 2> pick{-1, -1};
    for (int s = 0; s < static_cast<int>(first.size()); ++s) {
      const int side = first[s].centroid.y() < median_y_ ? 0 : 1;
      if (pick[side] < 0 || first[s].length > first[pick[side]].length) pick[side] = s;
    }
    if (pick[0] < 0 || pick[1] < 0) {
      throw Error("landmarks: no two legs at " + Cm(0.05 * height_) +
                  " above the floor (is this a standing body, feet apart, with --up right?)");
    }
    std::array<Vector3d, 2> at{first[pick[0]].centroid, first[pick[1]].centroid};
    for (int side = 0; side < 2; ++side) {
      legs_[side].push_back({at[side], Vector3d::UnitZ(), at[side], first[pick[side]].length, 0,
                             Back(first[pick[side]])});
    }
    double z_separate = z_start, z_merged = std::numeric_limits<double>::quiet_NaN();
    for (double z = z_start + Step(); z < floor_ + 0.75 * height_; z += Step()) {
      const std::vector<Section> sections = Horizontal(z);
      std::array<int, 2> s{};
      for (int side = 0; side < 2; ++side) {
        s[side] = SectionAt(sections, Vector3d(at[side].x(), at[side].y(), z), Vector3d::UnitZ());
      }
      if (s[0] < 0 || s[0] == s[1]) {
        z_merged = z;
        break;
      }
      for (int side = 0; side < 2; ++side) {
        at[side] = sections[s[side]].centroid;
        legs_[side].push_back({at[side], Vector3d::UnitZ(), at[side], sections[s[side]].length,
                               z - z_start, Back(sections[s[side]])});
      }
      z_separate = z;
    }
    if (std::isnan(z_merged)) {
      throw Error("landmarks: the legs do not meet below 75% of the height (no crotch found)");
    }
    // Bisection for the crotch height to 0.1% of the step.
    for (int i = 0; i < 10; ++i) {
      const double z = 0.5 * (z_separate + z_merged);
      const std::vector<Section> sections = Horizontal(z);
      std::array<int, 2> s{};
      for (int side = 0; side < 2; ++side) {
        s[side] = SectionAt(sections, Vector3d(at[side].x(), at[side].y(), z), Vector3d::UnitZ());
      }
      (s[0] >= 0 && s[0] != s[1] ? z_separate : z_merged) = z;
    }
    out_.crotch = Vector3d(0.5 * (at[0].x() + at[1].x()), 0.5 * (at[0].y() + at[1].y()),
                           0.5 * (z_separate + z_merged));
    const double crotch_fraction = (out_.crotch.z() - floor_) / height_;
    if (crotch_fraction < 0.3) {
      throw Error("landmarks: the legs meet at " + Cm(out_.crotch.z() - floor_) +
                  ", below 30% of the height: not a standing body with separate legs");
    }
  }

  // Arm `side`: sections perpendicular to the arm from the fingertip inwards, along the track
  // of their centroids, until the arm's section joins the torso's.
  void TrackArm(int side) {
    const double lateral = side == 0 ? -1.0 : 1.0;
    Vector3d tip = mesh_.nodes.front();
    for (const Vector3d& p : mesh_.nodes) {
      if (lateral * p.y() > lateral * tip.y()) tip = p;
    }
    const char* name = side == 0 ? "right" : "left";
    if (lateral * (tip.y() - median_y_) < 0.25 * height_) {
      throw Error(std::string("landmarks: the ") + name + " hand reaches only " +
                  Cm(lateral * (tip.y() - median_y_)) +
                  " from the median plane; the arms must be held away from the body (T- or "
                  "A-pose)");
    }
    const Vector3d shoulder_guess(centre_.x(), median_y_ + lateral * kShoulderHalfWidth * height_,
                                  floor_ + kShoulderHeight * height_);
    Vector3d inward = (shoulder_guess - tip).normalized();
    std::vector<Station>& track = arms_[side];
    Vector3d point = tip + 0.04 * height_ * inward;
    const double reach = (shoulder_guess - tip).norm() + 0.1 * height_;
    const int window = std::max(3, static_cast<int>(0.06 / options_.step_fraction));
    double upper_arm = std::numeric_limits<double>::infinity();
    for (double along = 0.04 * height_; along < reach; along += Step()) {
      const Vector3d normal = -inward;  // towards the hand: the distal side
      const std::vector<Section> sections = slicer_.Slice(Plane{point, normal});
      const int s = SectionAt(sections, point, normal);
      if (s < 0) break;
      const Section& section = sections[s];
      // The armpit: the section jumps (more than 1.8 x the median of the last 6 cm: the
      // plane has reached the torso), grows past 1.7 x the upper arm's girth (the least such
      // median since a quarter of the stature from the fingertip, beyond hand and forearm),
      // or no longer encloses the track.
      if (along > 1.6 * kHand * height_ && track.size() >= 5) {
        std::vector<double> recent;
        for (std::size_t k = track.size() - std::min<std::size_t>(track.size(), window);
             k < track.size(); ++k) {
          recent.push_back(track[k].length);
        }
        std::nth_element(recent.begin(), recent.begin() + recent.size() / 2, recent.end());
        const double median = recent[recent.size() / 2];
        if (along > 0.25 * height_) upper_arm = std::min(upper_arm, median);
        if (section.length > 1.8 * median || section.length > 1.7 * upper_arm ||
            !Encloses(section, point, normal)) {
          break;
        }
      }
      track.push_back({point, normal, section.centroid, section.length, along});
      // Direction from the centroids of the last stations (once the forearm is reached).
      if (track.size() > static_cast<std::size_t>(window)) {
        const Vector3d d = track.back().centroid - track[track.size() - 1 - window].centroid;
        if (d.norm() > 1e-9) inward = d.normalized();
      }
      point = section.centroid + Step() * inward;
    }
    if (track.size() < 10 || track.back().along < 0.25 * height_) {
      throw Error(std::string("landmarks: the ") + name +
                  " arm could not be followed from the hand to the torso (is it apart from the "
                  "body?)");
    }
    const Vector3d arm = (track.front().centroid - track.back().centroid).normalized();
    out_.arm_elevation_deg[side] =
        std::asin(std::clamp(-arm.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  }

  // The station of `track` nearest `along`.
  static const Station& StationAt(const std::vector<Station>& track, double along) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < track.size(); ++k) {
      if (std::abs(track[k].along - along) < std::abs(track[best].along - along)) best = k;
    }
    return track[best];
  }

  // The narrowest station with `along` in [lo, hi].
  static const Station& Narrowest(const std::vector<Station>& track, double lo, double hi) {
    const Station* best = &StationAt(track, lo);
    for (const Station& s : track) {
      if (s.along >= lo && s.along <= hi && s.length < best->length) best = &s;
    }
    return *best;
  }

  // The knee from a standing leg's shape. Its girth rises from the ankle to the calf's belly and
  // narrows below the knee, where the calf's muscle gives way to the tibia's head and the patellar
  // tendon (the leg's waist); above, the back of the leg comes forward to the deepest point of the
  // popliteal fossa, between the hamstring tendons over the femoral condyles (the gastrocnemius
  // heads fill the fossa's lower half), then goes back over the hamstrings. The joint lies
  // between the two: the knee at their middle. Measured (2026-12-23): waist and hollow at 0.238 H
  // and 0.304 H on MakeHuman (its skeleton's knee 0.268 H), 0.250 H and 0.310 H on the SMPL man,
  // 0.262 H and 0.322 H on male_base_mesh.glb (its skeleton's knee 0.302 H); the share of thigh +
  // leg put these knees at 0.278 H and 0.274 H. Returns the knee's height, nullopt when the leg has
  // no such waist or hollow (a leg of even girth) or their middle lies outside 35-65 % of ankle to
  // hip.
  std::optional<double> KneeFromShape(const std::vector<Station>& leg, double ankle_z,
                                      double hip_z) const {
    const double h = height_, window = 0.02 * h;
    std::vector<double> girth(leg.size());
    for (std::size_t k = 0; k < leg.size(); ++k) {
      const std::size_t lo = k == 0 ? 0 : k - 1, hi = std::min(k + 1, leg.size() - 1);
      girth[k] = (leg[lo].length + leg[k].length + leg[hi].length) / 3.0;
    }
    // Whether station k's girth is the greatest (sign +1) or least (-1) within the window.
    auto extreme = [&](std::size_t k, double sign) {
      for (std::size_t i = 0; i < leg.size(); ++i) {
        if (i != k && std::abs(leg[i].centroid.z() - leg[k].centroid.z()) <= window &&
            sign * (girth[i] - girth[k]) > 0.0) {
          return false;
        }
      }
      return true;
    };
    std::size_t calf = 0, waist = 0;
    while (calf + 1 < leg.size() && !(calf > 0 && girth[calf] > girth[0] && extreme(calf, 1.0)))
      ++calf;
    for (waist = calf + 1; waist + 1 < leg.size() && !extreme(waist, -1.0); ++waist) {
    }
    if (waist + 1 >= leg.size()) return std::nullopt;
    const double waist_z = leg[waist].centroid.z(), last = waist_z + 0.12 * h;
    std::size_t hollow = waist;
    for (std::size_t k = waist; k < leg.size() && leg[k].centroid.z() <= last; ++k) {
      if (leg[k].back > leg[hollow].back) hollow = k;
    }
    // A hollow, not the end of the range: the back goes back again above it.
    if (hollow == waist || leg[hollow].centroid.z() > last - 0.01 * h) return std::nullopt;
    // The middle of the hollow's flat: the stations next to it within 0.1 % of the stature of
    // its depth (a flat back picks no one station; the units' rounding would).
    std::size_t lo = hollow, hi = hollow;
    while (lo > waist && leg[lo - 1].back >= leg[hollow].back - 0.001 * h) --lo;
    while (hi + 1 < leg.size() && leg[hi + 1].back >= leg[hollow].back - 0.001 * h) ++hi;
    const double hollow_z = 0.5 * (leg[lo].centroid.z() + leg[hi].centroid.z());
    const double knee_z = 0.5 * (waist_z + hollow_z);
    const double share = (knee_z - ankle_z) / (hip_z - ankle_z);
    if (!(share >= 0.35 && share <= 0.65)) return std::nullopt;
    return knee_z;
  }

  // The leg's axis at height z (see PlaceLegJoints' ankle).
  Vector3d OnShankAxis(const std::vector<Station>& leg, const Station& shank, double z) {
    std::size_t begin = 0, end = leg.size();
    while (begin < leg.size() && leg[begin].along < 0.02 * height_) ++begin;
    while (end > begin && leg[end - 1].along > 0.12 * height_) --end;
    if (end >= begin + 3) {
      const FittedLine line = FitLine(leg, begin, end);
      if (std::abs(line.direction.z()) > 0.5) {
        return line.centre + (z - line.centre.z()) / line.direction.z() * line.direction;
      }
    }
    const Vector3d near(shank.centroid.x(), shank.centroid.y(), z);
    const std::vector<Section> at = Horizontal(z);
    const int a = SectionAt(at, near, Vector3d::UnitZ());
    Vector3d out = a < 0 ? near : at[a].centroid;
    out.z() = z;
    return out;
  }

  void PlaceLegJoints() {
    for (int side = 0; side < 2; ++side) {
      const std::vector<Station>& leg = legs_[side];
      const double base = floor_ + 0.05 * height_;
      (void)base;
      // Ankle: at the anthropometric ankle height (the narrowest section of the shank lies
      // higher, above the malleoli), on the shank's axis (the talocrural centre lies between
      // the malleoli, on the tibia's line): the line through the leg's section centroids 2-12 %
      // of the stature above the start of its track, where heel and instep are not yet in the
      // section. The section at the ankle's own height takes them in: its centroid lay 1.9 and
      // 2.0 cm in front of MakeHuman's and the glb's ankles (0.5 and 0.9 cm on the axis,
      // 2026-12-24). Without three such stations: the section around the shank's narrowest.
      const Station& shank = Narrowest(leg, 0.0, 0.15 * height_);
      const double ankle_z = floor_ + kAnkleHeight * height_;
      Station ankle = shank;
      ankle.centroid = OnShankAxis(leg, shank, ankle_z);
      const double hip_z = floor_ + kHipHeight * height_;
      const Station& thigh = StationAt(leg, out_.crotch.z() - 0.02 * height_ - base);
      // Hip height: the anthropometric one, but no higher than the crotch plus 0.8 of the
      // hip's distance from the median plane, so the hip edge's inclined plane (SPEC 3, 45
      // deg down to the median) meets the median plane below the crotch and cuts one leg.
      const double hip_offset = std::abs(thigh.centroid.y() - median_y_);
      const Vector3d hip(thigh.centroid.x(), thigh.centroid.y(),
                         std::max(std::min(hip_z, out_.crotch.z() + 0.8 * hip_offset),
                                  out_.crotch.z() + 0.01 * height_));
      // Knee: between the leg's waist and the popliteal hollow, else at the leg's share of
      // thigh + leg between ankle and hip.
      const std::optional<double> found = KneeFromShape(leg, ankle.centroid.z(), hip.z());
      const double knee_z = found.value_or(ankle.centroid.z() +
                                           kLeg / (kThigh + kLeg) * (hip.z() - ankle.centroid.z()));
      out_.notes.push_back(
          std::string("automatic landmarks: ") + (side == 0 ? "right" : "left") + " knee " +
          Cm(knee_z - ankle.centroid.z()) + " above the ankle, " +
          (found ? "midway between the leg's waist below it and the hollow behind it"
                 : "at the leg's share of thigh + leg (no waist or hollow in its shape)"));
      const Station& knee = StationAt(leg, knee_z - base);
      Set(kAnkleJoints[side], ankle.centroid);
      Set(kKneeJoints[side], knee.centroid);
      Set(kHipJoints[side], hip);
    }
  }

  // The section of the trunk (the one nearest the median axis) at height z.
  std::optional<Section> TrunkSection(double z, const Vector3d& near) {
    std::vector<Section> sections = Horizontal(z);
    const int s = SectionAt(sections, Vector3d(near.x(), near.y(), z), Vector3d::UnitZ());
    if (s < 0) return std::nullopt;
    return sections[s];
  }

  void PlaceTrunkJoints() {
    const Vector3d axis(out_.crotch.x(), median_y_, 0.0);
    // Neck: the narrowest trunk section between the shoulders and the chin.
    const double z_lo = floor_ + (kShoulderHeight + 0.01) * height_;
    const double z_hi = floor_ + (kChinHeight + 0.01) * height_;
    std::optional<Section> neck;
    double neck_z = z_lo;
    Vector3d near = axis;
    for (double z = z_lo; z <= z_hi; z += Step()) {
      std::optional<Section> s = TrunkSection(z, near);
      if (!s) continue;
      if (!neck || s->length < neck->length) {
        neck = s;
        neck_z = z;
      }
    }
    if (!neck) throw Error("landmarks: no neck found between shoulder and chin height");
    // The neck joint lies at the neck's base (C7/T1, where rigs and skeletons put it: the head
    // segment takes the whole neck), not at its narrowest: below the narrowest section, the
    // lowest one still within kNeckBaseGrowth of its length, before the neck widens into the
    // shoulders.
    const Section narrowest = *neck;
    for (double z = neck_z - Step(); z >= z_lo; z -= Step()) {
      std::optional<Section> s = TrunkSection(z, near);
      if (!s || s->length > kNeckBaseGrowth * narrowest.length) break;
      neck = s;
      neck_z = z;
    }
    Set(kNeckJoint, Vector3d(neck->centroid.x(), neck->centroid.y(), neck_z));
    out_.landmarks.head_top = Vector3d(neck->centroid.x(), neck->centroid.y(), top_);
    // pelvis_torso: between the hips and the shoulders.
    const double pt_z = floor_ + 0.60 * height_;
    std::optional<Section> waist = TrunkSection(pt_z, axis);
    if (!waist) throw Error("landmarks: no trunk section at the waist");
    Set(kPelvisTorsoJoint, Vector3d(waist->centroid.x(), waist->centroid.y(), pt_z));
  }

  // The elbow from the arm's shape: its girth rises from the wrist to the forearm muscles'
  // belly (flexors and extensors bulge just distal of the elbow), narrows over the joint and
  // rises again over biceps and triceps. Returns the `along` of the first narrowing after the
  // forearm's first widest, the girth smoothed over three stations; nullopt when the girth has no
  // such waist before half an upper arm (0.186 H) from the shoulder station. Checked against SMPL's
  // own part boundary (issue 25's figures) and MakeHuman's skeleton, where a fixed share of
  // shoulder-wrist was 4-7 cm and 2.6 cm off.
  std::optional<double> ElbowWaist(const std::vector<Station>& arm, double wrist,
                                   double shoulder) const {
    const double h = height_;
    std::vector<std::pair<double, double>> profile;  // (along, smoothed girth), wrist outwards
    for (std::size_t k = 1; k + 1 < arm.size(); ++k) {
      if (arm[k].along < wrist) continue;
      profile.emplace_back(arm[k].along,
                           (arm[k - 1].length + arm[k].length + arm[k + 1].length) / 3.0);
    }
    // The forearm's belly: the first widest point from 0.3 forearm lengths from the wrist.
    std::size_t belly = profile.size();
    for (std::size_t k = 1; k + 1 < profile.size(); ++k) {
      if (profile[k].first - wrist < 0.3 * kForearm * h) continue;
      if (profile[k].second > profile[k - 1].second && profile[k].second > profile[k + 1].second) {
        belly = k;
        break;
      }
    }
    const double last = shoulder - 0.5 * kUpperArm * h;
    for (std::size_t k = belly + 1; k + 1 < profile.size() && profile[k].first <= last; ++k) {
      if (profile[k].second <= profile[k - 1].second && profile[k].second < profile[k + 1].second) {
        return profile[k].first;
      }
    }
    return std::nullopt;
  }

  // A line fitted to points: its centroid, unit direction and sum of squared distances.
  struct FittedLine {
    Vector3d centre = Vector3d::Zero(), direction = Vector3d::UnitX();
    double residual = 0.0;
  };
  static FittedLine FitLine(const std::vector<Station>& track, std::size_t begin, std::size_t end) {
    FittedLine line;
    for (std::size_t k = begin; k < end; ++k) line.centre += track[k].centroid;
    line.centre /= static_cast<double>(end - begin);
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (std::size_t k = begin; k < end; ++k) {
      const Vector3d d = track[k].centroid - line.centre;
      scatter += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    line.direction = eigen.eigenvectors().col(2);
    line.residual = eigen.eigenvalues()(0) + eigen.eigenvalues()(1);
    return line;
  }

  // The elbow of a flexed arm: the forearm's and the upper arm's axes (lines through the
  // section centroids, wrist to split and split to shoulder, the split that fits best) meet at
  // the joint; the point nearest both. Only for a bend of more than 20 deg: an extended elbow
  // already has a carrying angle of 10-15 deg between forearm and upper arm, and a T-pose arm's
  // centroid track bends 3 deg (SMPL). MakeHuman's A-pose arm bends 37 deg: its elbow-wrist link
  // is then 2.0 cm short of its skeleton's, 4.5 cm at the waist. Each line spans a third of a
  // forearm (0.146 H / 3) at least: over a few stations the last one, half merged with the
  // torso at the armpit, tilted a straight slender arm's upper line by 23 deg (the synthetic
  // mannequin thinned to 0.8 front to back, 0.9 across).
  std::optional<Vector3d> ElbowBend(const std::vector<Station>& arm, double wrist,
                                    double shoulder) const {
    std::size_t begin = 0, end = arm.size();
    while (begin < arm.size() && arm[begin].along < wrist) ++begin;
    while (end > begin && arm[end - 1].along > shoulder) --end;
    const std::size_t kMin = 5;  // stations on each side of the split
    if (end < begin + 2 * kMin) return std::nullopt;
    const double min_span = kForearm * height_ / 3.0;
    double best = std::numeric_limits<double>::infinity();
    FittedLine forearm, upper;
    for (std::size_t split = begin + kMin; split + kMin <= end; ++split) {
      if (arm[split].along - arm[begin].along < min_span ||
          arm[end - 1].along - arm[split].along < min_span) {
        continue;
      }
      const FittedLine a = FitLine(arm, begin, split + 1), b = FitLine(arm, split, end);
      if (a.residual + b.residual < best) {
        best = a.residual + b.residual;
        forearm = a;
        upper = b;
      }
    }
    const double cosine = std::abs(forearm.direction.dot(upper.direction));
    if (cosine > std::cos(20.0 * std::numbers::pi / 180.0)) return std::nullopt;
    // Nearest points of the two lines c1 + s d1 and c2 + t d2.
    const Vector3d w = forearm.centre - upper.centre;
    const Vector3d& d1 = forearm.direction;
    const Vector3d& d2 = upper.direction;
    const double b = d1.dot(d2), d = d1.dot(w), e = d2.dot(w), den = 1.0 - b * b;
    const double s = (b * e - d) / den, t = (e - b * d) / den;
    return 0.5 * (forearm.centre + s * d1 + upper.centre + t * d2);
  }

  void PlaceArmJoints(int side) {
    const std::vector<Station>& arm = arms_[side];
    const double h = height_;
    // Wrist: the narrowest section between 0.6 and 1.6 hand lengths from the fingertip.
    const Station& wrist = Narrowest(arm, 0.6 * kHand * h, 1.6 * kHand * h);
    // Shoulder: where a raised arm's section stops growing like a limb the glenohumeral
    // centre lies at that station; the oblique plane of a lowered arm reaches the armpit
    // below it, and the centre lies about one arm radius (length / 2 pi of the last arm
    // section) further in. Between the two the share of the radius is sin(elevation) /
    // sin(45 deg), clamped to [0, 1]: an interpolation checked on a T-pose (SMPL) and an
    // A-pose (MakeHuman, against its skeleton), not a published rule. Measured against
    // bodies with known joints (2026-12-24, along the upper arm's axis of section centroids):
    // 1.5 cm distal of MakeHuman's upperarm01, 1.4-1.7 cm from the synthetic mannequin's
    // shoulders in a T-pose and with its arms lowered 40 deg. male_base_mesh.glb's rig puts
    // upper_arm.head 6.3 cm above that axis and 2.0 cm under the skin, less than the humeral
    // head's radius (24 mm, Iannotti et al., JBJS 1992): not the centre of a humeral head, so no
    // point on the arm's axis comes within 4 cm of it (this estimate: 6.3 cm; its lateral
    // place, at the chest wall under the axilla, agrees with the rig's within 1 cm). A sagittal
    // plane moved medially along the axis to the chest wall (the axilla's apex in any arm
    // elevation) was tried: the glb unchanged, MakeHuman's shoulder 2.3 cm off (1.4 here).
    const Station& armpit = arm.back();
    const Vector3d inward =
        (armpit.centroid - StationAt(arm, armpit.along - 0.05 * h).centroid).normalized();
    Station shoulder = armpit;
    const double elevation = out_.arm_elevation_deg[side] * std::numbers::pi / 180.0;
    const double share = std::clamp(std::sin(elevation) / std::sin(0.7853981633974483), 0.0, 1.0);
    const double radius = share * armpit.length / (2.0 * std::numbers::pi);
    shoulder.centroid += radius * inward;
    shoulder.along += radius;
    // A flexed arm: where its axes meet; else at the arm's waist; without a waist (a limb of
    // even girth, a low-poly mesh) at the forearm's share of upper arm + forearm between the
    // wrist and the shoulder station.
    const std::optional<Vector3d> bend = ElbowBend(arm, wrist.along, shoulder.along);
    const std::optional<double> waist = ElbowWaist(arm, wrist.along, shoulder.along);
    const double elbow_along = waist.value_or(wrist.along + kForearm / (kUpperArm + kForearm) *
                                                                (shoulder.along - wrist.along));
    const Vector3d elbow = bend.value_or(StationAt(arm, elbow_along).centroid);
    out_.notes.push_back(std::string("automatic landmarks: ") + (side == 0 ? "right" : "left") +
                         " elbow " + Cm((elbow - wrist.centroid).norm()) + " from the wrist, " +
                         (bend    ? "where the flexed arm's forearm and upper arm axes meet"
                          : waist ? "at the arm's waist between forearm and upper arm muscles"
                                  : "at the forearm's share of the arm (no waist in its girth)"));
    Set(kWristJoints[side], wrist.centroid);
    Set(kElbowJoints[side], elbow);
    Set(kShoulderJoints[side], shoulder.centroid);
  }

  const Mesh& mesh_;
  Slicer slicer_;
  const AutoLandmarkOptions& options_;
  AutoLandmarks out_;
  double floor_ = 0, height_ = 0, top_ = 0, median_y_ = 0;
  Vector3d centre_ = Vector3d::Zero();
  std::array<std::vector<Station>, 2> legs_, arms_;
};

// A hole longer around than a wrist (about 0.1 of the stature; an eye or a mouth is smaller)
// means an open shell: clothes without the body inside, a scan cut off at the neck or the
// hem. Its sections would be open curves, so the estimate refuses it, naming the hole. Holes
// below 5 % of the stature (open soles) are left to segment's --cap-holes: no section used
// here reaches them.
void RefuseOpenShell(const Mesh& mesh) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vector3d& p : mesh.nodes) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
  }
  const double largest_hole = 0.1 * (hi - lo), soles = lo + 0.05 * (hi - lo);
  for (const EdgeLoop& loop : FindEdgeLoops(mesh).loops) {
    if (loop.length <= largest_hole) continue;
    // Open soles (a scan that did not see under the feet) lie below the sections used.
    bool below_sections = true;
    for (int v : loop.nodes) below_sections = below_sections && mesh.nodes[v].z() < soles;
    if (below_sections) continue;
    std::ostringstream at;
    at.setf(std::ios::fixed);
    at.precision(2);
    at << "(" << loop.centroid.x() + 0.0 << ", " << loop.centroid.y() + 0.0 << ", "
       << loop.centroid.z() + 0.0 << ") m";
    throw Error("landmarks: the mesh is an open shell: a hole " + Cm(loop.length) + " around at " +
                at.str() +
                " (a neckline, a sleeve or a hem?); a closed body surface is expected (holes up "
                "to " +
                Cm(largest_hole) + " around, eyes and mouth, are accepted)");
  }
}

}  // namespace

void AutoLandmarkOptions::Check() const {
  if (!(step_fraction >= 0.001 && step_fraction <= 0.02)) {
    throw Error(ErrorLocation{"", 0, "step_fraction"}, "expected a value in [0.001, 0.02]");
  }
}

AutoLandmarks EstimateLandmarks(const Mesh& mesh, const AutoLandmarkOptions& options) {
  options.Check();
  if (mesh.polygons.size() < 100) {
    throw Error("landmarks: the mesh has " + std::to_string(mesh.polygons.size()) +
                " polygons; a body surface has hundreds at least");
  }
  RefuseOpenShell(mesh);
  Estimator estimator(mesh, options);
  return estimator.Run();
}

}  // namespace mannequin
