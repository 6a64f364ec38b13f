#include "batch/runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>

#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

// A stand-in for the CLI: `fake.sh <step> <exit code> <stamp file>` appends the step to the
// stamp file and exits with the code, so tests see which steps ran and in what order.
std::string WriteFakeExecutable(const std::string& dir) {
  const std::string path = dir + "/fake.sh";
  std::ofstream(path)
      << "#!/bin/sh\necho \"$1\" >> \"$3\"\necho \"step $1 says: exit $2\"\nexit \"$2\"\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

BatchJob Job(const std::string& root, const std::string& id, std::vector<int> exit_codes,
             const std::string& input) {
  BatchJob job;
  job.id = id;
  job.subject = id.substr(0, id.find('/'));
  job.motion = id.substr(id.find('/') + 1);
  job.folder = root + "/" + id;
  int n = 0;
  for (int code : exit_codes) {
    const std::string name = "s" + std::to_string(n++);
    BatchStep step{
        name, {name, std::to_string(code), job.folder + ".stamp"}, {input}, name == "s1"};
    job.steps.push_back(step);
  }
  return job;
}

std::string Stamp(const BatchJob& job) {
  std::ifstream in(job.folder + ".stamp");
  std::string all, line;
  while (std::getline(in, line)) all += line + " ";
  return all;
}

struct Records {
  std::mutex mutex;
  std::map<std::string, JobOutcome> by_id;
};

BatchRunOptions Options(const std::string& exe, Records& records) {
  BatchRunOptions options;
  options.executable = exe;
  options.tool_version = "test";
  options.parallel_jobs = 3;
  options.load_record = [&records](const BatchJob& job) -> std::optional<JobOutcome> {
    std::lock_guard<std::mutex> lock(records.mutex);
    const auto it = records.by_id.find(job.id);
    if (it == records.by_id.end()) return std::nullopt;
    return it->second;
  };
  options.save_record = [&records](const JobOutcome& outcome) {
    std::lock_guard<std::mutex> lock(records.mutex);
    records.by_id[outcome.id] = outcome;
  };
  return options;
}

TEST(RunBatch, FailuresAreIsolatedAndClassified) {
  const std::string root = testing::TempDir("batch_runner");
  const std::string exe = WriteFakeExecutable(root);
  const std::string input = root + "/input.txt";
  std::ofstream(input) << "v1";
  const std::vector<BatchJob> jobs = {
      Job(root, "a/ok", {0, 0, 0}, input),     Job(root, "b/gate", {0, 1, 0}, input),
      Job(root, "c/bad", {0, 0, 2, 0}, input), Job(root, "d/crash", {3, 0}, input),
      Job(root, "e/ok", {0}, input),
  };
  Records records;
  const auto outcomes = RunBatch(jobs, Options(exe, records));
  ASSERT_EQ(outcomes.size(), 5u);
  EXPECT_EQ(outcomes[0].status, JobStatus::kOk);
  EXPECT_EQ(outcomes[1].status, JobStatus::kGateFailed);
  EXPECT_EQ(Stamp(jobs[1]), "s0 s1 s2 ");  // a failed gate does not stop the job
  EXPECT_EQ(outcomes[2].status, JobStatus::kBadInput);
  EXPECT_EQ(Stamp(jobs[2]), "s0 s1 s2 ");  // bad input stops the job at that step
  EXPECT_EQ(outcomes[2].steps.back().message, "step s2 says: exit 2");
  EXPECT_EQ(outcomes[3].status, JobStatus::kFailed);
  EXPECT_EQ(outcomes[4].status, JobStatus::kOk);  // later jobs still ran
  EXPECT_TRUE(fs::exists(jobs[0].folder + "/logs/s0.log"));
}

TEST(RunBatch, UnchangedJobsAreSkippedChangedOnesRerun) {
  const std::string root = testing::TempDir("batch_resume");
  const std::string exe = WriteFakeExecutable(root);
  const std::string input_a = root + "/a.txt", input_b = root + "/b.txt";
  std::ofstream(input_a) << "v1";
  std::ofstream(input_b) << "v1";
  const std::vector<BatchJob> jobs = {Job(root, "a/m", {0, 0}, input_a),
                                      Job(root, "b/m", {0, 0}, input_b),
                                      Job(root, "c/m", {0, 2}, input_a)};
  Records records;
  const auto first = RunBatch(jobs, Options(exe, records));
  for (const auto& o : first) EXPECT_FALSE(o.skipped);

  std::ofstream(input_b) << "v2";  // b's input changed
  const auto second = RunBatch(jobs, Options(exe, records));
  EXPECT_TRUE(second[0].skipped);
  EXPECT_FALSE(second[1].skipped);
  EXPECT_FALSE(second[2].skipped);  // bad input is retried: the user may have fixed it
  EXPECT_EQ(Stamp(jobs[0]), "s0 s1 ");
  EXPECT_EQ(Stamp(jobs[1]), "s0 s1 s0 s1 ");

  BatchRunOptions forced = Options(exe, records);
  forced.force = true;
  const auto third = RunBatch(jobs, forced);
  EXPECT_FALSE(third[0].skipped);
  EXPECT_EQ(Stamp(jobs[0]), "s0 s1 s0 s1 ");
}

TEST(JobHash, DependsOnToolVersionArgumentsAndInputContent) {
  const std::string root = testing::TempDir("batch_hash");
  const std::string input = root + "/in.txt";
  std::ofstream(input) << "one";
  BatchJob job = Job(root, "a/m", {0}, input);
  const std::string h = JobHash(job, "1.0");
  EXPECT_EQ(h, JobHash(job, "1.0"));
  EXPECT_NE(h, JobHash(job, "1.1"));
  std::ofstream(input) << "two";
  EXPECT_NE(h, JobHash(job, "1.0"));
  std::ofstream(input) << "one";
  EXPECT_EQ(h, JobHash(job, "1.0"));
  job.steps[0].args.push_back("--stride");
  EXPECT_NE(h, JobHash(job, "1.0"));
}

TEST(BatchRunOptions, CheckRejectsBadValues) {
  BatchRunOptions options;
  EXPECT_ANY_THROW(options.Check());
  options.executable = "/bin/true";
  options.parallel_jobs = 0;
  EXPECT_ANY_THROW(options.Check());
  options.parallel_jobs = 2;
  EXPECT_NO_THROW(options.Check());
}

// A step's files (a manifest's options file) are written before it runs, and their text is
// part of the job's hash: another text reruns the job.
TEST(RunBatch, WritesAStepsFilesFirstAndHashesTheirText) {
  const std::string root = testing::TempDir("runner_files");
  const std::string exe = WriteFakeExecutable(root);
  BatchJob job = Job(root, "a/m", {0}, exe);
  job.steps[0].files = {{job.folder + "/options.yaml", "loss: huber\n"}};
  Records records;
  const auto outcomes = RunBatch({job}, Options(exe, records));
  ASSERT_EQ(outcomes.at(0).status, JobStatus::kOk);
  std::ifstream in(job.folder + "/options.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "loss: huber\n");
  BatchJob other = job;
  other.steps[0].files[0].second = "loss: cauchy\n";
  EXPECT_NE(JobHash(job, "test"), JobHash(other, "test"));
}

// Steps that share no path under the job's folder run at once: `first` waits (up to 2 s) for
// the flag `second` makes, so it only succeeds when both run together.
TEST(RunBatch, IndependentStepsRunAtOnceAndReportInOrder) {
  const std::string root = testing::TempDir("runner_parallel_steps");
  const std::string exe = root + "/wait.sh", flag = root + "/flag";
  std::ofstream(exe) << "#!/bin/sh\ncase \"$1\" in\n"
                        "first) i=0; while [ ! -e \"$2\" ] && [ $i -lt 200 ]; do sleep 0.01; "
                        "i=$((i+1)); done; [ -e \"$2\" ] ;;\n"
                        "second) touch \"$2\" ;;\nesac\n";
  fs::permissions(exe, fs::perms::owner_all);
  BatchJob job;
  job.id = "a/m";
  job.folder = root + "/a/m";
  job.steps = {{"first", {"first", flag}, {}}, {"second", {"second", flag}, {}}};
  Records records;
  BatchRunOptions options = Options(exe, records);
  options.parallel_steps = 2;
  const auto outcomes = RunBatch({job}, options);
  ASSERT_EQ(outcomes.at(0).steps.size(), 2u);
  EXPECT_EQ(outcomes[0].status, JobStatus::kOk) << outcomes[0].steps[0].message;
  EXPECT_EQ(outcomes[0].steps[0].name, "first");
  EXPECT_EQ(outcomes[0].steps[1].name, "second");
}

// A step that stops the job hides the later steps that ran beside it, as a run in order would
// not have run them; a step reading what an earlier one wrote waits for it.
TEST(RunBatch, ParallelStepsStopAsARunInOrderWould) {
  const std::string root = testing::TempDir("runner_parallel_stop");
  const std::string exe = WriteFakeExecutable(root);
  BatchJob job = Job(root, "a/m", {0, 2, 0}, exe);
  job.steps[0].args.push_back(job.folder + "/made");  // s0 writes it
  job.steps[1].args.push_back(job.folder + "/made");  // s1 reads it
  job.steps[1].inputs.push_back(job.folder + "/made");
  EXPECT_EQ(StepPrerequisites(job), (std::vector<std::vector<std::size_t>>{{}, {0}, {}}));
  Records records;
  BatchRunOptions options = Options(exe, records);
  options.parallel_steps = 2;
  const auto outcomes = RunBatch({job}, options);
  EXPECT_EQ(outcomes.at(0).status, JobStatus::kBadInput);
  ASSERT_EQ(outcomes[0].steps.size(), 2u);  // s2 ran beside s0 but is not recorded
  EXPECT_EQ(outcomes[0].steps[1].message, "step s1 says: exit 2");
  const std::string stamp = Stamp(job);
  EXPECT_LT(stamp.find("s0"), stamp.find("s1"));
}

// A step run in a fork of this process: its output goes to its log, its return value is its
// exit code, and a failed gate is still only a failed gate.
TEST(RunBatch, StepsRunInAForkOfThisProcess) {
  const std::string root = testing::TempDir("runner_fork");
  BatchJob job = Job(root, "a/m", {0, 1, 0}, root);
  Records records;
  BatchRunOptions options = Options("/bin/false", records);
  options.run_in_fork = [](const std::vector<std::string>& args) {
    std::cout << "forked " << args.at(0) << "\n";
    return std::stoi(args.at(1));
  };
  const auto outcomes = RunBatch({job}, options);
  EXPECT_EQ(outcomes.at(0).status, JobStatus::kGateFailed);
  ASSERT_EQ(outcomes[0].steps.size(), 3u);
  EXPECT_EQ(outcomes[0].steps[1].message, "forked s1");
  std::ifstream log(job.folder + "/logs/s2.log");
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "forked s2");
}

// What the warm-up loads while the first step runs, the later steps' forks have.
TEST(RunBatch, LaterForkedStepsInheritTheWarmUp) {
  static int warm_ups = 0;
  const std::string root = testing::TempDir("runner_warm_up");
  BatchJob job = Job(root, "a/m", {0, 0}, root);
  Records records;
  BatchRunOptions options = Options("/bin/false", records);
  options.run_in_fork = [](const std::vector<std::string>& args) {
    return args.at(0) == "s0" || warm_ups == 1 ? 0 : 3;
  };
  options.warm_up = [] { ++warm_ups; };
  const auto outcomes = RunBatch({job}, options);
  EXPECT_EQ(outcomes.at(0).status, JobStatus::kOk);
  EXPECT_EQ(warm_ups, 1);
}

// With worker threads (jobs at once) a fork could copy a lock another thread holds: the steps
// are started from the executable instead.
TEST(RunBatch, JobsAtOnceStartTheExecutableRatherThanFork) {
  const std::string root = testing::TempDir("runner_no_fork");
  const std::string exe = WriteFakeExecutable(root);
  const std::vector<BatchJob> jobs = {Job(root, "a/m", {0}, root), Job(root, "b/m", {0}, root)};
  Records records;
  BatchRunOptions options = Options(exe, records);
  options.parallel_jobs = 2;
  options.run_in_fork = [](const std::vector<std::string>&) { return 3; };
  const auto outcomes = RunBatch(jobs, options);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    EXPECT_EQ(outcomes.at(j).status, JobStatus::kOk);
    EXPECT_EQ(Stamp(jobs[j]), "s0 ");  // the fake executable ran
  }
}

}  // namespace
}  // namespace mannequin
