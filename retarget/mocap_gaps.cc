#include "retarget/mocap_gaps.h"

#include <algorithm>

#include "core/error.h"

namespace mannequin {

void GapPolicy::Check() const {
  if (kind == GapPolicyKind::kFill && max_fill_frames < 1) {
    throw Error(ErrorLocation{"", 0, "gaps"}, "fill length must be at least 1 frame");
  }
}

int GapStatistics::LongestGap() const {
  int longest = 0;
  for (const auto& gap : gaps) longest = std::max(longest, gap.Length());
  return longest;
}

std::vector<MocapGap> FindGaps(const MocapRecording& recording, const std::vector<int>& labels) {
  std::vector<MocapGap> gaps;
  for (int label : labels) {
    int start = -1;
    for (int f = 0; f <= recording.frame_count; ++f) {
      const bool missing = f < recording.frame_count && recording.IsMissing(f, label);
      if (missing && start < 0) start = f;
      if (!missing && start >= 0) {
        gaps.push_back({label, start, f - 1});
        start = -1;
      }
    }
  }
  return gaps;
}

std::string DescribeGaps(const MocapRecording& recording, const std::vector<MocapGap>& gaps) {
  constexpr int kListedPerLabel = 8;  // keeps the one-line message readable
  std::string text;
  for (std::size_t i = 0; i < gaps.size();) {
    const int label = gaps[i].label;
    std::size_t j = i;
    while (j < gaps.size() && gaps[j].label == label) ++j;
    if (!text.empty()) text += "; ";
    text += "'" + recording.labels[label] + "' frames ";
    for (std::size_t k = i; k < j && k < i + kListedPerLabel; ++k) {
      if (k > i) text += ", ";
      text += std::to_string(gaps[k].first_frame);
      if (gaps[k].last_frame != gaps[k].first_frame)
        text += "-" + std::to_string(gaps[k].last_frame);
    }
    if (j - i > kListedPerLabel) text += " ... (" + std::to_string(j - i) + " gaps)";
    i = j;
  }
  return text;
}

namespace {

// Lagrange polynomial through (frames[i], values[i]) evaluated at t: the cubic through two
// valid frames on each side of a gap reproduces any cubic trajectory exactly.
Eigen::Vector3d Lagrange(const std::vector<int>& frames, const std::vector<Eigen::Vector3d>& values,
                         double t) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    double w = 1.0;
    for (std::size_t j = 0; j < frames.size(); ++j) {
      if (j != i) w *= (t - frames[j]) / static_cast<double>(frames[i] - frames[j]);
    }
    p += w * values[i];
  }
  return p;
}

void FillGap(MocapRecording& recording, const MocapGap& gap) {
  const int before = gap.first_frame - 1;
  const int after = gap.last_frame + 1;
  std::vector<int> frames;
  std::vector<Eigen::Vector3d> values;
  auto use = [&](int f) {
    if (f >= 0 && f < recording.frame_count && !recording.IsMissing(f, gap.label)) {
      frames.push_back(f);
      values.push_back(recording.At(f, gap.label));
    }
  };
  use(before - 1);
  use(before);
  use(after);
  use(after + 1);
  for (int f = gap.first_frame; f <= gap.last_frame; ++f) {
    const std::size_t i = recording.Index(f, gap.label);
    recording.positions[i] = Lagrange(frames, values, f);
    recording.missing[i] = 0;
  }
}

}  // namespace

GapResult ApplyGapPolicy(const MocapRecording& recording, const std::vector<int>& labels,
                         const GapPolicy& policy) {
  policy.Check();
  GapResult result;
  GapStatistics& stats = result.statistics;
  stats.frames = recording.frame_count;
  stats.labels = static_cast<int>(labels.size());
  stats.gaps = FindGaps(recording, labels);
  for (const auto& gap : stats.gaps) stats.missing_samples += gap.Length();

  const std::string where = recording.source.empty() ? std::string() : recording.source + ": ";
  if (stats.gaps.empty()) {
    result.recording = recording;
  } else if (policy.kind == GapPolicyKind::kFail) {
    throw Error(where + "points missing (0-based frames): " + DescribeGaps(recording, stats.gaps) +
                "; use --gaps fill:N to interpolate short gaps or --gaps drop to skip frames");
  } else if (policy.kind == GapPolicyKind::kFill) {
    std::vector<MocapGap> unfillable;
    for (const auto& gap : stats.gaps) {
      if (gap.Length() > policy.max_fill_frames || gap.first_frame == 0 ||
          gap.last_frame == recording.frame_count - 1) {
        unfillable.push_back(gap);
      }
    }
    if (!unfillable.empty()) {
      throw Error(where + "gaps longer than " + std::to_string(policy.max_fill_frames) +
                  " frames or touching the first/last frame cannot be filled (0-based frames): " +
                  DescribeGaps(recording, unfillable) +
                  "; use a larger fill length, --frames to cut them off, or --gaps drop");
    }
    result.recording = recording;
    for (const auto& gap : stats.gaps) {
      FillGap(result.recording, gap);
      ++stats.filled_gaps;
      stats.filled_samples += gap.Length();
    }
  } else {
    std::vector<std::uint8_t> drop(static_cast<std::size_t>(recording.frame_count), 0);
    for (const auto& gap : stats.gaps) {
      for (int f = gap.first_frame; f <= gap.last_frame; ++f) drop[f] = 1;
    }
    MocapRecording& out = result.recording;
    out = recording;
    out.positions.clear();
    out.missing.clear();
    out.orientations.clear();
    const std::size_t n = recording.labels.size();
    for (int f = 0; f < recording.frame_count; ++f) {
      if (drop[f]) {
        stats.dropped_frames.push_back(f);
        continue;
      }
      result.kept_frames.push_back(f);
      const auto begin = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(f) * n);
      const auto end = begin + static_cast<std::ptrdiff_t>(n);
      out.positions.insert(out.positions.end(), recording.positions.begin() + begin,
                           recording.positions.begin() + end);
      out.missing.insert(out.missing.end(), recording.missing.begin() + begin,
                         recording.missing.begin() + end);
      if (recording.HasOrientations()) {
        out.orientations.insert(out.orientations.end(), recording.orientations.begin() + begin,
                                recording.orientations.begin() + end);
      }
    }
    out.frame_count = static_cast<int>(result.kept_frames.size());
    if (out.frame_count == 0) {
      throw Error(where + "every frame has a missing point, nothing left after --gaps drop: " +
                  DescribeGaps(recording, stats.gaps));
    }
    return result;
  }
  result.kept_frames.resize(static_cast<std::size_t>(recording.frame_count));
  for (int f = 0; f < recording.frame_count; ++f) result.kept_frames[f] = f;
  return result;
}

}  // namespace mannequin
