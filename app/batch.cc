// mannequin batch MANIFEST.yaml [-j N] [--shard I/N] [--force]: every (subject, motion) job
// of a manifest, in parallel, resumable; `mannequin batch merge` combines shard summaries.
// The workflow is workflows/batch.h.
#include "workflows/batch.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "app/commands.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "core/error.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {
namespace {

// "batch: 3 jobs: 2 ok, 1 gate failed, 0 bad input, 0 failed (1 unchanged and skipped); ..."
void PrintCounts(const BatchResult& result) {
  int counts[4] = {0, 0, 0, 0}, skipped = 0;
  for (const auto& j : result.summary.jobs) {
    ++counts[static_cast<int>(j.status)];
    skipped += j.skipped;
  }
  std::cout << "batch: " << result.summary.jobs.size() << " jobs: " << counts[0] << " ok, "
            << counts[1] << " gate failed, " << counts[2] << " bad input, " << counts[3]
            << " failed (" << skipped << " unchanged and skipped); summary " << result.summary_path
            << "\n";
}

}  // namespace

void AddBatchCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    BatchRequest run;
    BatchMergeRequest merge;
    BatchShardText shard;  // --shard I/N, parsed after
  };
  auto o = std::make_shared<Options>();
  o->run.parallel_jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* cmd = root.add_subcommand(
      name, "Run many subjects x motions from a manifest: jobs in parallel, resumable, shardable");
  cmd->add_option("manifest", o->run.manifest, "Batch manifest YAML (see io/batch/manifest_file.h)")
      ->check(ExistingFileCheck());
  AddOptionFlag(cmd, BatchRunFields(), "jobs", o->run, ShowingDefault());
  AddOptionFlag(cmd, BatchShardFields(), "shard", o->shard, {", e.g. $SLURM_ARRAY_TASK_ID/4"});
  AddOptionFlag(cmd, ForceFields<BatchRequest>(), "force", o->run, {" (each job)"});
  cmd->add_option(
      "--summary", o->run.summary,
      "Summary JSON (default <output>/summary.json, or summary-<I>-of-<N>.json for a shard)");
  cmd->add_option("--markdown", o->run.markdown, "Also write a Markdown table here");
  cmd->add_option("--junit", o->run.junit, "Also write a JUnit XML here (a testcase per job step)");

  CLI::App* merge = cmd->add_subcommand("merge", "Combine shard summaries into one summary");
  merge->add_option("summaries", o->merge.summaries, "Shard summary JSON files")
      ->required()
      ->check(ExistingFileCheck());
  merge->add_option("--out", o->merge.out, "Merged summary JSON")->required();
  merge->add_option("--markdown", o->merge.markdown, "Also write a Markdown table here");
  merge->add_option("--junit", o->merge.junit, "Also write a JUnit XML here");
  merge->callback([o, &exit_code] {
    // `batch --markdown M merge ...` as `batch merge --markdown M ...`.
    if (o->merge.markdown.empty()) o->merge.markdown = o->run.markdown;
    if (o->merge.junit.empty()) o->merge.junit = o->run.junit;
    const BatchResult merged = RunBatchMerge(o->merge, StderrLog());
    std::cout << "batch merge: " << merged.summary.jobs.size() << " jobs from "
              << o->merge.summaries.size() << " summaries -> " << o->merge.out << "\n";
    exit_code = merged.exit_code;
  });

  cmd->callback([o, cmd, &exit_code] {
    if (cmd->got_subcommand("merge")) return;
    BatchRequest& request = o->run;
    if (request.manifest.empty())
      throw Error("batch: give a manifest (mannequin batch MANIFEST.yaml)");
    if (!o->shard.shard.empty()) request.shard = ParseShard(o->shard.shard);
    request.executable = std::filesystem::read_symlink("/proc/self/exe").string();
    request.tool_version = MANNEQUIN_VERSION;
    const bool tty = ::isatty(STDERR_FILENO);
    request.on_job_done = [tty](const JobOutcome& j, int done, int total) {
      if (!tty) return;
      std::cerr << "[" << done << "/" << total << "] " << j.id << ": " << JobStatusName(j.status)
                << (j.skipped ? " (unchanged, skipped)" : "") << "\n";
    };
    const BatchResult result = RunBatchManifest(request, StderrLog());
    PrintCounts(result);
    exit_code = result.exit_code;
  });
}

}  // namespace mannequin::app
