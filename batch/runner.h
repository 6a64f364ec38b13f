// Runs batch jobs in parallel on the local cores. Each step is a child process of the CLI
// (stdout and stderr to a log file per step), so a failing or crashing job is isolated. A job's
// steps that do not touch each other's files may run at once (StepPrerequisites).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "batch/plan.h"

namespace mannequin {

enum class JobStatus {
  kOk,          // every step exited 0
  kGateFailed,  // a gated step (align) exited 1; the remaining steps still ran
  kBadInput,    // a step exited 2 (bad input); the job stopped there
  kFailed,      // a step crashed or exited otherwise; the job stopped there
};

const char* JobStatusName(JobStatus status);

// Runs `executable args...` in the current environment with stdin from /dev/null and stdout and
// stderr to the file `log` (truncated), and waits: its exit code, -1 when it could not start or
// was killed by a signal.
int RunProcess(const std::string& executable, const std::vector<std::string>& args,
               const std::string& log);  // "ok", "gate_failed", "bad_input", "failed"

struct StepOutcome {
  std::string name;
  int exit_code = 0;  // -1 when killed by a signal or not started
  double time_s = 0.0;
  std::string log;      // path of the step's log file
  std::string message;  // last non-empty line of the log when the step did not succeed
};

struct JobOutcome {
  std::string id, subject, motion, folder;
  JobStatus status = JobStatus::kOk;
  bool skipped = false;  // unchanged since a previous run: outcome taken from its record
  double time_s = 0.0;
  std::string hash;  // content hash of tool version, command lines and inputs
  std::vector<StepOutcome> steps;
  std::optional<double> rms, max;  // from the job's align report, when it has one (io/ fills)
};

struct BatchRunOptions {
  std::string executable;    // the mannequin binary that runs each step
  std::string tool_version;  // part of every job hash
  int parallel_jobs = 1;     // jobs run at once (-j)
  int parallel_steps = 1;    // steps of one job run at once, at most (1: one after another)
  bool force = false;        // rerun jobs even when unchanged
  // Previous outcome recorded in a job folder, if any (io/ reads it).
  std::function<std::optional<JobOutcome>(const BatchJob&)> load_record;
  // Records an outcome in its job folder (io/ writes it).
  std::function<void(const JobOutcome&)> save_record;
  // Called after each job finishes, from worker threads (serialised by the runner).
  std::function<void(const JobOutcome&, int done, int total)> on_job_done;
  // When set and the jobs run one at a time (no worker threads, so no lock another thread
  // holds is copied), each step's child is a fork of this process that calls it with the
  // step's arguments and exits with what it returns: the CLI's start-up (loading, relocating,
  // static set-up: ~10 ms of CPU per step) is not repeated. Unset: `executable` is started.
  std::function<int(const std::vector<std::string>& args)> run_in_fork;
  // With run_in_fork: called once in this process while the first step runs (an idle core),
  // so that the forks of later steps inherit what it loads (e.g. a plugin). What it throws is
  // ignored; it must start no thread (then later steps are started, not forked).
  std::function<void()> warm_up;

  void Check() const;
};

// The hash a job would have now (tool version, every step's arguments, input contents
// outside the job's own folder).
std::string JobHash(const BatchJob& job, const std::string& tool_version);

// For each step of `job`, the earlier steps it waits for: those with which it shares a path
// inside the job's folder (the same path, or one inside the other) that either of them writes.
// A step reads the paths its `inputs` list and writes its other arguments under the folder.
std::vector<std::vector<std::size_t>> StepPrerequisites(const BatchJob& job);

// Runs (or skips) every job; outcomes in the order of `jobs`. Steps run at once still report
// as if run in order: after a step that stops the job, no later step is recorded.
std::vector<JobOutcome> RunBatch(const std::vector<BatchJob>& jobs, const BatchRunOptions& options);

}  // namespace mannequin
