#include "batch/runner.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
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

// A started step: its child, a descriptor that becomes readable when the child exits (-1 when
// the kernel has none: then the runner waits for its steps in the order they started).
struct RunningStep {
  std::size_t index = 0;
  pid_t pid = -1;
  int exit_fd = -1;
  std::chrono::steady_clock::time_point start;
};

int ExitCodeOf(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

int WaitFor(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return ExitCodeOf(status);
}

// posix_spawn of `executable args...` with stdin from /dev/null and stdout and stderr to `log`.
pid_t SpawnProcess(const std::string& executable, const std::vector<std::string>& args,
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
  return rc == 0 ? pid : -1;
}

// A fork that redirects as SpawnProcess does and exits with `run(args)`. What this process has
// buffered is flushed first, so that the child does not write it again.
pid_t ForkProcess(const std::function<int(const std::vector<std::string>&)>& run,
                  const std::vector<std::string>& args, const std::string& log) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;  // this process (or -1: no child)
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0) _exit(127);
  close(in);
  close(out);
  int code = 2;
  try {
    code = run(args);
  } catch (...) {
    std::abort();  // as an exception escaping main: a crash, never the runner's code
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  _exit(code);
}

// A fork may only copy a process with no other thread (one could hold a lock, of malloc's or a
// stream's, that the child would then wait for forever).
bool OnlyThread() {
  std::error_code ec;
  std::size_t threads = 0;
  for (auto it = fs::directory_iterator("/proc/self/task", ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    ++threads;
  }
  return !ec && threads == 1;
}

// How a job's steps start: forks of this process when `fork`, else `executable`.
struct StepStarter {
  bool fork = false;
  std::function<void()> warm_up;  // BatchRunOptions::warm_up, until it has run
};

RunningStep StartStep(const BatchJob& job, std::size_t index, const BatchRunOptions& options,
                      const StepStarter& starter) {
  const BatchStep& step = job.steps[index];
  RunningStep r;
  r.index = index;
  r.start = std::chrono::steady_clock::now();
  if (!WriteStepFiles(step)) return r;
  const std::string log = (fs::path(JobLogFolder(job)) / (step.name + ".log")).string();
  r.pid = starter.fork && OnlyThread() ? ForkProcess(options.run_in_fork, step.args, log)
                                       : SpawnProcess(options.executable, step.args, log);
  if (r.pid > 0) r.exit_fd = static_cast<int>(syscall(SYS_pidfd_open, r.pid, 0));
  return r;
}

// Waits until one of `running` exits; its position in `running` and its exit code.
std::pair<std::size_t, int> WaitForOne(const std::vector<RunningStep>& running) {
  for (std::size_t i = 0; i < running.size(); ++i) {
    if (running[i].pid <= 0) return {i, -1};  // never started
  }
  bool every_fd = true;
  std::vector<pollfd> fds;
  for (const RunningStep& r : running) {
    every_fd = every_fd && r.exit_fd >= 0;
    fds.push_back({r.exit_fd, POLLIN, 0});
  }
  if (running.size() > 1 && every_fd) {
    while (poll(fds.data(), fds.size(), -1) < 0 && errno == EINTR) {
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents != 0) return {i, WaitFor(running[i].pid)};
    }
  }
  return {0, WaitFor(running[0].pid)};
}

StepOutcome FinishStep(const BatchJob& job, const RunningStep& r, int exit_code) {
  if (r.exit_fd >= 0) close(r.exit_fd);
  StepOutcome s;
  s.name = job.steps[r.index].name;
  s.log = (fs::path(JobLogFolder(job)) / (s.name + ".log")).string();
  s.exit_code = exit_code;
  s.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
  if (s.exit_code != 0) s.message = LastLine(s.log);
  return s;
}

// True when a step's exit code stops its job (a failed gate does not).
bool StopsTheJob(const BatchStep& step, int exit_code) {
  return exit_code != 0 && !(exit_code == 1 && step.gate);
}

// The steps' outcomes as a run in order would have them: up to the first step that stops.
void RecordInOrder(const BatchJob& job, std::vector<std::optional<StepOutcome>>& ran,
                   JobOutcome& outcome) {
  for (std::size_t i = 0; i < ran.size() && ran[i]; ++i) {
    const StepOutcome& s = outcome.steps.emplace_back(std::move(*ran[i]));
    if (s.exit_code == 0) continue;
    if (!StopsTheJob(job.steps[i], s.exit_code)) {
      outcome.status = JobStatus::kGateFailed;
      continue;
    }
    outcome.status = s.exit_code == 2 ? JobStatus::kBadInput : JobStatus::kFailed;
    break;
  }
}

