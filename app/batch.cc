// mannequin batch MANIFEST.yaml [-j N] [--shard I/N] [--force]: every (subject, motion) job
// of a manifest, in parallel, resumable; `mannequin batch merge` combines shard summaries.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "app/commands.h"
#include "app/file_options.h"
#include "batch/plan.h"
#include "batch/runner.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/batch/manifest_file.h"
#include "io/batch/summary_file.h"
#include "io/text_reader.h"

namespace mannequin::app {
namespace {

namespace fs = std::filesystem;

std::pair<int, int> ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  const ErrorLocation where{"--shard", 0, ""};
  if (slash == std::string::npos)
    throw Error(where, "expected I/N (0 <= I < N), got '" + text + "'");
  const long long i = ParseInteger(text.substr(0, slash), where);
  const long long n = ParseInteger(text.substr(slash + 1), where);
  if (n < 1 || i < 0 || i >= n)
    throw Error(where, "expected I/N with 0 <= I < N, got '" + text + "'");
  return {static_cast<int>(i), static_cast<int>(n)};
}

void WriteSummaries(const BatchSummary& summary, const std::string& json_path,
                    const std::string& markdown, const std::string& junit) {
  WriteStringAtomically(json_path, SummaryJson(summary));
  if (!markdown.empty()) WriteStringAtomically(markdown, SummaryMarkdown(summary));
  if (!junit.empty()) WriteStringAtomically(junit, SummaryJUnit(summary));
}

}  // namespace

void AddBatchCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string manifest;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::string shard;
    bool force = false;
    std::string summary, markdown, junit;
    std::vector<std::string> merge_inputs;
    std::string merge_out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "batch",
      "Run many subjects x motions from a manifest: jobs in parallel, resumable, shardable");
  cmd->add_option("manifest", o->manifest, "Batch manifest YAML (see io/batch/manifest_file.h)")
      ->check(ExistingFileCheck());
  cmd->add_option("-j,--jobs", o->jobs, "Jobs to run at once")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--shard", o->shard,
                  "Run only shard I of N (I/N, 0 <= I < N), e.g. $SLURM_ARRAY_TASK_ID/4");
  cmd->add_flag("--force", o->force, "Rerun jobs even when their inputs are unchanged");
  cmd->add_option(
      "--summary", o->summary,
      "Summary JSON (default <output>/summary.json, or summary-<I>-of-<N>.json for a shard)");
  cmd->add_option("--markdown", o->markdown, "Also write a Markdown table here");
  cmd->add_option("--junit", o->junit, "Also write a JUnit XML here (a testcase per job step)");

  CLI::App* merge = cmd->add_subcommand("merge", "Combine shard summaries into one summary");
  merge->add_option("summaries", o->merge_inputs, "Shard summary JSON files")
      ->required()
      ->check(ExistingFileCheck());
  merge->add_option("--out", o->merge_out, "Merged summary JSON")->required();
  merge->add_option("--markdown", o->markdown, "Also write a Markdown table here");
  merge->add_option("--junit", o->junit, "Also write a JUnit XML here");
  merge->callback([o, &exit_code] {
    std::vector<BatchSummary> shards;
    for (const auto& path : o->merge_inputs)
      shards.push_back(ParseSummaryJson(path, ReadTextFile(path)));
    const BatchSummary merged = MergeSummaries(shards, o->merge_inputs);
    WriteSummaries(merged, o->merge_out, o->markdown, o->junit);
    std::cout << "batch merge: " << merged.jobs.size() << " jobs from " << shards.size()
              << " summaries -> " << o->merge_out << "\n";
    exit_code = BatchExitCode(merged.jobs);
  });

  cmd->callback([o, cmd, &exit_code] {
    if (cmd->got_subcommand("merge")) return;
    if (o->manifest.empty()) throw Error("batch: give a manifest (mannequin batch MANIFEST.yaml)");
    const BatchManifest manifest = ReadManifestFile(o->manifest);
    std::vector<BatchJob> jobs = PlanBatch(manifest);
    std::string summary_path = o->summary;
    BatchSummary summary;
    summary.tool_version = MANNEQUIN_VERSION;
    summary.manifest = fs::path(o->manifest).filename().string();
    if (!o->shard.empty()) {
      const auto [index, count] = ParseShard(o->shard);
      jobs = SelectShard(jobs, index, count);
      summary.shard = std::to_string(index) + "/" + std::to_string(count);
      if (summary_path.empty()) {
        summary_path = (fs::path(manifest.output) / ("summary-" + std::to_string(index) + "-of-" +
                                                     std::to_string(count) + ".json"))
                           .string();
      }
    }
    if (summary_path.empty()) summary_path = (fs::path(manifest.output) / "summary.json").string();

    BatchRunOptions run;
    run.executable = fs::read_symlink("/proc/self/exe").string();
    run.tool_version = MANNEQUIN_VERSION;
    run.parallel_jobs = o->jobs;
    run.force = o->force;
    UseJobRecords(run);
    const bool tty = ::isatty(STDERR_FILENO);
    run.on_job_done = [tty](const JobOutcome& j, int done, int total) {
      if (!tty) return;
      std::cerr << "[" << done << "/" << total << "] " << j.id << ": " << JobStatusName(j.status)
                << (j.skipped ? " (unchanged, skipped)" : "") << "\n";
    };
    summary.jobs = RunBatch(jobs, run);
    for (auto& j : summary.jobs) ReadAlignMetrics(j);
    WriteSummaries(summary, summary_path, o->markdown, o->junit);
    int counts[4] = {0, 0, 0, 0}, skipped = 0;
    for (const auto& j : summary.jobs) {
      ++counts[static_cast<int>(j.status)];
      skipped += j.skipped;
    }
    std::cout << "batch: " << summary.jobs.size() << " jobs: " << counts[0] << " ok, " << counts[1]
              << " gate failed, " << counts[2] << " bad input, " << counts[3] << " failed ("
              << skipped << " unchanged and skipped); summary " << summary_path << "\n";
    exit_code = BatchExitCode(summary.jobs);
  });
}

}  // namespace mannequin::app
