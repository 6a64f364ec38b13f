// Gaps in motion-capture points (frames where a marker was not seen) and what to do about
// them: fail naming the point and frames (default), fill short gaps by cubic interpolation,
// or drop the affected frames. Statistics are returned for every run so they can be reported.
#pragma once

#include <string>
#include <vector>

#include "retarget/mocap_recording.h"

namespace mannequin {

// A run of consecutive frames in which one label is missing (0-based, inclusive).
struct MocapGap {
  int label = 0;
  int first_frame = 0;
  int last_frame = 0;
  int Length() const { return last_frame - first_frame + 1; }
};

enum class GapPolicyKind { kFail, kFill, kDrop };

struct GapPolicy {
  GapPolicyKind kind = GapPolicyKind::kFail;  // what to do when a used point is missing
  int max_fill_frames = 0;                    // kFill: longest gap (frames) that is interpolated
  void Check() const;                         // throws Error on a fill length < 1
};

struct GapStatistics {
  int frames = 0;                   // frames examined
  int labels = 0;                   // labels examined (those the joint map uses)
  int missing_samples = 0;          // (frame, label) pairs missing before the policy
  std::vector<MocapGap> gaps;       // every gap found, by label then frame
  int filled_gaps = 0;              // gaps interpolated (kFill)
  int filled_samples = 0;           // (frame, label) pairs interpolated
  std::vector<int> dropped_frames;  // frames removed (kDrop), 0-based in the input
  int LongestGap() const;
};

// Every gap of the given labels (indices into recording.labels), sorted by label, then frame.
std::vector<MocapGap> FindGaps(const MocapRecording& recording, const std::vector<int>& labels);

// "LTOE frames 12-20, 40" style list of a label's gaps (0-based frames), for messages.
std::string DescribeGaps(const MocapRecording& recording, const std::vector<MocapGap>& gaps);

struct GapResult {
  MocapRecording recording;      // after the policy: filled, or without the dropped frames
  std::vector<int> kept_frames;  // input frame of each output frame
  GapStatistics statistics;
};

// Applies `policy` to the gaps of `labels`. kFail throws Error naming every gapped label and
// its frame ranges; kFill interpolates gaps of at most max_fill_frames frames with a cubic
// through the two valid frames on each side (fewer near the ends) and throws, naming them, for
// longer gaps or gaps that touch the first or last frame; kDrop removes every frame in which a
// label is missing (an error when no frame is left).
GapResult ApplyGapPolicy(const MocapRecording& recording, const std::vector<int>& labels,
                         const GapPolicy& policy);

}  // namespace mannequin