// Every step once its prerequisites have finished, at most `parallel_steps` at once, started in
// plan order; after a step that stops the job, only earlier steps still start.
JobOutcome RunJob(const BatchJob& job, const BatchRunOptions& options, const std::string& hash,
                  StepStarter& starter) {
  JobOutcome outcome;
  outcome.id = job.id;
  outcome.subject = job.subject;
  outcome.motion = job.motion;
  outcome.folder = job.folder;
  outcome.hash = hash;
  const auto job_start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(JobLogFolder(job), ec);
  const std::vector<std::vector<std::size_t>> prerequisites = StepPrerequisites(job);
  std::vector<std::optional<StepOutcome>> ran(job.steps.size());
  std::vector<bool> started(job.steps.size(), false);
  std::vector<RunningStep> running;
  std::size_t stop_before = job.steps.size();
  for (;;) {
    for (std::size_t i = 0; i < stop_before; ++i) {
      if (started[i] || running.size() >= static_cast<std::size_t>(options.parallel_steps)) {
        continue;
      }
      const auto& before = prerequisites[i];
      if (std::all_of(before.begin(), before.end(), [&](std::size_t p) { return ran[p]; })) {
        started[i] = true;
        running.push_back(StartStep(job, i, options, starter));
      }
    }
    if (running.empty()) break;
    if (starter.warm_up) {
      try {
        starter.warm_up();
      } catch (const std::exception&) {
        // Only a head start: the step that needs it does the same and reports what failed.
      }
      starter.warm_up = nullptr;
    }
    const auto [which, exit_code] = WaitForOne(running);
    const RunningStep done = running[which];
    running.erase(running.begin() + static_cast<std::ptrdiff_t>(which));
    ran[done.index] = FinishStep(job, done, exit_code);
    if (StopsTheJob(job.steps[done.index], exit_code)) {
      stop_before = std::min(stop_before, done.index);
    }
  }
  RecordInOrder(job, ran, outcome);
  outcome.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - job_start).count();
  return outcome;
}

bool InsideOrSame(const std::string& a, const std::string& b) {
  return a == b || (a.size() > b.size() && a.compare(0, b.size(), b) == 0 && a[b.size()] == '/');
}

bool AnyShared(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (const std::string& x : a) {
    for (const std::string& y : b) {
      if (InsideOrSame(x, y) || InsideOrSame(y, x)) return true;
    }
  }
  return false;
}

struct StepPaths {
  std::vector<std::string> reads, writes;
};

// The arguments of `step` that are paths inside the job's folder (the planner spells them
// job.folder + "/..."): read when among its inputs, else written.
StepPaths PathsInFolder(const BatchJob& job, const BatchStep& step) {
  const std::string prefix = job.folder + "/";
  StepPaths paths;
  for (const std::string& arg : step.args) {
    if (arg.compare(0, prefix.size(), prefix) != 0) continue;
    const bool read = std::find(step.inputs.begin(), step.inputs.end(), arg) != step.inputs.end();
    (read ? paths.reads : paths.writes).push_back(arg);
  }
  for (const auto& file : step.files) paths.writes.push_back(file.first);
  return paths;
}

}  // namespace

int RunProcess(const std::string& executable, const std::vector<std::string>& args,
               const std::string& log) {
  const pid_t pid = SpawnProcess(executable, args, log);
  return pid > 0 ? WaitFor(pid) : -1;
}

std::vector<std::vector<std::size_t>> StepPrerequisites(const BatchJob& job) {
  std::vector<StepPaths> paths;
  for (const BatchStep& step : job.steps) paths.push_back(PathsInFolder(job, step));
  std::vector<std::vector<std::size_t>> before(job.steps.size());
  for (std::size_t b = 0; b < paths.size(); ++b) {
    for (std::size_t a = 0; a < b; ++a) {
      if (AnyShared(paths[a].writes, paths[b].reads) ||
          AnyShared(paths[a].writes, paths[b].writes) ||
          AnyShared(paths[a].reads, paths[b].writes)) {
        before[b].push_back(a);
      }
    }
  }
  return before;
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
  if (parallel_steps < 1) throw Error("batch: parallel steps must be at least 1");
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
  const int threads = std::min<int>(options.parallel_jobs, std::max<std::size_t>(jobs.size(), 1));
  StepStarter starter;
  starter.fork = options.run_in_fork && threads == 1;
  if (starter.fork) starter.warm_up = options.warm_up;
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
        outcomes[i] = RunJob(job, options, hash, starter);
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
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return outcomes;
}

}  // namespace mannequin
