// `mannequin batch`: every (subject, motion) job of a manifest (io/batch/manifest_file.h),
// planned by batch/plan.h, run in parallel by batch/runner.h (resumable from the job records
// of io/batch/summary_file.h, one shard of N on request), then the summary JSON (and Markdown,
// JUnit) written; `batch merge` combines shard summaries into one.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "batch/plan.h"
#include "batch/runner.h"
#include "io/batch/summary_file.h"
#include "io/cli_values.h"
#include "workflows/workflow.h"

namespace mannequin {

struct BatchRequest {
  std::string manifest;        // batch manifest YAML
  std::string executable;      // the mannequin binary each step runs
  std::string tool_version;    // part of every job hash and of the summary
  int parallel_jobs = 1;       // jobs run at once
  std::optional<Shard> shard;  // run only this shard of the jobs
  bool force = false;          // rerun jobs even when their inputs are unchanged
  std::string summary;         // summary JSON ("" : <output>/summary.json, summary-I-of-N.json)
  std::string markdown;        // also a Markdown table ("" none)
  std::string junit;           // also a JUnit XML, a testcase per job step ("" none)
  // After each job, from worker threads (serialised by the runner); unset: nothing.
  std::function<void(const JobOutcome&, int done, int total)> on_job_done;
};

struct BatchResult {
  BatchSummary summary;
  std::string summary_path;  // where the summary JSON went
  int exit_code = 0;         // BatchExitCode of the jobs: 0 all ok, else the worst
};

// Planned jobs run as batch runs them (`run` with the job records of io/batch/summary_file.h:
// an unchanged job is skipped unless `run.force`), each job's align metrics read back. The
// demo runs its one job through it.
std::vector<JobOutcome> RunJobs(const std::vector<BatchJob>& jobs, BatchRunOptions run);

BatchResult RunBatchManifest(const BatchRequest& request, const WorkflowLog& log = {});

struct BatchMergeRequest {
  std::vector<std::string> summaries;  // shard summary JSON files
  std::string out;                     // merged summary JSON
  std::string markdown, junit;         // also these ("" none)
};

BatchResult RunBatchMerge(const BatchMergeRequest& request, const WorkflowLog& log = {});

// The summary JSON of a run whose manifest writes to `output` (its folder), and the others.
std::vector<WorkflowOutput> BatchOutputs(const BatchRequest& request, const std::string& output);

}  // namespace mannequin
