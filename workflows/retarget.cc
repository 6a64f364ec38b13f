#include "workflows/retarget.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <system_error>

#include "batch/cli_outputs.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/map_lookup.h"
#include "io/mocap/mocap_file.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/progress.h"
#include "io/report/retarget_report.h"
#include "kinematics/forward_kinematics.h"
#include "retarget/animator.h"
#include "retarget/dh_control_points.h"
#include "retarget/mocap_control_points.h"
#include "retarget/retarget_trunk.h"
#include "workflows/animation_parts.h"
#include "workflows/animator_frames.h"
#include "workflows/capture_floor.h"
#include "workflows/motion_calibration.h"
#include "workflows/shipped_data.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

// Wall time of the stages, for the report and the speed figures.
class StageClock {
 public:
  explicit StageClock(RetargetResult& result) : result_(result) {}
  void Done(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    result_.stage_seconds.emplace_back(stage, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }

 private:
  RetargetResult& result_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// The motion's control points over the requested frames, with its rate and floor.
struct MotionPoints {
  ControlPointSeries series;  // 24 points per frame, scan axes
  std::vector<int> source_frames;
  std::vector<std::uint8_t> missing;
  double floor_z = 0.0;
};

MotionPoints ReadMotion(const RetargetRequest& request, const WorkflowLog& log) {
  const std::string map_path = ResolveMap(request.map);
  std::vector<std::string> warnings;
  const MocapRecording recording = ReadMocapFile(request.mocap, {}, &warnings);
  const MocapJointMap map = JointMapFor(map_path, recording, {}, &warnings);  // auto too
  log.Warnings(warnings);
  if (recording.frame_count < 1) {
    throw Error(ErrorLocation{request.mocap, 0, "frames"}, "the file holds no frame");
  }
  const FrameRange::Resolved range = request.frames.Resolve(recording.frame_count);
  std::vector<int> numbers;
  for (int f = range.begin; f < range.end; ++f) numbers.push_back(f);
  MocapControlPoints points = ComputeMocapControlPoints(recording, map, numbers);
  for (const std::string& w : points.orientation.warnings) log.Warning(request.map + ": " + w);
  MotionPoints out;
  out.series = std::move(points.series);
  out.series.rate_hz = recording.rate_hz;
  out.source_frames = std::move(points.source_frames);
  out.missing = std::move(points.missing);
  out.floor_z = CaptureFloorHeight(
      recording, points.orientation.scan_from_source * SourceMetresPerUnit(map, recording));
  if (!(out.series.rate_hz > 0)) {
    throw Error(ErrorLocation{request.mocap, 0, "rate"},
                "the file states no frame rate (stance detection and the clip need it)");
  }
  return out;
}

DhCalibrationSettings CalibrationOf(const DhModel& model, const std::string& path) {
  if (!model.calibration) {
    throw Error(ErrorLocation{path, 0, "calibration"},
                "the template has no calibration: section (which d/a are free)");
  }
  return *model.calibration;
}

// The subject from its joint centres as calibrate --targets does over a motion
// (workflows/motion_calibration.h): lengths shared over an evenly spread subset, postures
// started from ik's, a Cauchy loss as calibrate uses for several frames.
LinkLengthResult CalibrateSubject(const DhModel& model, const std::string& model_path,
                                  const MotionPoints& motion, const RetargetRequest& request) {
  LinkLengthOptions solve;
  solve.loss.kind = motion.series.StepCount() > 1 ? RobustLoss::kCauchy : RobustLoss::kNone;
  // Not yet the prior that holds the trunk lengths no standing posture sees (calibrate
  // --targets has it): with a plausible trunk the subject's thorax pitch about CMU's shoulder
  // line, which its joints do not see, drove the body's, and align --no-scale of MakeHuman to
  // target.dat frame 0 rose from 1.2 to 8 mm (docs/retargeting.md).
  solve.unobserved_length_weight = 0.0;
  return CalibrateOverMotion(model, CalibrationOf(model, model_path), motion.series,
                             motion.source_frames, motion.missing, solve,
                             request.options.calibration_frames, request.mocap);
}

// The body from its scan (calibrate --mannequin), the Winter priors at the scan's stature.
LinkLengthResult CalibrateBody(const DhModel& model, const std::string& model_path,
                               const ScanJoints& scan, double symmetry_weight,
                               const WorkflowLog& log) {
  DhCalibrationSettings settings = CalibrationOf(model, model_path);
  // The scan measures both sides: its own asymmetry is the body's shape, kept.
  settings.symmetry_weight = symmetry_weight;
  if (settings.stature && scan.stature > 0) {
    log.Note("the target's Winter ratio priors use the scan's stature " +
             std::to_string(scan.stature) + " m");
    settings.stature = scan.stature;
  }
  return CalibrateFromNeutral(model, settings, TargetsOfScan(scan));
}

ScanJoints ReadScanJoints(const std::string& mannequin, MannequinSegments& segments) {
  segments = ReadMannequinDirectory(mannequin);
  try {
    return FindScanJoints(segments);
  } catch (const Error& e) {
    throw Error(ErrorLocation{mannequin, 0, "mannequin"},
                e.problem() + " (is the body segmented? `mannequin segment` makes the 15 files)");
  }
}

// The ankle's height above the sole (m), mean of both feet; nullopt when no sole was found.
std::optional<double> ScanAnkleHeight(const ScanJoints& scan) {
  double sum = 0.0;
  for (int side = 0; side < kSideCount; ++side) {
    if (scan.sole[side].empty()) return std::nullopt;
    double lowest = scan.sole[side].front().z();
    for (const Eigen::Vector3d& p : scan.sole[side]) lowest = std::min(lowest, p.z());
    sum += scan.centroid[kAnkleJoints[side]].z() - lowest;
  }
  return sum / kSideCount;
}

// The 24 control points of `model` at `q` as the targets of one ik frame.
IkFrameTargets TargetsAt(const DhModel& model, const double* q,
                         std::vector<RigidTransform<double>>& frames) {
  ComputeDofFrames<double>(model, q, nullptr, nullptr, frames.data());
  IkFrameTargets out;
  for (int n = 1; n <= kControlPointCount; ++n) {
    const DhControlPoint* point = model.FindControlPoint(ControlPointName(n));
    const Eigen::Vector3d p =
        point == nullptr ? Eigen::Vector3d::Zero()
                         : Eigen::Vector3d(ControlPointInScan(model, frames.data(), *point));
    if (n <= kJointCount) {
      out.joints[n - 1] = p;
      out.joint_present[n - 1] = point != nullptr;
    } else {
      out.offset_points[n - kJointCount - 1] = p;
      out.offset_present[n - kJointCount - 1] = point != nullptr;
    }
  }
  return out;
}

// The leg re-solve through the ik: one frame at a time (the DOFs it holds change from frame to
// frame, and IkOptions holds them at one start), each started from the previous frame's leg,
// with only the ankle's position and the two leg groups' twist (the knee's swivel as the
// motion had it) in the fit.
LegChainSolver IkLegSolver(const RetargetOptions& options, ProgressBar* progress, int& done) {
  return [&options, progress, &done](const DhModel& model, const LegChainGoals& goals,
                                     JointAngleHistory& history) {
    IkOptions ik = options.ik;
    ik.free_dofs.assign(model.DofCount(), false);
    for (int dof : goals.free_dofs) ik.free_dofs[dof] = true;
    ik.joint_weight.fill(0.0);
    ik.joint_weight[kAnkleJoints[goals.side]] = 1.0;
    ik.twist_weight = options.plant_twist_weight;
    ik.twist_offset = std::array<double, kGroupCount>{};
    ik.first_frame_solver = ik.solver;
    ik.progress = nullptr;
    const int upper = SidedGroup("upper_leg", goals.side);
    const int lower = SidedGroup("lower_leg", goals.side);
    std::vector<RigidTransform<double>> frames(model.dofs.size());
    std::vector<double> start;
    for (std::size_t i = 0; i < goals.ankle_goal.size(); ++i) {
      double* row = history.Step(goals.begin + static_cast<int>(i));
      IkFrameTargets targets = TargetsAt(model, row, frames);
      targets.source_frame = goals.begin + static_cast<int>(i);
      targets.joints[kAnkleJoints[goals.side]] = goals.ankle_goal[i];
      for (int g = 0; g < kGroupCount; ++g) {
        if (g != upper && g != lower) targets.offset_present[g] = false;
      }
      const std::vector<double> previous = start;
      start.assign(row, row + model.DofCount());
      if (!previous.empty()) {
        for (int dof : goals.free_dofs) start[dof] = previous[dof];
      }
      const IkResult solved = SolveInverseKinematics(model, {targets}, ik, &start);
      for (int dof : goals.free_dofs) row[dof] = start[dof] = solved.history.Step(0)[dof];
      if (progress != nullptr) progress->Update(++done);
    }
  };
}

// Ankle height above the sole (m) for the root scale and the floor: measured, or Winter's
// ratio of the leg when nothing measured it.
double AnkleHeightOr(std::optional<double> measured, double leg) {
  return measured && *measured > 0.0 ? *measured : kWinterAnkleOverLeg * leg;
}

std::array<std::vector<Eigen::Vector3d>, kSideCount> AnkleTracks(const DhModel& model,
                                                                 const JointAngleHistory& history) {
  return {JointTrack(model, history, kAnkleJoints[0]), JointTrack(model, history, kAnkleJoints[1])};
}

// Root scale and planted feet (SPEC 6.9) of `history` (the source's angles) on `target`.
// Without a source model the stances are the target's own and the scale is 1.
void RetargetMotion(const DhModel* source, const DhModel& target, const JointAngleHistory& history,
                    std::optional<double> capture_floor, std::optional<double> target_ankle,
                    const RetargetOptions& options, RetargetResult& result) {
  const DhModel& subject = source != nullptr ? *source : target;
  const double source_leg = NeutralHipAboveAnkle(subject);
  const double target_leg = NeutralHipAboveAnkle(target);
  const auto source_ankles = AnkleTracks(subject, history);
  RetargetedFeet& feet = result.feet;
  feet.stances = DetectStances(source_ankles, history.rate_hz, source_leg, options.stance);
  const double ankle_level = 0.5 * (feet.stances.ankle_floor_z[0] + feet.stances.ankle_floor_z[1]);
  // The source's ankle height: its stance level above the capture's floor, else Winter's.
  const std::optional<double> measured =
      capture_floor ? std::optional<double>(ankle_level - *capture_floor) : std::nullopt;
  const double source_ankle = AnkleHeightOr(measured, source_leg);
  feet.floor_from_capture = measured && *measured > 0.0;
  feet.floor_z = feet.floor_from_capture ? *capture_floor : ankle_level - source_ankle;
  const double target_ankle_height = AnkleHeightOr(target_ankle, target_leg);
  result.root.source_hip_height = source_leg + source_ankle;
  result.root.target_hip_height = target_leg + target_ankle_height;
  result.root.scale =
      source != nullptr ? result.root.target_hip_height / result.root.source_hip_height : 1.0;
  // The target's own angles: unseen DOFs neutral, the trunk rigid, then the root scaled.
  JointAngleHistory shaped = history;
  if (source != nullptr) {
    for (int dof : DofsUnseenBySource(*source, target, options.unseen_lever)) {
      result.neutral_dofs.push_back(target.dofs[dof].name);
      for (int f = 0; f < shaped.StepCount(); ++f) shaped.Step(f)[dof] = 0.0;
    }
  }
  if (options.rigid_trunk) {
    result.trunk_error_rad =
        MakeTrunkRigid(subject, history, target, FindRigidTrunk(target), shaped);
  }
  result.target_history = source != nullptr ? ScaleRootTranslation(subject, history, target, shaped,
                                                                   result.root.scale, feet.floor_z)
                                            : shaped;
  feet.target_ankle_floor_z.fill(feet.floor_z + target_ankle_height);
  feet.source = MeasureFeet(source_ankles, feet.stances, feet.stances.ankle_floor_z);
  feet.before = MeasureFeet(AnkleTracks(target, result.target_history), feet.stances,
                            feet.target_ankle_floor_z);
  feet.after = feet.before;
  if (!options.plant_feet) return;
  int planted_frames = 0;
  for (int side = 0; side < kSideCount; ++side) {
    for (const Stance& s : feet.stances.stances[side]) planted_frames += s.end - s.begin;
  }
  ProgressBar progress("retarget: feet", std::max(1, planted_frames * 3 / 2));
  int done = 0;
  feet.plant = PlantFeet(target, feet.stances, feet.target_ankle_floor_z, result.target_history,
                         IkLegSolver(options, &progress, done), options.plant);
  progress.Finish();
  feet.after = MeasureFeet(AnkleTracks(target, result.target_history), feet.stances,
                           feet.target_ankle_floor_z);
}

JointAngleHistory SolveMotion(const DhModel& subject, const MotionPoints& motion,
                              const RetargetRequest& request, IkResult& ik) {
  std::vector<IkFrameTargets> targets;
  try {
    targets = IkTargetsOfSeries(motion.series, motion.source_frames, motion.missing);
  } catch (const Error& e) {
    throw Error(ErrorLocation{request.mocap, 0, e.where().field}, e.problem());
  }
  IkOptions options = request.options.ik;
  ProgressBar progress("retarget: ik", static_cast<long>(targets.size()));
  options.progress = [&progress](int done, int) { progress.Update(done); };
  try {
    ik = SolveInverseKinematics(subject, targets, options);
  } catch (const Error& e) {
    if (e.where().field != "joints") throw;
    throw Error(ErrorLocation{request.mocap, 0, "joints"}, e.problem());
  }
  progress.Finish();
  JointAngleHistory history = ik.history;
  history.rate_hz = motion.series.rate_hz;
  history.dof_names.clear();
  for (const DhDof& dof : subject.dofs) history.dof_names.push_back(dof.name);
  return history;
}

// The body onto the target's first frame, its proportions kept (align --no-scale).
AlignmentResult AlignBody(const ScanJoints& scan, const ControlPointSeries& points) {
  AlignOptions options;
  options.scale_segments = false;
  return Align(scan, JointTargetsFromSeries(points, 0), options);
}

std::string OutPath(const RetargetRequest& request, const std::string& name) {
  return (fs::path(request.out) / name).string();
}

void WriteChainOutputs(const RetargetRequest& request, const std::string& template_path,
                       const MannequinSegments& segments, RetargetResult& result) {
  fs::create_directories(request.out);
  WriteDhModelFile(OutPath(request, cli::kRetargetSourceModel), result.source_model);
  WriteDhModelFile(OutPath(request, cli::kRetargetTargetModel), result.target_model);
  WriteJointAngleHistory(OutPath(request, cli::kRetargetMotion), result.motion,
                         "the motion of " + request.mocap + " on its subject (source_model.yaml)");
  WriteDataFile(OutPath(request, cli::kRetargetData), result.target_points);
  const std::string aligned = OutPath(request, cli::kRetargetAligned);
  WriteMannequinDirectory(aligned, ApplyAlignment(segments, result.alignment));
  // The glb stands on y = 0 as animate's does (workflows/animation_parts.h ChooseFloorShift);
  // target.dat keeps the motion's heights.
  AnimationParts parts = LoadAnimationParts(aligned);
  ControlPointSeries shown = result.target_points;
  AnimationExportOptions animation;
  animation.rate_hz = result.target_points.rate_hz;
  animation.floor = ChooseFloorShift(parts, shown, AnimationOptions{}, FloorMode::kAuto);
  ApplyFloorShift(animation.floor, parts, shown);
  const RigidAnimator animator(ToAnimatedParts(parts), shown, AnimationOptions{});
  result.animated_frames = WriteAnimation(OutPath(request, cli::kRetargetAnimation),
                                          AnimatorFrames(animator), parts.segments, animation)
                               .steps;
  RetargetReportInput report;
  report.mocap = request.mocap;
  report.map = request.map;
  report.mannequin = request.mannequin;
  report.model = template_path;
  report.plant_feet = request.options.plant_feet;
  report.source_calibration = &result.source_calibration;
  report.target_calibration = &result.target_calibration;
  report.ik = &result.ik;
  report.source_model = &result.source_model;
  report.source_model_path = OutPath(request, cli::kRetargetSourceModel);
  report.angles_path = OutPath(request, cli::kRetargetMotion);
  report.neutral_dofs = result.neutral_dofs;
  report.root = result.root;
  report.feet = &result.feet;
  report.alignment = &result.alignment;
  report.frames = result.target_points.StepCount();
  report.rate_hz = result.target_points.rate_hz;
  report.stage_seconds = result.stage_seconds;
  WriteStringAtomically(OutPath(request, cli::kRetargetReport), RetargetReportJson(report));
}

void NoteNeutral(const RetargetResult& result, const WorkflowLog& log) {
  if (result.neutral_dofs.empty()) return;
  std::string list;
  for (const std::string& name : result.neutral_dofs) list += " " + name;
  log.Note("no joint centre of the motion's subject sees" + list +
           "; the target holds them neutral (0)");
}

RetargetResult RunChain(const RetargetRequest& request, const WorkflowLog& log) {
  RetargetResult result;
  result.whole_chain = true;
  StageClock clock(result);
  const std::string template_path =
      request.model.empty() ? DefaultRetargetTemplate() : request.model;
  const DhModel templ = ReadDhModelFile(template_path);
  const MotionPoints motion = ReadMotion(request, log);
  MannequinSegments segments;
  const ScanJoints scan = ReadScanJoints(request.mannequin, segments);
  clock.Done("read");
  result.source_calibration = CalibrateSubject(templ, template_path, motion, request);
  result.source_model = result.source_calibration.calibrated;
  result.target_calibration =
      CalibrateBody(templ, template_path, scan, request.options.body_symmetry_weight, log);
  result.target_model = result.target_calibration.calibrated;
  clock.Done("calibrate");
  result.motion = SolveMotion(result.source_model, motion, request, result.ik);
  clock.Done("ik");
  RetargetMotion(&result.source_model, result.target_model, result.motion, motion.floor_z,
                 ScanAnkleHeight(scan), request.options, result);
  NoteNeutral(result, log);
  result.target_points = DhControlPoints(result.target_model, result.target_history).series;
  // The floor the feet were planted on travels with the data (its sidecar's floor_z), so that
  // animate, render and clearance of target.dat stand it where this glb does.
  result.target_points.floor_z = result.feet.floor_z;
  clock.Done("feet");
  result.alignment = AlignBody(scan, result.target_points);
  clock.Done("align");
  WriteChainOutputs(request, template_path, segments, result);
  clock.Done("write");
  return result;
}

RetargetResult RunMotionPart(const RetargetRequest& request, const WorkflowLog& log) {
  RetargetResult result;
  StageClock clock(result);
  result.target_model = ReadDhModelFile(request.model);
  result.motion = ReadJointAngleHistory(request.angles, result.target_model);
  const bool with_source = !request.source_model.empty();
  if (with_source) {
    result.source_model = ReadDhModelFile(request.source_model);
    ReadJointAngleHistory(request.angles, result.source_model);  // its dofs must match too
  }
  if (!(result.motion.rate_hz > 0)) {
    throw Error(ErrorLocation{request.angles, 1, "# rate"},
                "the history states no rate ('# rate: R' line); stance detection needs it");
  }
  clock.Done("read");
  RetargetMotion(with_source ? &result.source_model : nullptr, result.target_model, result.motion,
                 std::nullopt, std::nullopt, request.options, result);
  NoteNeutral(result, log);
  result.target_points = DhControlPoints(result.target_model, result.target_history).series;
  // The floor the feet were planted on travels with the data (its sidecar's floor_z), so that
  // animate, render and clearance of target.dat stand it where this glb does.
  result.target_points.floor_z = result.feet.floor_z;
  clock.Done("feet");
  WriteDataFile(request.out, result.target_points);
  return result;
}

}  // namespace

void RetargetOptions::Check() const {
  if (calibration_frames < 1) {
    throw Error(ErrorLocation{"", 0, "calibration_frames"},
                "must be at least 1, got " + std::to_string(calibration_frames));
  }
  if (!(unseen_lever >= 0.0)) {
    throw Error(ErrorLocation{"", 0, "unseen_lever"}, "must not be negative");
  }
  if (!(plant_twist_weight >= 0.0)) {
    throw Error(ErrorLocation{"", 0, "plant_twist_weight"}, "must not be negative");
  }
  stance.Check();
  plant.Check();
  ik.Check();
}

RetargetResult RunRetarget(const RetargetRequest& request, const WorkflowLog& log) {
  request.options.Check();
  if (request.out.empty()) throw Error(ErrorLocation{"", 0, "--out"}, "needed");
  if (!request.angles.empty()) {
    if (!request.mocap.empty() || !request.mannequin.empty()) {
      throw Error(ErrorLocation{"", 0, "--angles"},
                  "the motion part alone takes --angles, --model and --out, not --mocap or "
                  "--mannequin");
    }
    if (request.model.empty()) {
      throw Error(ErrorLocation{"", 0, "--model"}, "--angles needs the target's model");
    }
    return RunMotionPart(request, log);
  }
  if (request.mocap.empty() || request.map.empty() || request.mannequin.empty()) {
    throw Error(ErrorLocation{"", 0,
                              request.mocap.empty() ? "--mocap"
                              : request.map.empty() ? "--map"
                                                    : "--mannequin"},
                "the whole chain needs --mocap FILE --map MAP --mannequin DIR (or --angles H "
                "--model TARGET.yaml for the motion part alone)");
  }
  return RunChain(request, log);
}

std::vector<WorkflowOutput> RetargetOutputs(const RetargetRequest& request) {
  if (!request.angles.empty()) return NonEmptyOutputs({{"data", request.out}});
  if (request.out.empty()) return {};
  return {{"model", OutPath(request, cli::kRetargetSourceModel)},
          {"model", OutPath(request, cli::kRetargetTargetModel)},
          {"angles", OutPath(request, cli::kRetargetMotion)},
          {"data", OutPath(request, cli::kRetargetData)},
          {"mannequin", OutPath(request, cli::kRetargetAligned)},
          {"animation", OutPath(request, cli::kRetargetAnimation)},
          {"report", OutPath(request, cli::kRetargetReport)}};
}

std::string DefaultRetargetTemplate() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed =
        exe.parent_path().parent_path() / "share/mannequin/dh/full_body.yaml";
    if (fs::exists(installed)) return installed.string();
  }
  return std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/full_body.yaml";
}

}  // namespace mannequin
