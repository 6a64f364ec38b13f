#include "batch/plan.h"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <filesystem>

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

}  // namespace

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
      const std::string dir = job.folder + "/";

      std::string mannequin = subject.mannequin;
      if (!subject.mesh.empty()) {
        mannequin = dir + "mannequin";
        if (!Wants(m, "segment")) {
          throw Error(ErrorLocation{m.path, 0, "subjects." + subject.name},
                      "a subject given as a mesh needs the 'segment' step");
        }
        BatchStep step{"segment",
                       {"segment", "--mesh", subject.mesh, "--landmarks", subject.landmarks,
                        "--out", mannequin, "--report", dir + "segment.json"},
                       {subject.mesh, subject.landmarks}};
        step.args.insert(step.args.end(), subject.segment_args.begin(), subject.segment_args.end());
        job.steps.push_back(step);
      }

      std::string model = subject.model;
      if (motion.kind == MotionKind::kAngles) {
        if (subject.model.empty()) {
          throw Error(ErrorLocation{m.path, 0, "subjects." + subject.name + ".model"},
                      "motion '" + motion.name + "' is a joint-angle history and needs a DH model");
        }
        if (Wants(m, "calibrate")) {
          model = dir + "model.yaml";
          BatchStep step{"calibrate",
                         {"calibrate", "--model", subject.model, "--mannequin", mannequin, "--out",
                          model, "--report", dir + "calibrate.json"},
                         {subject.model, mannequin}};
          if (subject.stature) {
            step.args.push_back("--stature");
            step.args.push_back(Num(*subject.stature));
          }
          job.steps.push_back(step);
        }
      }

      std::string data = motion.path;
      if (motion.kind != MotionKind::kData && Wants(m, "control-points")) {
        data = dir + "motion.dat";
        BatchStep step;
        step.name = "control-points";
        if (motion.kind == MotionKind::kAngles) {
          // `fk` is the SPEC 7 contract for DH histories (same output as control-points --from dh).
          step.args = {"fk", "--model", model, "--angles", motion.path, "--out", data};
          step.inputs = {model, motion.path};
        } else {
          step.args = {"control-points", "--from",   "mocap", "--mocap", motion.path,
                       "--map",          motion.map, "--out", data};
          step.inputs = {motion.path, motion.map};
        }
        step.args.insert(step.args.end(), motion.control_point_args.begin(),
                         motion.control_point_args.end());
        job.steps.push_back(step);
      } else if (motion.kind != MotionKind::kData) {
        throw Error(ErrorLocation{m.path, 0, "steps"},
                    "motion '" + motion.name + "' needs the 'control-points' step");
      }

      std::string animated = mannequin;
      if (Wants(m, "align")) {
        animated = dir + "aligned";
        BatchStep step{"align",
                       {"align", "--mannequin", mannequin, "--targets", data, "--out", animated,
                        "--report", dir + "align.json", "--junit", dir + "align.xml"},
                       {mannequin, data},
                       true};
        if (m.gates.max_rms) {
          step.args.push_back("--max-rms");
          step.args.push_back(Num(*m.gates.max_rms));
        }
        if (m.gates.max_error) {
          step.args.push_back("--max-error");
          step.args.push_back(Num(*m.gates.max_error));
        }
        step.args.insert(step.args.end(), m.align_args.begin(), m.align_args.end());
        job.steps.push_back(step);
      }
      // Patches go to their own folder so the aligned mannequin stays the 15 segments.
      const std::string patches = dir + "patches";
      if (Wants(m, "patches")) {
        job.steps.push_back({"patches",
                             {"patches", "--mannequin", animated, "--out", patches, "--report",
                              dir + "patches.json"},
                             {animated}});
      }
      if (Wants(m, "animate")) {
        BatchStep step{
            "animate",
            {"animate", "--mannequin", animated, "--data", data, "--out", dir + "animation",
             "--format", m.animate_format, "--stride", std::to_string(m.animate_stride)},
            {animated, data}};
        if (Wants(m, "patches")) {
          step.args.push_back("--patches");
          step.args.push_back(patches);
        }
        job.steps.push_back(step);
      }
      if (Wants(m, "render")) {
        BatchStep step{"render",
                       {"render", "--mannequin", animated, "--data", data, "--sheet", "6", "--out",
                        dir + "preview.png"},
                       {animated, data}};
        if (Wants(m, "patches")) {
          step.args.push_back("--patches");
          step.args.push_back(patches);
        }
        if (Wants(m, "align")) {  // the residual bar chart goes to preview_residuals.png
          step.args.push_back("--residuals");
          step.args.push_back(dir + "align.json");
        }
        job.steps.push_back(step);
      }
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
