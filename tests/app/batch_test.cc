// `mannequin batch` end to end on the fixture mannequin: parallel jobs, isolated failures,
// resume, shards + merge equal to one unsharded run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "io/batch/summary_file.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"
#include "workflows/batch_steps.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::FixturePath;
using testing::RunCli;

// Three subjects (copies of the fixture) x two good motions + one whose data file is missing.
std::string WriteManifest(const fs::path& dir) {
  const std::string mannequin = FixturePath("mannequin");
  const std::string data = FixturePath("mannequin/control_points.dat");
  std::ofstream out(dir / "manifest.yaml");
  out << "output: out\nsteps: [animate]\nanimate: {format: seg}\nsubjects:\n";
  for (const char* s : {"ann", "ben", "cat"})
    out << "  - {name: " << s << ", mannequin: " << mannequin << "}\n";
  out << "motions:\n  - {name: still, data: " << data << "}\n  - {name: again, data: " << data
      << "}\n  - {name: broken, data: missing.dat}\n";
  return (dir / "manifest.yaml").string();
}

BatchSummary ReadSummary(const fs::path& path) {
  return ParseSummaryJson(path.string(), ReadTextFile(path.string()));
}

TEST(BatchCli, RunsEveryJobIsolatesBadInputAndResumes) {
  const fs::path dir = testing::TempDir("batch_cli");
  const std::string manifest = WriteManifest(dir);
  const auto first = RunCli({"batch", manifest, "-j", "2"});
  EXPECT_EQ(first.exit_code, 2) << first.out << first.err;  // the broken motion is bad input
  const BatchSummary s = ReadSummary(dir / "out" / "summary.json");
  ASSERT_EQ(s.jobs.size(), 9u);
  int ok = 0, bad = 0;
  for (const auto& j : s.jobs) {
    if (j.motion == "broken") {
      EXPECT_EQ(j.status, JobStatus::kBadInput) << j.id;
      EXPECT_NE(j.steps.back().message.find("missing.dat"), std::string::npos)
          << j.steps.back().message;
      ++bad;
    } else {
      EXPECT_EQ(j.status, JobStatus::kOk)
          << j.id << ": " << (j.steps.empty() ? "" : j.steps.back().message);
      EXPECT_TRUE(fs::exists(fs::path(j.folder) / "animation")) << j.id;
      ++ok;
    }
  }
  EXPECT_EQ(ok, 6);
  EXPECT_EQ(bad, 3);

  // Unchanged jobs are skipped; the broken ones run again.
  const auto second = RunCli({"batch", manifest, "-j", "2"});
  EXPECT_EQ(second.exit_code, 2);
  EXPECT_NE(second.out.find("(6 unchanged and skipped)"), std::string::npos) << second.out;
}

TEST(BatchCli, ShardsPlusMergeEqualOneUnshardedRun) {
  const fs::path dir = testing::TempDir("batch_shards");
  const std::string manifest = WriteManifest(dir);
  std::vector<std::string> merge_args = {"batch", "merge"};
  for (int i = 0; i < 4; ++i) {
    const std::string shard = std::to_string(i) + "/4";
    const auto r = RunCli({"batch", manifest, "--shard", shard});
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << shard << r.err;  // 2: holds a broken job
    merge_args.push_back((dir / "out" / ("summary-" + std::to_string(i) + "-of-4.json")).string());
  }
  merge_args.insert(merge_args.end(), {"--out", (dir / "merged.json").string(), "--junit",
                                       (dir / "merged.xml").string()});
  const auto merged_run = RunCli(merge_args);
  EXPECT_EQ(merged_run.exit_code, 2) << merged_run.err;
  const auto whole_run =
      RunCli({"batch", manifest, "--force", "--summary", (dir / "whole.json").string()});
  EXPECT_EQ(whole_run.exit_code, 2);

  const BatchSummary merged = ReadSummary(dir / "merged.json");
  const BatchSummary whole = ReadSummary(dir / "whole.json");
  ASSERT_EQ(merged.jobs.size(), whole.jobs.size());
  for (std::size_t i = 0; i < whole.jobs.size(); ++i) {
    const JobOutcome &m = merged.jobs[i], &w = whole.jobs[i];
    EXPECT_EQ(m.id, w.id);
    EXPECT_EQ(m.status, w.status) << w.id;
    EXPECT_EQ(m.hash, w.hash) << w.id;
    EXPECT_EQ(m.folder, w.folder);
    ASSERT_EQ(m.steps.size(), w.steps.size()) << w.id;
    for (std::size_t k = 0; k < w.steps.size(); ++k)
      EXPECT_EQ(m.steps[k].exit_code, w.steps[k].exit_code);
  }
  std::ifstream xml(dir / "merged.xml");
  const std::string junit((std::istreambuf_iterator<char>(xml)), std::istreambuf_iterator<char>());
  EXPECT_NE(junit.find("tests=\"9\" failures=\"3\""), std::string::npos) << junit;
}

