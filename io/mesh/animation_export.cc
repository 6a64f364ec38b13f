#include "io/mesh/animation_export.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>

#include "body/body_model.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/legacy/control_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "io/mesh/gltf.h"
#include "io/mesh/ply.h"
#include "io/mesh/segment_colours.h"
#include "io/progress.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

bool EndsWith(std::string_view text, std::string_view tail) {
  return text.size() >= tail.size() && text.substr(text.size() - tail.size()) == tail;
}

// Appends `value` with 6 decimals (1e-6 m): the OBJ sequence is for viewing, and 1000 steps of
// a 115k-node scan must stay a sane size (shortest round-trip doubles take ~2.5x the space).
void AppendFixed6(std::string& out, double value) {
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 6);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

std::string FormatObjStep(const RigidAnimator& animator, const std::vector<BodySegment>& parts,
                          const Eigen::Matrix3Xd& positions, int data_step) {
  std::string out = "# mannequin animate: data frame " + std::to_string(data_step) + " (metres)\n";
  out.reserve(out.size() + 40 * positions.cols() + 24 * positions.cols());
  long first_vertex = 1;
  for (int p = 0; p < animator.PartCount(); ++p) {
    const std::string& name = animator.PartName(p);
    out += "o " + name + "\ng " + name + "\n";
    const int begin = animator.PartNodeBegin(p);
    for (int i = 0; i < animator.PartNodeCount(p); ++i) {
      out += "v ";
      AppendFixed6(out, positions(0, begin + i));
      out += ' ';
      AppendFixed6(out, positions(1, begin + i));
      out += ' ';
      AppendFixed6(out, positions(2, begin + i));
      out += '\n';
    }
    for (const Polygon& polygon : parts[p].mesh.polygons) {
      out += 'f';
      for (int c = 0; c < polygon.size; ++c) {
        out += ' ';
        out += std::to_string(first_vertex + polygon.nodes[c]);
      }
      out += '\n';
    }
    first_vertex += animator.PartNodeCount(p);
  }
  return out;
}

std::uintmax_t SizeOf(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  return ec ? 0 : size;
}

}  // namespace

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

AnimationFormat ParseAnimationFormat(std::string_view text) {
  if (text == "seg") return AnimationFormat::kSeg;
  if (text == "obj") return AnimationFormat::kObj;
  if (text == "ply") return AnimationFormat::kPly;
  if (text == "gltf" || text == "glb") return AnimationFormat::kGltf;
  throw Error(ErrorLocation{"", 0, "format"},
              "expected seg, obj, ply or gltf, got '" + std::string(text) + "'");
}

void AnimationExportOptions::Check() const {
  if (!(std::isfinite(rate_hz) && rate_hz > 0))
    throw Error(ErrorLocation{"", 0, "fps"}, "the rate must be a finite number above 0 Hz");
}

