#include "workflows/align.h"

#include <filesystem>

#include "calib/option_fields.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/config/align_options_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "workflows/align_targets.h"
#include "workflows/shipped_data.h"

namespace mannequin {
namespace {

// The targets of the request's frame; the reader's and the orientation's warnings go to the
// log and to `warnings` (the report's), the reader's even when the targets then fail.
AlignTargets LoadAlignTargets(const AlignRequest& request, const WorkflowLog& log,
                              std::vector<std::string>& warnings) {
  AlignTargets out;
  try {
    out = ReadAlignTargets(request.targets, ResolveMap(request.map), request.frame, warnings);
  } catch (const Error&) {
    log.Warnings(warnings);
    throw;
  }
  log.Warnings(warnings);
  for (const std::string& w : out.orientation_warnings) {
    warnings.push_back(request.map + ": " + w);
    log.Warning(warnings.back());
  }
  return out;
}

// Defaults, then the YAML (the request's, or align.yaml beside the mannequin), then the
// request's overrides.
AlignOptions LoadAlignOptions(const AlignRequest& request, const AlignTargets& targets) {
  AlignOptions options;
  // Another person than the scan: scale and stand on the floor by default.
  options.scale_segments = targets.mocap;
  options.floor_height = targets.floor_height;
  const std::string beside = AlignOptionsPathBesideMannequin(request.mannequin);
  if (!request.config.empty()) {
    options = ReadAlignOptionsFile(request.config, options);
  } else if (std::filesystem::exists(beside)) {
    options = ReadAlignOptionsFile(beside, options);
  }
  request.options.ApplyTo(AlignOptionFields(), options);
  try {
    options.Check();
  } catch (const Error& e) {
    throw Error(ErrorLocation{"", 0, "options"}, e.problem());
  }
  return options;
}

ScanJoints LoadScanJoints(const std::string& mannequin, const MannequinSegments& segments,
                          const AlignOptions& options) {
  try {
    ScanJointOptions scan_options;
    scan_options.up = options.body_from_mannequin.row(2).transpose();
    return FindScanJoints(segments, scan_options);
  } catch (const Error& e) {
    throw Error(ErrorLocation{mannequin, 0, "mannequin"}, e.problem());
  }
}

void WriteReports(const AlignRequest& request, const AlignResult& run,
                  const AlignTargets& targets) {
  AlignReportInput report{&run.fit,          run.options,     request.gate,
                          request.mannequin, request.targets, run.warnings};
  report.frame = targets.frame;
  report.target_kind = request.map.empty() ? "data" : "mocap";
  report.target_source = std::string(MotionSourceName(targets.source));
  WriteStringAtomically(request.report, AlignReportJson(report));
  if (!request.junit.empty()) WriteStringAtomically(request.junit, AlignJunitXml(report));
  if (!request.markdown.empty()) WriteStringAtomically(request.markdown, AlignMarkdown(report));
}

}  // namespace

AlignResult RunAlign(const AlignRequest& request, const WorkflowLog& log) {
  AlignResult run;
  const AlignTargets targets = LoadAlignTargets(request, log, run.warnings);
  run.options = LoadAlignOptions(request, targets);
  const MannequinSegments segments = ReadMannequinDirectory(request.mannequin);
  const ScanJoints scan = LoadScanJoints(request.mannequin, segments, run.options);
  try {
    run.fit = Align(scan, targets.joints, run.options);
    log.Warnings(run.fit.warnings);  // a parameter at its bound (also in the report)
  } catch (const Error& e) {
    // Degenerate targets (coincident joints) are bad input of that frame.
    if (e.problem().rfind("targets:", 0) != 0) throw;
    throw Error(ErrorLocation{request.targets, 0, "frame " + std::to_string(targets.frame)},
                e.problem());
  }
  WriteMannequinDirectory(request.out, ApplyAlignment(segments, run.fit));
  WriteReports(request, run, targets);
  run.gate = EvaluateAlignGate(run.fit, request.gate);
  return run;
}

std::vector<WorkflowOutput> AlignOutputs(const AlignRequest& request) {
  return NonEmptyOutputs({{"mannequin", request.out},
                          {"report", request.report},
                          {"junit", request.junit},
                          {"markdown", request.markdown}});
}

}  // namespace mannequin
