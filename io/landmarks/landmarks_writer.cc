#include "io/landmarks/landmarks_writer.h"

#include <cstdio>

#include "io/atomic_file.h"
#include "io/landmarks/landmarks_file.h"

namespace mannequin {
namespace {

std::string Point(const Eigen::Vector3d& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "[%.6g, %.6g, %.6g]", p.x(), p.y(), p.z());
  return buffer;
}

}  // namespace

std::string LandmarksYaml(const JointLandmarks& landmarks, const std::string& units,
                          const std::string& up, const std::string& front,
                          const std::vector<std::string>& comments) {
  const InputFrame frame = MakeInputFrame(units, up, front, ErrorLocation{"", 0, "frame"});
  // p_in_input = scan_from_input^T p_in_scan / metres_per_unit (a rotation: inverse = transpose).
  auto to_input = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return frame.scan_from_input.transpose() * p / frame.metres_per_unit;
  };
  std::string out;
  // Every line of a comment stays a comment (a note listing a mesh's parts spans several lines,
  // which the reader would otherwise take for keys).
  for (const std::string& c : comments) {
    std::size_t begin = 0;
    for (std::size_t end; (end = c.find('\n', begin)) != std::string::npos; begin = end + 1) {
      out += "# " + c.substr(begin, end - begin) + "\n";
    }
    out += "# " + c.substr(begin) + "\n";
  }
  out += "units: " + units + "\nup: " + up + "\nfront: " + front + "\njoints:\n";
  for (int j = 0; j < kJointCount; ++j) {
    if (!landmarks.centres[j]) continue;
    out +=
        "  " + std::string(kJoints[j].name) + ": " + Point(to_input(*landmarks.centres[j])) + "\n";
  }
  if (landmarks.head_top) out += "head_top: " + Point(to_input(*landmarks.head_top)) + "\n";
  return out;
}

void WriteLandmarksYaml(const std::string& path, const JointLandmarks& landmarks,
                        const std::string& units, const std::string& up, const std::string& front,
                        const std::vector<std::string>& comments) {
  WriteStringAtomically(path, LandmarksYaml(landmarks, units, up, front, comments));
}

}  // namespace mannequin
