#include "batch/runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "batch/content_hash.h"
#include "core/error.h"

extern char** environ;

namespace mannequin {
namespace {

namespace fs = std::filesystem;

bool InsideFolder(const std::string& path, const std::string& folder) {
  const std::string p = fs::weakly_canonical(path).string();
  const std::string f = fs::weakly_canonical(folder).string();
  return p.size() > f.size() && p.compare(0, f.size(), f) == 0 && p[f.size()] == '/';
}

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    // CLI11 closes usage errors with this hint; the line before it says what was wrong.
    if (line.rfind("Run with --help", 0) == 0) continue;
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

// The files a step reads that the planner made (a manifest's options file): each written to a
// temporary beside it and renamed, so that a reader never sees half of one. False on failure.
bool WriteStepFiles(const BatchStep& step) {
  for (const auto& [path, text] : step.files) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    const std::string temporary = path + ".tmp";
    {
      std::ofstream out(temporary, std::ios::binary);
      out << text;
      if (!out.flush()) return false;
    }
    fs::rename(temporary, path, ec);
    if (ec) return false;
  }
  return true;
}

JobOutcome RunJob(const BatchJob& job, const BatchRunOptions& options, const std::string& hash) {
  JobOutcome outcome;
  outcome.id = job.id;
  outcome.subject = job.subject;
  outcome.motion = job.motion;
  outcome.folder = job.folder;
  outcome.hash = hash;
  const auto job_start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(JobLogFolder(job), ec);
  for (const BatchStep& step : job.steps) {
    StepOutcome s;
    s.name = step.name;
    s.log = (fs::path(JobLogFolder(job)) / (step.name + ".log")).string();
    const auto start = std::chrono::steady_clock::now();
    s.exit_code = WriteStepFiles(step) ? RunProcess(options.executable, step.args, s.log) : -1;
    s.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s.exit_code != 0) s.message = LastLine(s.log);
    outcome.steps.push_back(s);
    if (s.exit_code == 0) continue;
    if (s.exit_code == 1 && step.gate) {
      outcome.status = JobStatus::kGateFailed;
      continue;
    }
    outcome.status = s.exit_code == 2 ? JobStatus::kBadInput : JobStatus::kFailed;
    break;
  }
  outcome.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - job_start).count();
  return outcome;
}

}  // namespace

int RunProcess(const std::string& executable, const std::vector<std::string>& args,
               const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> argv_storage;
  argv_storage.push_back(executable);
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const char* JobStatusName(JobStatus status) {
  switch (status) {
    case JobStatus::kOk:
      return "ok";
    case JobStatus::kGateFailed:
      return "gate_failed";
    case JobStatus::kBadInput:
      return "bad_input";
    case JobStatus::kFailed:
      return "failed";
  }
  return "failed";
}

void BatchRunOptions::Check() const {
  if (executable.empty()) throw Error("batch: no executable to run steps with");
  if (parallel_jobs < 1) throw Error("batch: -j must be at least 1");
}

std::string JobHash(const BatchJob& job, const std::string& tool_version) {
  ContentHash h;
  h.Add(tool_version);
  for (const BatchStep& step : job.steps) {
    h.Add(step.name);
    for (const auto& a : step.args) h.Add(a);
    for (const auto& file : step.files) h.Add(file.second);
    for (const auto& input : step.inputs) {
      // Outputs of earlier steps of the same job are covered by their own inputs.
      if (!InsideFolder(input, job.folder)) h.AddPath(input);
    }
  }
  return h.Hex();
}

std::vector<JobOutcome> RunBatch(const std::vector<BatchJob>& jobs,
                                 const BatchRunOptions& options) {
  options.Check();
  std::vector<JobOutcome> outcomes(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex report_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const BatchJob& job = jobs[i];
      const std::string hash = JobHash(job, options.tool_version);
      std::optional<JobOutcome> previous;
      if (!options.force && options.load_record) {
        try {
          previous = options.load_record(job);
        } catch (const std::exception&) {
          previous.reset();  // an unreadable record means: run the job again
        }
      }
      if (previous && previous->hash == hash &&
          (previous->status == JobStatus::kOk || previous->status == JobStatus::kGateFailed)) {
        outcomes[i] = *previous;
        outcomes[i].skipped = true;
      } else {
        outcomes[i] = RunJob(job, options, hash);
        try {
          if (options.save_record) options.save_record(outcomes[i]);
        } catch (const std::exception& e) {
          // A record that cannot be written only costs a rerun next time; say so.
          outcomes[i].steps.push_back({"record", -1, 0.0, "", e.what()});
        }
      }
      const int finished = ++done;
      if (options.on_job_done) {
        std::lock_guard<std::mutex> lock(report_mutex);
        options.on_job_done(outcomes[i], finished, static_cast<int>(jobs.size()));
      }
    }
  };
  const int threads = std::min<int>(options.parallel_jobs, std::max<std::size_t>(jobs.size(), 1));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return outcomes;
}

}  // namespace mannequin
