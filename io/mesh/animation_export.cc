#include "io/mesh/animation_export.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "body/body_model.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/legacy/segment_file.h"
#include "io/mesh/gltf.h"
#include "io/mesh/ply.h"
#include "io/mesh/segment_colours.h"
#include "io/progress.h"
#include "kinematics/group_tree.h"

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

std::string FormatObjStep(const AnimationFrames& frames, const std::vector<BodySegment>& parts,
                          const Eigen::Matrix3Xd& positions, int data_step) {
  std::string out = "# mannequin animate: data frame " + std::to_string(data_step) + " (metres)\n";
  out.reserve(out.size() + 40 * positions.cols() + 24 * positions.cols());
  long first_vertex = 1;
  for (int p = 0; p < frames.PartCount(); ++p) {
    const std::string& name = frames.PartName(p);
    out += "o " + name + "\ng " + name + "\n";
    const int begin = frames.PartNodeBegin(p);
    for (int i = 0; i < frames.PartNodeCount(p); ++i) {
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
    first_vertex += frames.PartNodeCount(p);
  }
  return out;
}

std::uintmax_t SizeOf(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  return ec ? 0 : size;
}

}  // namespace

void AnimationExportOptions::Check() const {
  if (!(std::isfinite(rate_hz) && rate_hz > 0))
    throw Error(ErrorLocation{"", 0, "fps"}, "the rate must be a finite number above 0 Hz");
}

std::string FloorShiftText(const FloorShift& floor) {
  std::ostringstream out;
  out << "floor: " << floor.from;
  if (floor.under_capture_floor > 0)
    out << " (the soles reach " << floor.under_capture_floor * 1000.0
        << " mm below the capture's floor)";
  if (floor.from != "kept") out << ", shifted " << floor.shift_z << " m along z";
  out << "; lowest sole over the motion at z = " << floor.lowest_sole_z << " m\n";
  return out.str();
}

std::string AnimationGlbPath(const std::string& out) {
  return EndsWith(out, ".glb") ? out : (fs::path(out) / "mannequin.glb").string();
}

std::string AnimationFrameName(int frame, int last_frame) {
  const int width = std::max(4, static_cast<int>(std::to_string(std::max(last_frame, 0)).size()));
  std::string digits = std::to_string(frame);
  if (static_cast<int>(digits.size()) < width) digits.insert(0, width - digits.size(), '0');
  return "frame_" + digits;
}

namespace {

// The body tree (SPEC 6.5) the skin's joints follow.
constexpr GroupTree<kGroupCount> kBodyTree = MakeGroupTree(kGroupParents);

// Parent of a SPEC 3 group in the body tree ("" for the root, the pelvis, and for groups
// outside SPEC 3).
std::string_view ParentGroupName(std::string_view group) {
  const int g = GroupIndex(group);
  const int parent = g < 0 ? -1 : kBodyTree.parent[g];
  return parent < 0 ? std::string_view() : kGroups[parent].name;
}

// Depth in the tree, so that sorting by it puts parents before children; groups outside
// SPEC 3 (patches on other triples) come last.
int GroupDepth(std::string_view group) {
  const int g = GroupIndex(group);
  return g < 0 ? kGroupCount : kBodyTree.Depth(g);
}

}  // namespace

GltfAnimation MakeGltfAnimation(const AnimationFrames& frames,
                                const std::vector<BodySegment>& parts, double rate_hz,
                                std::vector<Mesh>& meshes) {
  GltfAnimation clip;
  const int steps = frames.StepCount();
  for (int k = 0; k < steps; ++k)
    clip.times_s.push_back((frames.DataStep(k) - frames.DataStep(0)) / rate_hz);

  // One joint per group, parents first; the first part of a group gives its frames.
  std::vector<int> first_part_of_joint;
  std::vector<std::string> group_of_joint;
  for (int p = 0; p < frames.PartCount(); ++p) {
    const std::string& group = frames.GroupName(p);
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
      const RigidTransform<double> world_from_group =
          frames.WorldFromGroup(first_part_of_joint[j], k);
      joint.rotations.emplace_back(world_from_group.rotation);
      joint.translations.push_back(world_from_group.translation);
    }
    joint_names.push_back(joint.name);
    clip.joints.push_back(std::move(joint));
  }

  // Meshes in frame coordinates x_n = E0 (X_n - O0); pose at step k is X = O(k) + E(k)^T x.
  meshes.assign(frames.PartCount(), Mesh{});
  const Eigen::Matrix3Xd& local = frames.LocalCoordinates();
  for (int p = 0; p < frames.PartCount(); ++p) {
    Mesh& mesh = meshes[p];
    mesh.polygons = parts[p].mesh.polygons;
    mesh.nodes.resize(frames.PartNodeCount(p));
    for (int i = 0; i < frames.PartNodeCount(p); ++i)
      mesh.nodes[i] = local.col(frames.PartNodeBegin(p) + i);
    GltfPart part;
    part.name = frames.PartName(p);
    part.mesh = &mesh;
    part.joint =
        static_cast<int>(std::find(joint_names.begin(), joint_names.end(), frames.GroupName(p)) -
                         joint_names.begin());
    const Rgb colour = SegmentColour(part.name, parts[p].control_points);
    part.base_colour = {float(SrgbToLinear(colour.r)), float(SrgbToLinear(colour.g)),
                        float(SrgbToLinear(colour.b)), 1.0f};
    clip.parts.push_back(part);
  }
  return clip;
}

