#include "workflows/animation_parts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "body/body_model.h"
#include "core/error.h"
#include "io/legacy/control_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"

namespace mannequin {

namespace fs = std::filesystem;

AnimationParts LoadAnimationParts(const std::string& mannequin_directory,
                                  const std::string& patches_directory) {
  AnimationParts parts;
  auto add = [&parts](std::string name, const BodySegment& segment) {
    BodySegment world = segment;
    world.MoveToWorld();
    parts.nodes.push_back(world.mesh.nodes);
    parts.segments.push_back(std::move(world));
    parts.names.push_back(std::move(name));
  };
  const MannequinSegments segments = ReadMannequinDirectory(mannequin_directory);
  for (int i = 0; i < kSegmentCount; ++i) add(std::string(kSegmentNames[i]), segments[i]);
  if (patches_directory.empty()) return parts;
  if (!fs::is_directory(patches_directory))
    throw Error(ErrorLocation{patches_directory, 0, "patches"},
                "expected a directory of .seg files");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(patches_directory)) {
    if (entry.is_regular_file() && entry.path().extension() == ".seg")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    if (std::find(parts.names.begin(), parts.names.end(), name) != parts.names.end())
      throw Error(ErrorLocation{file.string(), 0, "name"},
                  "a patch file must not be named like a segment: " + name);
    add(name, ReadSegmentFile(file.string()));
  }
  return parts;
}

AnimationParts LoadControlParts(const std::string& control_path,
                                const std::string& mannequin_directory,
                                const std::string& patches_directory) {
  const AnimationControl control = ReadControlFile(control_path);
  AnimationParts parts;
  if (control.segment_files.empty()) {
    if (mannequin_directory.empty())
      throw Error(ErrorLocation{control_path, 0, "segment files"},
                  "the control file lists no segment files; give --mannequin too");
    parts = LoadAnimationParts(mannequin_directory, patches_directory);
  } else {
    for (const std::string& file : ResolveSegmentFiles(control_path, control)) {
      const std::string name = fs::path(file).stem().string();
      if (std::find(parts.names.begin(), parts.names.end(), name) != parts.names.end())
        throw Error(ErrorLocation{control_path, 0, "segment files"},
                    "two segment files are named " + name);
      BodySegment segment = ReadSegmentFile(file);
      segment.MoveToWorld();
      parts.names.push_back(name);
      parts.segments.push_back(std::move(segment));
    }
  }
  // SPEC 4.2: the control file's transform is applied to every segment before animating.
  parts.nodes.clear();
  for (BodySegment& segment : parts.segments) {
    for (Eigen::Vector3d& p : segment.mesh.nodes) p = control.world_from_segment * p;
    parts.nodes.push_back(segment.mesh.nodes);
  }
  return parts;
}

std::vector<AnimatedPart> ToAnimatedParts(const AnimationParts& parts) {
  std::vector<AnimatedPart> animated;
  for (std::size_t i = 0; i < parts.names.size(); ++i)
    animated.push_back({parts.names[i], parts.segments[i].control_points, parts.nodes[i]});
  return animated;
}

namespace {

// The lowest node of the foot segments (of every part when there is none) over the animator's
// steps, built on those parts alone so that the 100k-node torso is never posed.
double LowestSole(const AnimationParts& parts, const ControlPointSeries& data,
                  const AnimationOptions& animation) {
  AnimationParts soles;
  for (std::size_t p = 0; p < parts.names.size(); ++p) {
    if (parts.names[p] != "right_foot" && parts.names[p] != "left_foot") continue;
    soles.names.push_back(parts.names[p]);
    soles.segments.push_back(parts.segments[p]);
    soles.nodes.push_back(parts.nodes[p]);
  }
  const AnimationParts& used = soles.names.empty() ? parts : soles;
  const RigidAnimator animator(ToAnimatedParts(used), data, animation);
  double lowest = std::numeric_limits<double>::infinity();
  Eigen::Matrix3Xd positions;
  for (int k = 0; k < animator.StepCount(); ++k) {
    animator.Pose(k, positions);
    if (positions.cols() > 0) lowest = std::min(lowest, positions.row(2).minCoeff());
  }
  return std::isfinite(lowest) ? lowest : 0.0;
}

}  // namespace

FloorShift ChooseFloorShift(const AnimationParts& parts, const ControlPointSeries& data,
                            const AnimationOptions& animation, FloorMode mode) {
  AnimationOptions whole;
  whole.rest_step = animation.rest_step.value_or(animation.frames.begin.value_or(0));
  double lowest = 0.0;
  try {
    lowest = LowestSole(parts, data, whole);
  } catch (const Error&) {
    lowest = LowestSole(parts, data, animation);  // a degenerate frame outside the used ones
  }
  FloorShift shift;
  if (data.floor_z) shift.under_capture_floor = std::max(0.0, *data.floor_z - lowest);
  if (mode == FloorMode::kAuto && data.floor_z && shift.under_capture_floor == 0.0) {
    shift.shift_z = -*data.floor_z;
    shift.from = "capture floor";
  } else if (mode == FloorMode::kAuto) {
    shift.shift_z = -lowest;
    shift.from = "lowest sole";
  }
  shift.lowest_sole_z = lowest + shift.shift_z;
  return shift;
}

void ApplyFloorShift(const FloorShift& shift, AnimationParts& parts, ControlPointSeries& data) {
  if (shift.shift_z == 0.0) return;
  for (Eigen::Vector3d& p : data.points) p.z() += shift.shift_z;
  if (data.floor_z) *data.floor_z += shift.shift_z;
  for (BodySegment& segment : parts.segments)
    for (Eigen::Vector3d& p : segment.mesh.nodes) p.z() += shift.shift_z;
  for (auto& nodes : parts.nodes)
    for (Eigen::Vector3d& p : nodes) p.z() += shift.shift_z;
}

double MotionRate(double fps, const ControlPointSeries& data, const std::string& data_path,
                  const WorkflowLog& log, double fallback_hz) {
  if (fps > 0) return fps;
  if (data.rate_hz > 0) return data.rate_hz;
  std::ostringstream note;
  note << data_path << " states no frame rate (no " << data_path << ".meta sidecar); using "
       << fallback_hz << " Hz, give --fps to set it";
  log.Note(note.str());
  return fallback_hz;
}

void SetRestStep(AnimationOptions& animation, std::optional<int> rest, int steps) {
  if (!rest) return;
  if (*rest >= steps) {
    throw Error(ErrorLocation{"", 0, "--rest-frame"}, "frame " + std::to_string(*rest) +
                                                          " is beyond the data: it has " +
                                                          std::to_string(steps) + " frames");
  }
  animation.rest_step = *rest;
}

}  // namespace mannequin
