#include "workflows/batch.h"

#include <filesystem>

#include "batch/plan.h"
#include "batch/runner.h"
#include "io/atomic_file.h"
#include "io/batch/manifest_file.h"
#include "io/text_reader.h"
#include "workflows/batch_steps.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

std::string SummaryPath(const BatchRequest& request, const std::string& output) {
  if (!request.summary.empty()) return request.summary;
  if (!request.shard) return (fs::path(output) / "summary.json").string();
  return (fs::path(output) / ("summary-" + std::to_string(request.shard->index) + "-of-" +
                              std::to_string(request.shard->count) + ".json"))
      .string();
}

void WriteSummaries(const BatchSummary& summary, const std::string& json_path,
                    const std::string& markdown, const std::string& junit) {
  WriteStringAtomically(json_path, SummaryJson(summary));
  if (!markdown.empty()) WriteStringAtomically(markdown, SummaryMarkdown(summary));
  if (!junit.empty()) WriteStringAtomically(junit, SummaryJUnit(summary));
}

}  // namespace

std::vector<JobOutcome> RunJobs(const std::vector<BatchJob>& jobs, BatchRunOptions run) {
  UseJobRecords(run);
  std::vector<JobOutcome> outcomes = RunBatch(jobs, run);
  for (auto& j : outcomes) ReadAlignMetrics(j);
  return outcomes;
}

BatchResult RunBatchManifest(const BatchRequest& request, const WorkflowLog&) {
  const BatchManifest manifest = ReadManifestFile(request.manifest, BatchStepOptionKeys());
  std::vector<BatchJob> jobs = PlanBatch(manifest);
  BatchResult result;
  result.summary.tool_version = request.tool_version;
  result.summary.manifest = fs::path(request.manifest).filename().string();
  if (request.shard) {
    jobs = SelectShard(jobs, request.shard->index, request.shard->count);
    result.summary.shard =
        std::to_string(request.shard->index) + "/" + std::to_string(request.shard->count);
  }
  result.summary_path = SummaryPath(request, manifest.output);
  BatchRunOptions run;
  run.executable = request.executable;
  run.tool_version = request.tool_version;
  run.parallel_jobs = request.parallel_jobs;
  run.force = request.force;
  run.on_job_done = request.on_job_done;
  result.summary.jobs = RunJobs(jobs, run);
  WriteSummaries(result.summary, result.summary_path, request.markdown, request.junit);
  result.exit_code = BatchExitCode(result.summary.jobs);
  return result;
}

BatchResult RunBatchMerge(const BatchMergeRequest& request, const WorkflowLog&) {
  std::vector<BatchSummary> shards;
  for (const auto& path : request.summaries)
    shards.push_back(ParseSummaryJson(path, ReadTextFile(path)));
  BatchResult result;
  result.summary = MergeSummaries(shards, request.summaries);
  result.summary_path = request.out;
  WriteSummaries(result.summary, request.out, request.markdown, request.junit);
  result.exit_code = BatchExitCode(result.summary.jobs);
  return result;
}

std::vector<WorkflowOutput> BatchOutputs(const BatchRequest& request, const std::string& output) {
  return NonEmptyOutputs({{"summary", SummaryPath(request, output)},
                          {"markdown", request.markdown},
                          {"junit", request.junit}});
}

}  // namespace mannequin