namespace {

void CheckParts(const AnimationFrames& frames, const std::vector<BodySegment>& parts) {
  if (static_cast<int>(parts.size()) != frames.PartCount())
    throw Error("animation export: " + std::to_string(parts.size()) + " parts given for " +
                std::to_string(frames.PartCount()) + " animated parts");
  for (int p = 0; p < frames.PartCount(); ++p) {
    if (static_cast<int>(parts[p].mesh.nodes.size()) != frames.PartNodeCount(p))
      throw Error("animation export: part " + frames.PartName(p) +
                  " has a different node count than the animated part");
  }
}

// Every file written, with the bytes they hold.
struct WrittenFiles {
  AnimationExportSummary& summary;
  void Add(const std::string& path) {
    summary.files.push_back(path);
    summary.bytes += SizeOf(path);
  }
};

void WriteGlbAnimation(const std::string& out, const AnimationFrames& frames,
                       const std::vector<BodySegment>& parts, const AnimationExportOptions& options,
                       WrittenFiles& written) {
  const std::string path = AnimationGlbPath(out);
  std::vector<Mesh> meshes;
  const GltfAnimation clip = MakeGltfAnimation(frames, parts, options.rate_hz, meshes);
  GltfExportOptions gltf;
  gltf.layout = options.gltf_layout;
  gltf.motion.rate_hz = options.rate_hz;
  gltf.motion.first_frame = frames.DataStep(0);
  gltf.motion.last_frame = frames.DataStep(frames.StepCount() - 1);
  gltf.motion.stride = frames.StepCount() > 1 ? frames.DataStep(1) - frames.DataStep(0) : 1;
  gltf.motion.floor_shift_m = options.floor.shift_z;
  gltf.motion.floor_from = options.floor.from;
  WriteAnimatedGlb(path, clip, gltf);
  written.Add(path);
}

// PLY: one merged mesh whose polygons are fixed; only the nodes change per step.
Mesh MergedPolygons(const AnimationFrames& frames, const std::vector<BodySegment>& parts) {
  Mesh merged;
  for (int p = 0; p < frames.PartCount(); ++p) {
    for (Polygon polygon : parts[p].mesh.polygons) {
      for (int c = 0; c < 4; ++c) polygon.nodes[c] += frames.PartNodeBegin(p);
      merged.polygons.push_back(polygon);
    }
  }
  merged.nodes.resize(frames.NodeCount());
  return merged;
}

// seg: one folder per step, one segment file per part, R = I, t = 0.
void WriteSegStep(const fs::path& folder, const AnimationFrames& frames,
                  const std::vector<BodySegment>& parts, const Eigen::Matrix3Xd& positions,
                  WrittenFiles& written) {
  for (int p = 0; p < frames.PartCount(); ++p) {
    BodySegment segment = parts[p];
    segment.world_from_file = {};
    const int begin = frames.PartNodeBegin(p);
    for (int i = 0; i < frames.PartNodeCount(p); ++i)
      segment.mesh.nodes[i] = positions.col(begin + i);
    const std::string path = (folder / (frames.PartName(p) + ".seg")).string();
    WriteSegmentFile(path, segment);
    written.Add(path);
  }
}

}  // namespace

AnimationExportSummary WriteAnimation(const std::string& out, const AnimationFrames& frames,
                                      const std::vector<BodySegment>& parts,
                                      const AnimationExportOptions& options) {
  options.Check();
  CheckParts(frames, parts);
  AnimationExportSummary summary;
  summary.steps = frames.StepCount();
  WrittenFiles written{summary};
  if (options.format == AnimationFormat::kGltf) {
    WriteGlbAnimation(out, frames, parts, options, written);
    return summary;
  }

  fs::create_directories(out);
  const char* label = options.format == AnimationFormat::kSeg   ? "writing segment files"
                      : options.format == AnimationFormat::kObj ? "writing OBJ sequence"
                                                                : "writing PLY sequence";
  ProgressBar progress(label, frames.StepCount(), options.show_progress);
  Eigen::Matrix3Xd positions;
  Mesh merged;
  if (options.format == AnimationFormat::kPly) merged = MergedPolygons(frames, parts);
  for (int k = 0; k < frames.StepCount(); ++k) {
    frames.Pose(k, positions);
    const std::string step =
        AnimationFrameName(frames.DataStep(k), frames.DataStep(frames.StepCount() - 1));
    if (options.format == AnimationFormat::kSeg) {
      WriteSegStep(fs::path(out) / step, frames, parts, positions, written);
    } else if (options.format == AnimationFormat::kObj) {
      const std::string path = (fs::path(out) / (step + ".obj")).string();
      WriteStringAtomically(path, FormatObjStep(frames, parts, positions, frames.DataStep(k)));
      written.Add(path);
    } else {
      for (int i = 0; i < frames.NodeCount(); ++i) merged.nodes[i] = positions.col(i);
      const std::string path = (fs::path(out) / (step + ".ply")).string();
      WritePlyFile(path, merged, PlyFormat::kBinaryLittleEndian);
      written.Add(path);
    }
    progress.Update(k + 1);
  }
  progress.Finish();
  return summary;
}

}  // namespace mannequin
