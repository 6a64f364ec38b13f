#include "io/batch/summary_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

JobOutcome Outcome(const std::string& id, JobStatus status, std::optional<double> rms = {}) {
  JobOutcome j;
  j.id = id;
  j.subject = id.substr(0, id.find('/'));
  j.motion = id.substr(id.find('/') + 1);
  j.folder = "/out/" + id;
  j.status = status;
  j.hash = "h" + id;
  j.time_s = 1.5;
  j.rms = rms;
  j.steps.push_back({"align", status == JobStatus::kGateFailed ? 1 : 0, 0.25,
                     "/out/" + id + "/logs/align.log",
                     status == JobStatus::kGateFailed ? "rms 0.02 m over 0.01 m" : ""});
  return j;
}

BatchSummary Whole() {
  BatchSummary s;
  s.tool_version = "0.1.0";
  s.manifest = "m.yaml";
  for (const char* id : {"a/run", "a/walk", "b/run", "b/walk", "c/run"})
    s.jobs.push_back(Outcome(id, JobStatus::kOk, 0.004));
  s.jobs[3] = Outcome("b/walk", JobStatus::kGateFailed, 0.02);
  return s;
}

TEST(SummaryJson, RoundTripsEveryField) {
  const BatchSummary s = Whole();
  const BatchSummary back = ParseSummaryJson("s.json", SummaryJson(s));
  EXPECT_EQ(SummaryJson(back), SummaryJson(s));
  ASSERT_EQ(back.jobs.size(), 5u);
  EXPECT_EQ(back.jobs[3].status, JobStatus::kGateFailed);
  EXPECT_DOUBLE_EQ(*back.jobs[3].rms, 0.02);
  EXPECT_EQ(back.jobs[3].steps[0].message, "rms 0.02 m over 0.01 m");
}

TEST(MergeSummaries, ShardsMergeToTheUnshardedSummary) {
  const BatchSummary whole = Whole();
  for (int count = 1; count <= 5; ++count) {
    std::vector<BatchSummary> shards(count);
    std::vector<std::string> names;
    for (int i = 0; i < count; ++i) {
      shards[i].tool_version = whole.tool_version;
      shards[i].manifest = whole.manifest;
      shards[i].shard = std::to_string(i) + "/" + std::to_string(count);
      names.push_back("s" + std::to_string(i));
    }
    for (std::size_t k = 0; k < whole.jobs.size(); ++k)
      shards[k % count].jobs.push_back(whole.jobs[k]);
    // Through JSON, as `batch merge` reads shard files.
    for (auto& s : shards) s = ParseSummaryJson("s", SummaryJson(s));
    EXPECT_EQ(SummaryJson(MergeSummaries(shards, names)), SummaryJson(whole)) << count;
  }
}

TEST(MergeSummaries, OverlappingOrForeignShardsAreErrors) {
  BatchSummary a = Whole(), b = Whole();
  EXPECT_THROW(MergeSummaries({a, b}, {"a.json", "b.json"}), Error);
  b.jobs.clear();
  b.manifest = "other.yaml";
  EXPECT_THROW(MergeSummaries({a, b}, {"a.json", "b.json"}), Error);
}

TEST(SummaryJUnit, OneTestcasePerJobStepFailuresNamed) {
  const std::string xml = SummaryJUnit(Whole());
  EXPECT_NE(xml.find("tests=\"5\" failures=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("classname=\"b/walk\" name=\"align (gate)\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("rms 0.02 m over 0.01 m"), std::string::npos);
}

TEST(SummaryMarkdown, HasARowPerJobInMillimetres) {
  const std::string md = SummaryMarkdown(Whole());
  EXPECT_NE(md.find("| b/walk | gate_failed | 20.0"), std::string::npos) << md;
  EXPECT_NE(md.find("| a/run | ok | 4.0"), std::string::npos) << md;
}

TEST(BatchExitCode, BadInputBeatsGateBeatsOk) {
  std::vector<JobOutcome> jobs = {Outcome("a/m", JobStatus::kOk)};
  EXPECT_EQ(BatchExitCode(jobs), 0);
  jobs.push_back(Outcome("b/m", JobStatus::kGateFailed));
  EXPECT_EQ(BatchExitCode(jobs), 1);
  jobs.push_back(Outcome("c/m", JobStatus::kBadInput));
  EXPECT_EQ(BatchExitCode(jobs), 2);
}

TEST(JobRecord, WrittenBesideTheOutputsAndReadBack) {
  const std::string dir = testing::TempDir("job_record");
  JobOutcome j = Outcome("a/m", JobStatus::kOk, 0.003);
  j.folder = dir;
  WriteJobRecord(j);
  const auto back = ReadJobRecord(dir);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->hash, j.hash);
  EXPECT_EQ(back->status, JobStatus::kOk);
  EXPECT_FALSE(ReadJobRecord(dir + "/nothing").has_value());
}

TEST(SummaryJson, GarbageIsAnErrorNamingTheFile) {
  try {
    ParseSummaryJson("shard3.json", "{\"jobs\": 3");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("shard3.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mannequin