FloorMode ParseFloorMode(std::string_view text) {
  if (text == "auto") return FloorMode::kAuto;
  if (text == "keep") return FloorMode::kKeep;
  throw Error(ErrorLocation{"", 0, "--floor"},
              "expected auto or keep, got '" + std::string(text) + "'");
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

std::string AnimationFrameName(int frame, int last_frame) {
  const int width = std::max(4, static_cast<int>(std::to_string(std::max(last_frame, 0)).size()));
  std::string digits = std::to_string(frame);
  if (static_cast<int>(digits.size()) < width) digits.insert(0, width - digits.size(), '0');
  return "frame_" + digits;
}

namespace {

// Parent of a SPEC 3 group in the body tree ("" for the root, the pelvis, and for groups
// outside SPEC 3).
std::string_view ParentGroupName(std::string_view group) {
  const int g = GroupIndex(group);
  const int parent = g < 0 ? -1 : ParentGroup(g);
  return parent < 0 ? std::string_view() : kGroups[parent].name;
}

// Depth in the hierarchy above, so that sorting by it puts parents before children; groups
// outside SPEC 3 (patches on other triples) come last.
int GroupDepth(std::string_view group) {
  if (group == "pelvis") return 0;
  bool known = false;
  for (const GroupSpec& spec : kGroups) known = known || spec.name == group;
  if (!known) return 100;
  int depth = 0;
  for (std::string_view g = group; !g.empty(); g = ParentGroupName(g)) ++depth;
  return depth;
}

}  // namespace

GltfAnimation MakeGltfAnimation(const RigidAnimator& animator,
                                const std::vector<BodySegment>& parts, double rate_hz,
                                std::vector<Mesh>& meshes) {
  GltfAnimation clip;
  const int steps = animator.StepCount();
  for (int k = 0; k < steps; ++k)
    clip.times_s.push_back((animator.DataStep(k) - animator.DataStep(0)) / rate_hz);

  // One joint per group, parents first; the first part of a group gives its frames.
  std::vector<int> first_part_of_joint;
  std::vector<std::string> group_of_joint;
  for (int p = 0; p < animator.PartCount(); ++p) {
    const std::string& group = animator.GroupName(p);
    if (std::find(group_of_joint.begin(), group_of_joint.end(), group) == group_of_joint.end()) {
      group_of_joint.push_back(group);
      first_part_of_joint.push_back(p);
    }
  }
  std::vector<int> order(group_of_joint.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return GroupDepth(group_of_joint[a]) < GroupDepth(group_of_joint[b]);
  });
  std::vector<std::string> joint_names;
  for (int j : order) {
    GltfJoint joint;
    joint.name = group_of_joint[j];
    // The nearest ancestor present in this animation.
    for (std::string_view g = ParentGroupName(joint.name); !g.empty() && joint.parent < 0;
         g = ParentGroupName(g)) {
      const auto it = std::find(joint_names.begin(), joint_names.end(), g);
      if (it != joint_names.end()) joint.parent = static_cast<int>(it - joint_names.begin());
    }
    for (int k = 0; k < steps; ++k) {
      const ThreePointFrame& frame = animator.Frame(first_part_of_joint[j], k);
      joint.rotations.emplace_back(Eigen::Matrix3d(frame.frame_from_world.transpose()));
      joint.translations.push_back(frame.origin);
    }
    joint_names.push_back(joint.name);
    clip.joints.push_back(std::move(joint));
  }

  // Meshes in frame coordinates x_n = E0 (X_n - O0); pose at step k is X = O(k) + E(k)^T x.
  meshes.assign(animator.PartCount(), Mesh{});
  const Eigen::Matrix3Xd& local = animator.LocalCoordinates();
  for (int p = 0; p < animator.PartCount(); ++p) {
    Mesh& mesh = meshes[p];
    mesh.polygons = parts[p].mesh.polygons;
    mesh.nodes.resize(animator.PartNodeCount(p));
    for (int i = 0; i < animator.PartNodeCount(p); ++i)
      mesh.nodes[i] = local.col(animator.PartNodeBegin(p) + i);
    GltfPart part;
    part.name = animator.PartName(p);
    part.mesh = &mesh;
    part.joint =
        static_cast<int>(std::find(joint_names.begin(), joint_names.end(), animator.GroupName(p)) -
                         joint_names.begin());
    const Rgb colour = SegmentColour(part.name, parts[p].control_points);
    part.base_colour = {float(SrgbToLinear(colour.r)), float(SrgbToLinear(colour.g)),
                        float(SrgbToLinear(colour.b)), 1.0f};
    clip.parts.push_back(part);
  }
  return clip;
}