TEST(BatchCli, BadShardAndManifestAreUsageErrors) {
  const fs::path dir = testing::TempDir("batch_bad");
  const std::string manifest = WriteManifest(dir);
  const auto shard = RunCli({"batch", manifest, "--shard", "4/4"});
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.err.find("--shard"), std::string::npos) << shard.err;
  std::ofstream(dir / "bad.yaml")
      << "steps: [align]\nsubjects: [{name: a, mannequin: m, colour: red}]\n";
  const auto bad = RunCli({"batch", (dir / "bad.yaml").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.yaml:2"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "out"));  // nothing written for a manifest that did not parse
}

// Every key a step block takes becomes a flag its command declares (the manifest and the CLI
// read one registration, workflows/batch_steps.h), and a value the command refuses is refused
// when the manifest is read, with the command's own message and before any job runs.
TEST(BatchCli, StepBlockKeysAreTheCommandsFlagsWithItsChecks) {
  for (const auto& [step, keys] : BatchStepOptionKeys()) {
    const auto help = RunCli({step, "--help"});
    ASSERT_EQ(help.exit_code, 0) << step << help.err;
    const std::string flat = std::regex_replace(help.out, std::regex("\\s+"), " ");
    for (const std::string& flag : keys.FlagNames()) {
      EXPECT_NE(flat.find(" " + flag + " "), std::string::npos) << step << " " << flag;
    }
  }
  const fs::path dir = testing::TempDir("batch_keys");
  const std::string mesh = FixturePath("mannequin/head.seg");
  std::ofstream(dir / "scale.yaml") << "steps: [segment]\nsubjects:\n  - {name: a, mesh: " << mesh
                                    << ", landmarks: auto,\n     segment: {scale: -1}}\n"
                                    << "motions: [{name: w, data: w.dat}]\n";
  const auto bad = RunCli({"batch", (dir / "scale.yaml").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("scale.yaml:4: subjects.a.segment.scale: expected a factor > 0"),
            std::string::npos)
      << bad.err;
  const auto cli =
      RunCli({"segment", "--mesh", mesh, "--scale", "-1", "--out", (dir / "seg").string()});
  EXPECT_EQ(cli.exit_code, 2);
  EXPECT_NE(cli.err.find("--scale: expected a factor > 0"), std::string::npos) << cli.err;
  EXPECT_FALSE(fs::exists(dir / "batch-out"));
}

// A frame selection or gap policy in a step block is refused when the manifest is read (exit 2,
// nothing run), naming the file, line and key, with the message the command's flag gives.
TEST(BatchCli, FramesAndGapsKeysAreCheckedAtLoadAsTheFlagsAre) {
  const fs::path dir = testing::TempDir("batch_frame_keys");
  const std::string mannequin = FixturePath("mannequin");
  std::ofstream(dir / "frames.yaml") << "steps: [render]\nrender: {frames: \"5:2\"}\n"
                                     << "subjects: [{name: f, mannequin: " << mannequin << "}]\n"
                                     << "motions: [{name: w, data: w.dat}]\n";
  const auto bad = RunCli({"batch", (dir / "frames.yaml").string()});
  EXPECT_EQ(bad.exit_code, 2);
  const std::string why = "the range '5:2' holds no frame (B is exclusive)";
  EXPECT_NE(bad.err.find("frames.yaml:2: render.frames: " + why), std::string::npos) << bad.err;
  const auto cli = RunCli(
      {"render", "--mannequin", mannequin, "--frames", "5:2", "--out", (dir / "x.png").string()});
  EXPECT_EQ(cli.exit_code, 2);
  EXPECT_NE(cli.err.find("--frames: " + why), std::string::npos) << cli.err;
  std::ofstream(dir / "gaps.yaml") << "steps: [control-points]\n"
                                   << "subjects: [{name: f, mannequin: " << mannequin << "}]\n"
                                   << "motions:\n  - {name: w, mocap: w.bvh, map: cmu,\n"
                                   << "     control_points: {gaps: \"fill:x\"}}\n";
  const auto gaps = RunCli({"batch", (dir / "gaps.yaml").string()});
  EXPECT_EQ(gaps.exit_code, 2);
  EXPECT_NE(gaps.err.find("gaps.yaml:5: motions.w.control_points.gaps: "), std::string::npos)
      << gaps.err;
  EXPECT_FALSE(fs::exists(dir / "batch-out"));
}

// An align block's flag keys and file keys run as align takes them: the flags on its command
// line, the file keys as its --config in the job's folder.
TEST(BatchCli, AlignBlockRunsWithItsFlagsAndOptionsFile) {
  const fs::path dir = testing::TempDir("batch_align_keys");
  std::ofstream(dir / "m.yaml") << "output: out\nsteps: [align]\n"
                                << "align: {loss: huber, max_iterations: 40, target_sigma: 0.004}\n"
                                << "subjects: [{name: f, mannequin: " << FixturePath("mannequin")
                                << "}]\nmotions: [{name: still, data: "
                                << FixturePath("mannequin/control_points.dat") << "}]\n";
  const auto r = RunCli({"batch", (dir / "m.yaml").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const fs::path job = dir / "out" / "f" / "still";
  EXPECT_NE(ReadTextFile((job / "align_options.yaml").string()).find("target_sigma: 0.004"),
            std::string::npos);
  EXPECT_NE(ReadTextFile((job / "align.json").string()).find("huber"), std::string::npos);
}

}  // namespace
}  // namespace mannequin
