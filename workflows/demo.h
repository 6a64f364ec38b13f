// `mannequin demo`: the whole pipeline on the project's fixtures as one batch job (calibrate
// the full-body DH model to the fixture mannequin, fk the walking history, align, patches,
// animate to .glb, contact sheet), run as `batch` runs its jobs (workflows/batch.h: resumable,
// each job's align metrics read back), then the summary as report.json and report.md. Unlike
// batch, steps that share no written file run at once (animate beside render) and, when the
// caller gives run_in_fork, each step is a fork of this process (batch/runner.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "batch/manifest.h"
#include "batch/plan.h"
#include "io/batch/summary_file.h"
#include "workflows/workflow.h"

namespace mannequin {

// `fixtures` is the fixtures folder; the job writes under `output`/fixture/walk/.
BatchManifest DemoManifest(const std::string& fixtures, const std::string& output);

struct DemoRequest {
  std::string out = "out/demo";  // output folder (the job's folder and the reports)
  std::string fixtures;          // the project's fixtures folder
  std::string executable;        // the mannequin binary each step runs
  std::string tool_version;      // part of the job hash and of the summary
  bool force = false;            // rerun every step even when its inputs are unchanged
  int parallel_steps = 2;        // steps run at once when neither reads what the other writes
  // Runs one step's arguments in a fork of this process (BatchRunOptions::run_in_fork); unset:
  // each step starts `executable`.
  std::function<int(const std::vector<std::string>& args)> run_in_fork;
  std::function<void()> warm_up;  // BatchRunOptions::warm_up (with run_in_fork)
};

struct DemoResult {
  BatchSummary summary;       // one job
  BatchJob job;               // as planned: its folder, steps, and the outputs' names
  std::string animation_glb;  // the .glb the animate step wrote ("" if none)
  std::string report_json, report_markdown;
  int exit_code = 0;  // BatchExitCode of the job
};

DemoResult RunDemo(const DemoRequest& request, const WorkflowLog& log = {});

// The summary reports, then the job's files as the planner names them.
std::vector<WorkflowOutput> DemoOutputs(const DemoRequest& request);

}  // namespace mannequin