AnimationExportSummary WriteAnimation(const std::string& out, const RigidAnimator& animator,
                                      const std::vector<BodySegment>& parts,
                                      const AnimationExportOptions& options) {
  options.Check();
  if (static_cast<int>(parts.size()) != animator.PartCount())
    throw Error("animation export: " + std::to_string(parts.size()) + " parts given for " +
                std::to_string(animator.PartCount()) + " animated parts");
  for (int p = 0; p < animator.PartCount(); ++p) {
    if (static_cast<int>(parts[p].mesh.nodes.size()) != animator.PartNodeCount(p))
      throw Error("animation export: part " + animator.PartName(p) +
                  " has a different node count than the animated part");
  }
  AnimationExportSummary summary;
  summary.steps = animator.StepCount();
  auto record = [&summary](const std::string& path) {
    summary.files.push_back(path);
    summary.bytes += SizeOf(path);
  };

  if (options.format == AnimationFormat::kGltf) {
    const std::string path =
        EndsWith(out, ".glb") ? out : (fs::path(out) / "mannequin.glb").string();
    std::vector<Mesh> meshes;
    const GltfAnimation clip = MakeGltfAnimation(animator, parts, options.rate_hz, meshes);
    GltfExportOptions gltf;
    gltf.layout = options.gltf_layout;
    gltf.motion.rate_hz = options.rate_hz;
    gltf.motion.first_frame = animator.DataStep(0);
    gltf.motion.last_frame = animator.DataStep(animator.StepCount() - 1);
    gltf.motion.stride = animator.StepCount() > 1 ? animator.DataStep(1) - animator.DataStep(0) : 1;
    gltf.motion.floor_shift_m = options.floor.shift_z;
    gltf.motion.floor_from = options.floor.from;
    WriteAnimatedGlb(path, clip, gltf);
    record(path);
    return summary;
  }

  fs::create_directories(out);
  const char* label = options.format == AnimationFormat::kSeg   ? "writing segment files"
                      : options.format == AnimationFormat::kObj ? "writing OBJ sequence"
                                                                : "writing PLY sequence";
  ProgressBar progress(label, animator.StepCount(), options.show_progress);
  Eigen::Matrix3Xd positions;

  // PLY: one merged mesh whose polygons are fixed; only the nodes change per step.
  Mesh merged;
  if (options.format == AnimationFormat::kPly) {
    for (int p = 0; p < animator.PartCount(); ++p) {
      for (Polygon polygon : parts[p].mesh.polygons) {
        for (int c = 0; c < 4; ++c) polygon.nodes[c] += animator.PartNodeBegin(p);
        merged.polygons.push_back(polygon);
      }
    }
    merged.nodes.resize(animator.NodeCount());
  }

  for (int k = 0; k < animator.StepCount(); ++k) {
    animator.Pose(k, positions);
    const std::string step =
        AnimationFrameName(animator.DataStep(k), animator.DataStep(animator.StepCount() - 1));
    switch (options.format) {
      case AnimationFormat::kSeg: {
        const fs::path folder = fs::path(out) / step;
        for (int p = 0; p < animator.PartCount(); ++p) {
          BodySegment segment = parts[p];
          segment.world_from_file = {};
          const int begin = animator.PartNodeBegin(p);
          for (int i = 0; i < animator.PartNodeCount(p); ++i)
            segment.mesh.nodes[i] = positions.col(begin + i);
          const std::string path = (folder / (animator.PartName(p) + ".seg")).string();
          WriteSegmentFile(path, segment);
          record(path);
        }
        break;
      }
      case AnimationFormat::kObj: {
        const std::string path = (fs::path(out) / (step + ".obj")).string();
        WriteStringAtomically(path,
                              FormatObjStep(animator, parts, positions, animator.DataStep(k)));
        record(path);
        break;
      }
      case AnimationFormat::kPly: {
        for (int i = 0; i < animator.NodeCount(); ++i) merged.nodes[i] = positions.col(i);
        const std::string path = (fs::path(out) / (step + ".ply")).string();
        WritePlyFile(path, merged, PlyFormat::kBinaryLittleEndian);
        record(path);
        break;
      }
      case AnimationFormat::kGltf:
        break;  // handled above
    }
    progress.Update(k + 1);
  }
  progress.Finish();
  return summary;
}

}  // namespace mannequin
