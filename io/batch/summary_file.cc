#include "io/batch/summary_file.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/report/align_report_reader.h"
#include "io/text_reader.h"
#include "io/xml_escape.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json JobJson(const JobOutcome& j) {
  json steps = json::array();
  for (const auto& s : j.steps) {
    steps.push_back({{"name", s.name},
                     {"exit_code", s.exit_code},
                     {"time_s", s.time_s},
                     {"log", s.log},
                     {"message", s.message}});
  }
  json out = {{"id", j.id},
              {"subject", j.subject},
              {"motion", j.motion},
              {"folder", j.folder},
              {"status", JobStatusName(j.status)},
              {"skipped", j.skipped},
              {"hash", j.hash},
              {"time_s", j.time_s},
              {"steps", steps}};
  out["rms"] = j.rms ? json(*j.rms) : json(nullptr);
  out["max"] = j.max ? json(*j.max) : json(nullptr);
  return out;
}

JobStatus StatusFromName(const std::string& name, const ErrorLocation& where) {
  for (JobStatus s :
       {JobStatus::kOk, JobStatus::kGateFailed, JobStatus::kBadInput, JobStatus::kFailed}) {
    if (name == JobStatusName(s)) return s;
  }
  throw Error(where, "unknown job status '" + name + "'");
}

JobOutcome JobFromJson(const json& j, const ErrorLocation& where) {
  JobOutcome o;
  o.id = j.at("id").get<std::string>();
  o.subject = j.at("subject").get<std::string>();
  o.motion = j.at("motion").get<std::string>();
  o.folder = j.at("folder").get<std::string>();
  o.status = StatusFromName(j.at("status").get<std::string>(), where);
  o.skipped = j.at("skipped").get<bool>();
  o.hash = j.at("hash").get<std::string>();
  o.time_s = j.at("time_s").get<double>();
  if (!j.at("rms").is_null()) o.rms = j.at("rms").get<double>();
  if (!j.at("max").is_null()) o.max = j.at("max").get<double>();
  for (const auto& s : j.at("steps")) {
    o.steps.push_back({s.at("name").get<std::string>(), s.at("exit_code").get<int>(),
                       s.at("time_s").get<double>(), s.at("log").get<std::string>(),
                       s.at("message").get<std::string>()});
  }
  return o;
}

std::string Metres(const std::optional<double>& v) {
  if (!v) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", *v * 1000.0);
  return buffer;
}

}  // namespace

std::string SummaryJson(const BatchSummary& summary) {
  json jobs = json::array();
  std::map<std::string, int> counts{
      {"ok", 0}, {"gate_failed", 0}, {"bad_input", 0}, {"failed", 0}, {"skipped", 0}};
  for (const auto& j : summary.jobs) {
    jobs.push_back(JobJson(j));
    ++counts[JobStatusName(j.status)];
    if (j.skipped) ++counts["skipped"];
  }
  const json out = {{"tool_version", summary.tool_version},
                    {"manifest", summary.manifest},
                    {"shard", summary.shard},
                    {"units", "m"},
                    {"counts", counts},
                    {"jobs", jobs}};
  return out.dump(2) + "\n";
}

BatchSummary ParseSummaryJson(const std::string& name, const std::string& text) {
  const ErrorLocation where{name, 0, "summary"};
  try {
    const json j = json::parse(text);
    BatchSummary s;
    s.tool_version = j.at("tool_version").get<std::string>();
    s.manifest = j.at("manifest").get<std::string>();
    s.shard = j.at("shard").get<std::string>();
    for (const auto& job : j.at("jobs")) s.jobs.push_back(JobFromJson(job, where));
    return s;
  } catch (const json::exception& e) {
    throw Error(where, std::string("not a batch summary: ") + e.what());
  }
}

std::string SummaryMarkdown(const BatchSummary& summary) {
  std::string out =
      "| job | status | RMS [mm] | max [mm] | time [s] | note |\n|---|---|---:|---:|---:|---|\n";
  for (const auto& j : summary.jobs) {
    std::string note;
    for (const auto& s : j.steps) {
      if (s.exit_code != 0) note += s.name + ": " + s.message + " ";
    }
    if (j.skipped) note = "unchanged, skipped " + note;
    char time[32];
    std::snprintf(time, sizeof time, "%.2f", j.time_s);
    std::replace(note.begin(), note.end(), '|', '/');
    out += "| " + j.id + " | " + JobStatusName(j.status) + " | " + Metres(j.rms) + " | " +
           Metres(j.max) + " | " + time + " | " + note + " |\n";
  }
  return out;
}

