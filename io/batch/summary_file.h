// Batch summaries: one JSON over all jobs (read back by `batch merge`), a Markdown table,
// a JUnit XML (a testcase per job and per gate), and the per-job record kept beside a job's
// outputs for resuming.
#pragma once

#include <string>
#include <vector>

#include "batch/runner.h"

namespace mannequin {

struct BatchSummary {
  std::string tool_version;
  std::string manifest;
  std::string shard;             // "I/N", or empty for a whole run or a merge
  std::vector<JobOutcome> jobs;  // sorted by id
};

// {"tool_version", "manifest", "shard", "counts": {"ok", "gate_failed", "bad_input",
//  "failed", "skipped"}, "jobs": [{"id", "subject", "motion", "folder", "status", "skipped",
//  "hash", "time_s", "rms", "max", "steps": [{"name", "exit_code", "time_s", "log",
//  "message"}]}]}
std::string SummaryJson(const BatchSummary& summary);
BatchSummary ParseSummaryJson(const std::string& name, const std::string& text);
std::string SummaryMarkdown(const BatchSummary& summary);
std::string SummaryJUnit(const BatchSummary& summary);

// Combines shard summaries into one: jobs of every shard, sorted by id; a job id present in
// two summaries is an error (shards must partition the jobs).
BatchSummary MergeSummaries(const std::vector<BatchSummary>& shards,
                            const std::vector<std::string>& names);

// The job record in <folder>/.mannequin-job.json.
std::optional<JobOutcome> ReadJobRecord(const std::string& folder);
void WriteJobRecord(const JobOutcome& outcome);
// Fills rms and max from <folder>/align.json when it exists; a report that cannot be read
// (io/report/align_report_reader.h) becomes an "align report" step carrying the error.
void ReadAlignMetrics(JobOutcome& outcome);

// Lets `options` resume from and record to the job records above (with align metrics).
void UseJobRecords(BatchRunOptions& options);

// 0 all ok; 1 a gate failed; 2 any job had bad input or failed.
int BatchExitCode(const std::vector<JobOutcome>& jobs);

}  // namespace mannequin
