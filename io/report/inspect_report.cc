#include "io/report/inspect_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace mannequin {

std::string InspectJson(const MocapRecording& recording, const std::vector<int>& frames,
                        const std::vector<std::string>& warnings) {
  // ordered_json keeps the file's label order in "missing" and "points".
  nlohmann::ordered_json out;
  out["format"] = recording.format;
  out["frames"] = recording.frame_count;
  out["rate"] = recording.rate_hz;
  out["rate_units"] = "Hz";
  out["units"] = recording.units;
  if (recording.metres_per_unit > 0.0) out["metres_per_unit"] = recording.metres_per_unit;
  out["first_frame_number"] = recording.first_frame_number;
  out["labels"] = recording.labels;
  nlohmann::ordered_json missing = nlohmann::ordered_json::object();
  for (int l = 0; l < recording.LabelCount(); ++l) {
    missing[recording.labels[l]] = recording.MissingFrameCount(l);
  }
  out["missing"] = missing;
  nlohmann::ordered_json positions = nlohmann::ordered_json::array();
  for (const int frame : frames) {
    nlohmann::ordered_json points = nlohmann::ordered_json::object();
    for (int l = 0; l < recording.LabelCount(); ++l) {
      if (recording.IsMissing(frame, l)) {
        points[recording.labels[l]] = nullptr;
      } else {
        const Eigen::Vector3d& p = recording.At(frame, l);
        points[recording.labels[l]] = {p.x(), p.y(), p.z()};
      }
    }
    positions.push_back({{"index", frame}, {"points", points}});
  }
  if (!frames.empty()) {
    out["frame"] = positions[0];
    out["positions"] = positions;
  }
  out["warnings"] = warnings;
  return out.dump(2) + "\n";
}

std::string InspectText(const MocapRecording& recording, const std::vector<int>& frames) {
  std::ostringstream out;
  out << "format  " << recording.format << "\n";
  out << "frames  " << recording.frame_count << "\n";
  out << "rate    " << recording.rate_hz << " Hz\n";
  out << "units   " << (recording.units.empty() ? "(not declared)" : recording.units) << "\n";
  out << "labels  " << recording.LabelCount() << "\n";
  char line[256];
  for (int l = 0; l < recording.LabelCount(); ++l) {
    const int missing = recording.MissingFrameCount(l);
    std::snprintf(line, sizeof line, "  %-24s", recording.labels[l].c_str());
    out << line;
    if (missing > 0) out << " missing in " << missing << " frames";
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const int frame = frames[i];
      if (i > 0) out << "\n" << std::string(26, ' ');
      if (recording.IsMissing(frame, l)) {
        out << "  frame " << frame << ": missing";
      } else {
        const Eigen::Vector3d& p = recording.At(frame, l);
        std::snprintf(line, sizeof line, "  frame %d: %12.4f %12.4f %12.4f", frame, p.x(), p.y(),
                      p.z());
        out << line;
      }
    }
    out << "\n";
  }
  return out.str();
}

std::string GapStatisticsText(const MocapRecording& recording, const GapStatistics& stats) {
  std::ostringstream out;
  out << "gaps: " << stats.frames << " frames x " << stats.labels << " labels used, "
      << stats.missing_samples << " missing samples in " << stats.gaps.size() << " gaps";
  if (!stats.gaps.empty()) {
    out << " (longest " << stats.LongestGap() << " frames)";
    std::vector<std::pair<int, int>> per_label;  // (missing frames, label)
    for (const auto& gap : stats.gaps) {
      auto it = std::find_if(per_label.begin(), per_label.end(),
                             [&](const auto& p) { return p.second == gap.label; });
      if (it == per_label.end()) {
        per_label.push_back({gap.Length(), gap.label});
      } else {
        it->first += gap.Length();
      }
    }
    std::sort(per_label.begin(), per_label.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    out << "; most missing:";
    for (std::size_t i = 0; i < per_label.size() && i < 5; ++i) {
      out << (i ? ", " : " ") << recording.labels[per_label[i].second] << " " << per_label[i].first;
    }
  }
  if (stats.filled_gaps > 0) {
    out << "; filled " << stats.filled_gaps << " gaps (" << stats.filled_samples << " samples)";
  }
  if (!stats.dropped_frames.empty())
    out << "; dropped " << stats.dropped_frames.size() << " frames";
  out << "\n";
  return out.str();
}

std::string MocapOrientationText(const MocapOrientation& orientation) {
  auto direction = [](const Eigen::Vector3d& v) {
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(std::abs(v[axis]) - 1.0) < 1e-12) {
        return std::string(v[axis] < 0 ? "-" : "+") + static_cast<char>('x' + axis);
      }
    }
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
    return std::string(buffer);
  };
  std::ostringstream out;
  out << "axes: up " << direction(orientation.up_in_source) << ", facing "
      << direction(orientation.front_in_source) << " in the file's axes, from the "
      << orientation.heading_from << " over " << orientation.frames_used << " frames\n";
  return out.str();
}

}  // namespace mannequin