std::string SummaryJUnit(const BatchSummary& summary) {
  int tests = 0, failures = 0;
  std::string cases;
  for (const auto& j : summary.jobs) {
    for (const auto& s : j.steps) {
      ++tests;
      const std::string name = XmlEscape(s.name + (s.name == "align" ? " (gate)" : ""));
      cases += "    <testcase classname=\"" + XmlEscape(j.id) + "\" name=\"" + name + "\" time=\"" +
               std::to_string(s.time_s) + "\">";
      if (s.exit_code != 0) {
        ++failures;
        cases += "<failure message=\"" + XmlEscape(s.message) + "\">exit " +
                 std::to_string(s.exit_code) + ", log " + XmlEscape(s.log) + "</failure>";
      }
      cases += "</testcase>\n";
    }
    if (j.steps.empty()) {
      ++tests;
      cases += "    <testcase classname=\"" + XmlEscape(j.id) + "\" name=\"job\"/>\n";
    }
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite name=\"mannequin "
         "batch\" tests=\"" +
         std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\">\n" + cases +
         "  </testsuite>\n</testsuites>\n";
}

BatchSummary MergeSummaries(const std::vector<BatchSummary>& shards,
                            const std::vector<std::string>& names) {
  BatchSummary merged;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const BatchSummary& s = shards[i];
    if (i == 0) {
      merged.tool_version = s.tool_version;
      merged.manifest = s.manifest;
    } else if (s.manifest != merged.manifest) {
      throw Error(ErrorLocation{names[i], 0, "manifest"},
                  "summary is of manifest '" + s.manifest + "', not '" + merged.manifest + "'");
    }
    for (const auto& j : s.jobs) {
      if (!seen.insert(j.id).second) {
        throw Error(ErrorLocation{names[i], 0, "jobs"},
                    "job '" + j.id + "' appears in more than one summary");
      }
      merged.jobs.push_back(j);
    }
  }
  std::sort(merged.jobs.begin(), merged.jobs.end(),
            [](const JobOutcome& a, const JobOutcome& b) { return a.id < b.id; });
  return merged;
}

std::optional<JobOutcome> ReadJobRecord(const std::string& folder) {
  const fs::path path = fs::path(folder) / ".mannequin-job.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    return JobFromJson(json::parse(ReadTextFile(path.string())),
                       ErrorLocation{path.string(), 0, "record"});
  } catch (const json::exception&) {
    return std::nullopt;  // unreadable: the job reruns
  }
}

void WriteJobRecord(const JobOutcome& outcome) {
  WriteStringAtomically((fs::path(outcome.folder) / ".mannequin-job.json").string(),
                        JobJson(outcome).dump(2) + "\n");
}

void ReadAlignMetrics(JobOutcome& outcome) {
  const fs::path path = fs::path(outcome.folder) / "align.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  // A report that cannot be read is said in the job's steps (once), not passed over: the
  // summary then shows why the job has no rms.
  constexpr const char* kStep = "align report";
  std::erase_if(outcome.steps, [&](const StepOutcome& s) { return s.name == kStep; });
  try {
    const AlignReportSummary report = ReadAlignReport(path.string());
    outcome.rms = report.rms;
    outcome.max = report.max;
  } catch (const Error& e) {
    outcome.steps.push_back({kStep, -1, 0.0, "", e.what()});
  }
}

void UseJobRecords(BatchRunOptions& options) {
  options.load_record = [](const BatchJob& job) { return ReadJobRecord(job.folder); };
  options.save_record = [](const JobOutcome& outcome) {
    JobOutcome with_metrics = outcome;
    ReadAlignMetrics(with_metrics);
    WriteJobRecord(with_metrics);
  };
}

int BatchExitCode(const std::vector<JobOutcome>& jobs) {
  int code = 0;
  for (const auto& j : jobs) {
    if (j.status == JobStatus::kBadInput || j.status == JobStatus::kFailed) return 2;
    if (j.status == JobStatus::kGateFailed) code = 1;
  }
  return code;
}

}  // namespace mannequin
