#include "io/mesh/animation_export.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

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
  std::string out = "# mannequin animate: data time step " + std::to_string(data_step) + "\n";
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
    world.mesh = segment.WorldMesh();
    world.world_from_file_rotation.setIdentity();
    world.world_from_file_translation.setZero();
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
      segment.mesh = segment.WorldMesh();
      segment.world_from_file_rotation.setIdentity();
      segment.world_from_file_translation.setZero();
      parts.names.push_back(name);
      parts.segments.push_back(std::move(segment));
    }
  }
  // SPEC 4.2: the control file's transform is applied to every segment before animating.
  parts.nodes.clear();
  for (BodySegment& segment : parts.segments) {
    for (Eigen::Vector3d& p : segment.mesh.nodes) p = control.rotation * p + control.translation;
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
  if (!(std::isfinite(fps) && fps > 0))
    throw Error(ErrorLocation{"", 0, "fps"}, "must be a finite number above 0");
}

std::string AnimationStepName(int k, int step_count) {
  const int width =
      std::max(4, static_cast<int>(std::to_string(std::max(step_count - 1, 0)).size()));
  std::string digits = std::to_string(k);
  if (static_cast<int>(digits.size()) < width) digits.insert(0, width - digits.size(), '0');
  return "step_" + digits;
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
    // Meshes in frame coordinates x_n = E0 (X_n - O0); node pose at step k is X = O(k) + E(k)^T x.
    std::vector<Mesh> meshes(animator.PartCount());
    std::vector<GltfAnimatedNode> nodes(animator.PartCount());
    const Eigen::Matrix3Xd& local = animator.LocalCoordinates();
    for (int p = 0; p < animator.PartCount(); ++p) {
      Mesh& mesh = meshes[p];
      mesh.polygons = parts[p].mesh.polygons;
      mesh.nodes.resize(animator.PartNodeCount(p));
      for (int i = 0; i < animator.PartNodeCount(p); ++i)
        mesh.nodes[i] = local.col(animator.PartNodeBegin(p) + i);
      GltfAnimatedNode& node = nodes[p];
      node.name = animator.PartName(p);
      node.mesh = &mesh;
      const Rgb colour = SegmentColour(node.name, parts[p].control_points);
      node.base_colour = {float(SrgbToLinear(colour.r)), float(SrgbToLinear(colour.g)),
                          float(SrgbToLinear(colour.b)), 1.0f};
      node.rotations.reserve(animator.StepCount());
      node.translations.reserve(animator.StepCount());
      for (int k = 0; k < animator.StepCount(); ++k) {
        const ThreePointFrame& frame = animator.Frame(p, k);
        node.rotations.emplace_back(Eigen::Matrix3d(frame.frame_from_world.transpose()));
        node.translations.push_back(frame.origin);
      }
    }
    GltfExportOptions gltf;
    gltf.fps = options.fps;
    WriteAnimatedGlb(path, nodes, gltf);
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
    const std::string step = AnimationStepName(k, animator.StepCount());
    switch (options.format) {
      case AnimationFormat::kSeg: {
        const fs::path folder = fs::path(out) / step;
        for (int p = 0; p < animator.PartCount(); ++p) {
          BodySegment segment = parts[p];
          segment.world_from_file_rotation.setIdentity();
          segment.world_from_file_translation.setZero();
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
