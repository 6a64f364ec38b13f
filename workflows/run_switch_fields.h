// Request-level switches of the commands outside a batch's steps, each registered once
// (core/option_registry.h), as workflows/floor_fields.h registers the floor: `json` (print JSON
// instead of a table: centroids, fk, inspect, patches), `force` (rerun even when the inputs
// are unchanged: batch, demo), batch's `jobs` and `shard`, calibrate's `motion_frames`,
// clearance's `axes`. app/ binds them to their flags, each command appending what they mean
// there (the flag's `more`).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/option_registry.h"
#include "io/cli_values.h"
#include "workflows/batch.h"
#include "workflows/calibrate.h"
#include "workflows/clearance.h"

namespace mannequin {

// A command's output switch as given.
struct JsonOutput {
  bool json = false;  // print JSON instead of a table
};

inline const OptionRegistry<JsonOutput>& JsonOutputFields() {
  static const OptionRegistry<JsonOutput> fields = [] {
    OptionRegistry<JsonOutput> r;
    r.Bool("json", "Print JSON", [](JsonOutput& o) -> bool& { return o.json; });
    return r;
  }();
  return fields;
}

// `force` for any request that holds a bool `force` (BatchRequest, DemoRequest).
template <typename Request>
const OptionRegistry<Request>& ForceFields() {
  static const OptionRegistry<Request> fields = [] {
    OptionRegistry<Request> r;
    r.Bool("force", "Rerun even when the inputs are unchanged",
           [](Request& q) -> bool& { return q.force; });
    return r;
  }();
  return fields;
}

// The shard as given (I/N), parsed into BatchRequest::shard.
struct BatchShardText {
  std::string shard;
};

// batch's jobs (-j, --jobs: a whole number >= 1) and shard (I/N, ParseShard its check).
inline const OptionRegistry<BatchRequest>& BatchRunFields() {
  static const OptionRegistry<BatchRequest> fields = [] {
    OptionRegistry<BatchRequest> r;
    r.Integer(
         "jobs", "Jobs to run at once", [](BatchRequest& q) -> int& { return q.parallel_jobs; },
         [](double n) -> std::optional<std::string> {
           if (n < 1) return "expected a whole number >= 1";
           return std::nullopt;
         })
        .FlagName("-j,--jobs");
    return r;
  }();
  return fields;
}

inline const OptionRegistry<BatchShardText>& BatchShardFields() {
  static const OptionRegistry<BatchShardText> fields = [] {
    OptionRegistry<BatchShardText> r;
    r.Text("shard", "Run only shard I of N (I/N, 0 <= I < N)",
           [](BatchShardText& s) -> std::string& { return s.shard; })
        .TextCheck([](std::string_view text) -> std::optional<std::string> {
          try {
            ParseShard(text);
          } catch (const Error& e) {
            return e.problem();
          }
          return std::nullopt;
        });
    return r;
  }();
  return fields;
}

// calibrate's motion_frames: a longer range is calibrated over this many frames.
inline const OptionRegistry<CalibrateRequest>& CalibrateRunFields() {
  static const OptionRegistry<CalibrateRequest> fields = [] {
    OptionRegistry<CalibrateRequest> r;
    r.Integer(
        "motion_frames",
        "A longer range is calibrated over this many evenly spread frames holding all 14 "
        "joints, postures started from ik's",
        [](CalibrateRequest& q) -> int& { return q.motion_frames; },
        [](double n) -> std::optional<std::string> {
          if (n < 1) return "expected a whole number >= 1";
          return std::nullopt;
        });
    return r;
  }();
  return fields;
}

// clearance's axes: the frame the garment cache is in.
inline const OptionRegistry<ClearanceRequest>& ClearanceRunFields() {
  static const OptionRegistry<ClearanceRequest> fields = [] {
    OptionRegistry<ClearanceRequest> r;
    r.Choice(
        "axes", "The cache's axes", {"scan", "gltf", "blender"},
        [](ClearanceRequest& q, std::string_view name) {
          for (GarmentAxes axes : {GarmentAxes::kScan, GarmentAxes::kGltf, GarmentAxes::kBlender}) {
            if (GarmentAxesName(axes) != name) continue;
            q.axes = axes;
            return true;
          }
          return false;
        },
        [](ClearanceRequest& q) { return std::string(GarmentAxesName(q.axes)); });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
