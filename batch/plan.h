// Expands a manifest into jobs (one per subject x motion) with the exact command line of
// every step, and selects a shard of them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "batch/manifest.h"

namespace mannequin {

struct BatchStep {
  std::string name;                 // e.g. "align"
  std::vector<std::string> args;    // CLI arguments after the executable
  std::vector<std::string> inputs;  // files or folders whose content the step depends on
  bool gate = false;                // exit 1 means a quality gate failed, not an error
  // Files the runner writes before the step runs (path, text): a manifest's options file.
  std::vector<std::pair<std::string, std::string>> files = {};
};

// What a job's steps write, as the planner named it in their arguments (empty: the step is
// not planned). Callers (demo, reports) take the paths from here rather than spelling them.
struct BatchJobOutputs {
  std::string mannequin;       // the mannequin the job fits: segment's folder or the subject's
  std::string model;           // calibrated DH model (calibrate)
  std::string retarget;        // retarget's output folder (the whole chain, mocap motions)
  std::string motion;          // control-point data (control-points or fk), else the motion's
  std::string aligned;         // aligned mannequin folder (align)
  std::string patches;         // patches folder
  std::string animation;       // animation folder (animate)
  std::string preview;         // contact sheet (render)
  std::string residual_chart;  // residual bar chart (render, when align ran)
  std::vector<std::string> reports;  // each step's report JSON, in step order
};

struct BatchJob {
  std::string id;  // "<subject>/<motion>", unique, the sort key
  std::string subject;
  std::string motion;
  std::string folder;  // output folder of the job
  std::vector<BatchStep> steps;
  BatchJobOutputs outputs;
};

// The folder of a job's step logs (<folder>/logs/<step>.log, written by the runner).
std::string JobLogFolder(const BatchJob& job);

// All jobs, sorted by id. Throws Error for a manifest that cannot form a job (e.g. a
// joint-angle motion for a subject without a DH model).
std::vector<BatchJob> PlanBatch(const BatchManifest& manifest);

// Shard `index` of `count` (0 <= index < count): every job whose position in the sorted
// list is congruent to `index` modulo `count`. Deterministic; the shards partition the jobs.
std::vector<BatchJob> SelectShard(const std::vector<BatchJob>& jobs, int index, int count);

}  // namespace mannequin
