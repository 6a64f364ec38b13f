#include "batch/plan.h"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <filesystem>

#include "batch/cli_flags.h"
#include "batch/cli_outputs.h"
#include "core/error.h"

namespace mannequin {
namespace {

bool Wants(const BatchManifest& m, const std::string& step) {
  return std::find(m.steps.begin(), m.steps.end(), step) != m.steps.end();
}

std::string Num(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// The manifest's flags for `command` (its block's keys and args) after the planned ones.
void AppendFlags(const BatchManifest& m, const std::string& command, BatchStep& step) {
  const std::vector<std::string>& flags = m.FlagsOf(command);
  step.args.insert(step.args.end(), flags.begin(), flags.end());
}

// The retarget step (replacing control-points, and for mocap also align): a mocap motion runs
// the whole chain onto the subject's body in its own shape (OUT/target.dat, OUT/aligned: the
// names of batch/cli_outputs.h, workflows/retarget.cc's); a
// joint-angle history the motion part alone on the subject's calibrated model. Returns the
// aligned mannequin the chain wrote ("" when align is still to run).
std::string PlanRetarget(const BatchManifest& m, const BatchSubject& subject,
                         const BatchMotion& motion, const std::string& model, BatchJob& job) {
  using namespace cli;
  const std::string dir = job.folder + "/";
  BatchJobOutputs& out = job.outputs;
  BatchStep step{kRetargetCommand, {}, {}};
  if (motion.kind == MotionKind::kMocap) {
    out.retarget = dir + "retarget";
    out.motion = out.retarget + "/" + kRetargetData;
    out.reports.push_back(out.retarget + "/" + kRetargetReport);
    step.args = {kRetargetCommand, kMocap,        motion.path, kMap,        motion.map,
                 kMannequin,       out.mannequin, kOut,        out.retarget};
    step.inputs = {motion.path, motion.map, out.mannequin};
    if (!subject.model.empty()) {
      step.args.insert(step.args.end(), {kModel, subject.model});
      step.inputs.push_back(subject.model);
    }
  } else {
    if (model.empty() || model == subject.model) {
      throw Error(ErrorLocation{m.path, 0, "steps"},
                  "retargeting the joint-angle history '" + motion.name +
                      "' needs the subject's calibrated model: add the 'calibrate' step");
    }
    out.motion = dir + "motion.dat";
    step.args = {kRetargetCommand, kAngles, motion.path, kModel, model, kOut, out.motion};
    step.inputs = {motion.path, model};
  }
  AppendFlags(m, kRetargetCommand, step);
  job.steps.push_back(step);
  return motion.kind == MotionKind::kMocap ? out.retarget + "/" + kRetargetAligned : "";
}

// A subject given as a mesh: segment it into the job's mannequin folder.
void PlanSegment(const BatchManifest& m, const BatchSubject& subject, BatchJob& job) {
  using namespace cli;
  const std::string dir = job.folder + "/";
  BatchJobOutputs& out = job.outputs;
  out.mannequin = dir + "mannequin";
  if (!Wants(m, kSegmentCommand)) {
    throw Error(ErrorLocation{m.path, 0, "subjects." + subject.name},
                "a subject given as a mesh needs the 'segment' step");
  }
  out.reports.push_back(dir + "segment.json");
  BatchStep step{kSegmentCommand,
                 {kSegmentCommand, kMesh, subject.mesh, kLandmarks, subject.landmarks, kOut,
                  out.mannequin, kReport, out.reports.back()},
                 {subject.mesh, subject.landmarks}};
  step.args.insert(step.args.end(), subject.segment_flags.begin(), subject.segment_flags.end());
  job.steps.push_back(step);
}

// The DH model a joint-angle history drives: the subject's, calibrated to the scan when the
// manifest asks. Returns the model the later steps use.
std::string PlanCalibrate(const BatchManifest& m, const BatchSubject& subject,
                          const BatchMotion& motion, BatchJob& job) {
  using namespace cli;
  if (motion.kind != MotionKind::kAngles) return subject.model;
  if (subject.model.empty()) {
    throw Error(ErrorLocation{m.path, 0, "subjects." + subject.name + ".model"},
                "motion '" + motion.name + "' is a joint-angle history and needs a DH model");
  }
  if (!Wants(m, kCalibrateCommand)) return subject.model;
  const std::string dir = job.folder + "/";
  BatchJobOutputs& out = job.outputs;
  out.model = dir + "model.yaml";
  out.reports.push_back(dir + "calibrate.json");
  BatchStep step{kCalibrateCommand,
                 {kCalibrateCommand, kModel, subject.model, kMannequin, out.mannequin, kOut,
                  out.model, kReport, out.reports.back()},
                 {subject.model, out.mannequin}};
  if (subject.stature) {
    step.args.push_back(kStature);
    step.args.push_back(Num(*subject.stature));
  }
  AppendFlags(m, kCalibrateCommand, step);
  job.steps.push_back(step);
  return out.model;
}

// The motion as an animation data file: fk for a history, control-points for mocap.
void PlanControlPoints(const BatchMotion& motion, const std::string& model, BatchJob& job) {
  using namespace cli;
  BatchJobOutputs& out = job.outputs;
  out.motion = job.folder + "/motion.dat";
  BatchStep step;
  step.name = kControlPointsCommand;
  if (motion.kind == MotionKind::kAngles) {
    // `fk` is the SPEC 7 contract for DH histories (same output as control-points --from dh).
    step.args = {kFkCommand, kModel, model, kAngles, motion.path, kOut, out.motion};
    step.inputs = {model, motion.path};
  } else {
    step.args = {kControlPointsCommand,
                 kFrom,
                 "mocap",
                 kMocap,
                 motion.path,
                 kMap,
                 motion.map,
                 kOut,
                 out.motion};
    step.inputs = {motion.path, motion.map};
  }
  step.args.insert(step.args.end(), motion.control_point_args.begin(),
                   motion.control_point_args.end());
  job.steps.push_back(step);
}

// The motion the later steps read (out.motion), through retarget or control-points unless it
// is a data file already. Returns the aligned mannequin retarget wrote ("" without retarget).
std::string PlanMotion(const BatchManifest& m, const BatchSubject& subject,
                       const BatchMotion& motion, const std::string& model, BatchJob& job) {
  using namespace cli;
  job.outputs.motion = motion.path;
  if (motion.kind == MotionKind::kData) return "";
  if (Wants(m, kRetargetCommand)) return PlanRetarget(m, subject, motion, model, job);
  if (!Wants(m, kControlPointsCommand)) {
    throw Error(ErrorLocation{m.path, 0, "steps"},
                "motion '" + motion.name + "' needs the 'control-points' (or 'retarget') step");
  }
  PlanControlPoints(motion, model, job);
  return "";
}

// The mannequin fitted to the motion's first frame. Returns the align report ("" without).
std::string PlanAlign(const BatchManifest& m, BatchJob& job) {
  using namespace cli;
  const std::string dir = job.folder + "/";
  BatchJobOutputs& out = job.outputs;
  out.aligned = dir + "aligned";
  const std::string align_report = dir + "align.json";
  out.reports.push_back(align_report);
  BatchStep step{kAlignCommand,
                 {kAlignCommand, kMannequin, out.mannequin, kTargets, out.motion, kOut, out.aligned,
                  kReport, align_report, kJunit, dir + "align.xml"},
                 {out.mannequin, out.motion},
                 true};
  if (m.gates.max_rms) {
    step.args.push_back(kMaxRms);
    step.args.push_back(Num(*m.gates.max_rms));
  }
  if (m.gates.max_error) {
    step.args.push_back(kMaxError);
    step.args.push_back(Num(*m.gates.max_error));
  }
  AppendFlags(m, kAlignCommand, step);
  if (const auto file = m.step_files.find(kAlignCommand); file != m.step_files.end()) {
    // The manifest's file keys of align, as its --config (instead of an align.yaml beside the
    // mannequin).
    step.files.push_back({dir + "align_options.yaml", file->second});
    step.args.insert(step.args.end(), {kConfig, step.files.back().first});
  }
  job.steps.push_back(step);
  return align_report;
}

// Patches go to their own folder so the aligned mannequin stays the 15 segments; they are
// fitted against the motion the mannequin is then animated by (under the skin in each of
// its frames).
void PlanPatches(const BatchManifest& m, const std::string& animated, BatchJob& job) {
  using namespace cli;
  BatchJobOutputs& out = job.outputs;
  out.patches = job.folder + "/patches";
  out.reports.push_back(job.folder + "/patches.json");
  BatchStep step{kPatchesCommand,
                 {kPatchesCommand, kMannequin, animated, kData, out.motion, kOut, out.patches,
                  kReport, out.reports.back()},
                 {animated, out.motion}};
  AppendFlags(m, kPatchesCommand, step);
  job.steps.push_back(step);
}

void PlanAnimate(const BatchManifest& m, const std::string& animated, BatchJob& job) {
  using namespace cli;
  BatchJobOutputs& out = job.outputs;
  out.animation = job.folder + "/animation";
  BatchStep step{kAnimateCommand,
                 {kAnimateCommand, kMannequin, animated, kData, out.motion, kOut, out.animation,
                  kFormat, m.animate_format, kStride, std::to_string(m.animate_stride)},
                 {animated, out.motion}};
  if (!out.patches.empty()) {
    step.args.push_back(kPatches);
    step.args.push_back(out.patches);
    step.inputs.push_back(out.patches);  // inside the job: ordering only, not the hash
  }
  AppendFlags(m, kAnimateCommand, step);
  job.steps.push_back(step);
}

void PlanRender(const BatchManifest& m, const std::string& animated,
                const std::string& align_report, BatchJob& job) {
  using namespace cli;
  BatchJobOutputs& out = job.outputs;
  out.preview = job.folder + "/preview.png";
  BatchStep step{kRenderCommand,
                 {kRenderCommand, kMannequin, animated, kData, out.motion, kSheet,
                  std::to_string(m.render_sheet), kOut, out.preview},
                 {animated, out.motion}};
  if (!out.patches.empty()) {
    step.args.push_back(kPatches);
    step.args.push_back(out.patches);
    step.inputs.push_back(out.patches);  // inside the job: ordering only, not the hash
  }
  if (!align_report.empty()) {
    // render writes the residual bar chart beside the sheet (workflows/render.h).
    out.residual_chart = BesideOutput(out.preview, kResidualChartSuffix);
    step.args.push_back(kResiduals);
    step.args.push_back(align_report);
    step.inputs.push_back(align_report);
  }
  AppendFlags(m, kRenderCommand, step);
  job.steps.push_back(step);
}

// One job's steps in the fixed order; each step's outputs are named once, in `job.outputs`,
// and its arguments are built from them and from batch/cli_flags.h.
void PlanSteps(const BatchManifest& m, const BatchSubject& subject, const BatchMotion& motion,
               BatchJob& job) {
  using namespace cli;
  BatchJobOutputs& out = job.outputs;
  out.mannequin = subject.mannequin;
  if (!subject.mesh.empty()) PlanSegment(m, subject, job);
  const std::string model = PlanCalibrate(m, subject, motion, job);
  const std::string retargeted = PlanMotion(m, subject, motion, model, job);
  std::string animated = out.mannequin;
  std::string align_report;
  if (!retargeted.empty()) {
    animated = out.aligned = retargeted;
  } else if (Wants(m, kAlignCommand)) {
    align_report = PlanAlign(m, job);
    animated = out.aligned;
  }
  if (Wants(m, kPatchesCommand)) PlanPatches(m, animated, job);
  if (Wants(m, kAnimateCommand)) PlanAnimate(m, animated, job);
  if (Wants(m, kRenderCommand)) PlanRender(m, animated, align_report, job);
}

}  // namespace

std::string JobLogFolder(const BatchJob& job) {
  return (std::filesystem::path(job.folder) / "logs").string();
}

std::vector<BatchJob> PlanBatch(const BatchManifest& m) {
  namespace fs = std::filesystem;
  std::vector<BatchJob> jobs;
  for (const BatchSubject& subject : m.subjects) {
    for (const BatchMotion& motion : m.motions) {
      BatchJob job;
      job.subject = subject.name;
      job.motion = motion.name;
      job.id = subject.name + "/" + motion.name;
      job.folder = (fs::path(m.output) / subject.name / motion.name).string();
      PlanSteps(m, subject, motion, job);
      jobs.push_back(std::move(job));
    }
  }
  std::sort(jobs.begin(), jobs.end(),
            [](const BatchJob& a, const BatchJob& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < jobs.size(); ++i) {
    if (jobs[i].id == jobs[i - 1].id) {
      throw Error(ErrorLocation{m.path, 0, "subjects/motions"},
                  "duplicate job '" + jobs[i].id + "'");
    }
  }
  return jobs;
}

std::vector<BatchJob> SelectShard(const std::vector<BatchJob>& jobs, int index, int count) {
  assert(count >= 1 && index >= 0 && index < count);
  std::vector<BatchJob> out;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (static_cast<int>(i % count) == index) out.push_back(jobs[i]);
  }
  return out;
}

}  // namespace mannequin
