#include "io/mesh/node_rates_export.h"

#include <charconv>
#include <filesystem>
#include <memory>

#include "io/atomic_file.h"
#include "io/mesh/point_cache.h"
#include "io/progress.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

void AppendFixed6(std::string& out, double value) {
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 6);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

// The sidecar text of parts [first, last) at used step k.
std::string FormatSidecar(const RigidAnimator& animator, const std::vector<BodySegment>& parts,
                          const Eigen::Matrix3Xd& velocities, const Eigen::Matrix3Xd* accelerations,
                          int k, double fps, int first, int last) {
  std::string out = "# mannequin node velocities: data time step " +
                    std::to_string(animator.DataStep(k)) + ", " + std::to_string(fps) + " Hz\n";
  out += accelerations ? "# part node vx vy vz ax ay az (m/s, m/s^2, scan axes)\n"
                       : "# part node vx vy vz (m/s, scan axes)\n";
  for (int p = first; p < last; ++p) {
    const std::string& name = animator.PartName(p);
    const int begin = animator.PartNodeBegin(p);
    for (int i = 0; i < animator.PartNodeCount(p); ++i) {
      out += name;
      out += ' ';
      out += std::to_string(parts[p].mesh.NumberOf(i));
      for (int c = 0; c < 3; ++c) {
        out += ' ';
        AppendFixed6(out, velocities(c, begin + i));
      }
      if (accelerations) {
        for (int c = 0; c < 3; ++c) {
          out += ' ';
          AppendFixed6(out, (*accelerations)(c, begin + i));
        }
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace

AnimationExportSummary WriteNodeRates(const std::string& out, const RigidAnimator& animator,
                                      const NodeRates& rates, const std::vector<BodySegment>& parts,
                                      const NodeRatesExportOptions& options) {
  const bool gltf = options.format == AnimationFormat::kGltf;
  const fs::path folder =
      gltf && fs::path(out).extension() == ".glb" ? fs::path(out).parent_path() : fs::path(out);
  AnimationExportSummary summary;
  summary.steps = animator.StepCount();
  Pc2Header header;
  header.points = animator.NodeCount();
  header.samples = animator.StepCount();
  header.start_frame = static_cast<float>(animator.DataStep(0));
  header.sample_rate = animator.StepCount() > 1
                           ? static_cast<float>(animator.DataStep(1) - animator.DataStep(0))
                           : 1.0f;
  std::vector<std::unique_ptr<Pc2Writer>> caches;
  for (const char* name : {"positions.pc2", "velocities.pc2", "accelerations.pc2"}) {
    if (std::string(name) == "accelerations.pc2" && !rates.HasAccelerations()) break;
    caches.push_back(std::make_unique<Pc2Writer>((folder / name).string(), header));
  }
  ProgressBar progress("writing node velocities", animator.StepCount(), options.show_progress);
  Eigen::Matrix3Xd positions, velocities, accelerations;
  for (int k = 0; k < animator.StepCount(); ++k) {
    animator.Pose(k, positions);
    rates.Velocities(k, velocities);
    caches[0]->AppendFrame(positions);
    caches[1]->AppendFrame(velocities);
    if (rates.HasAccelerations()) {
      rates.Accelerations(k, accelerations);
      caches[2]->AppendFrame(accelerations);
    }
    if (options.sidecars && !gltf) {
      const Eigen::Matrix3Xd* a = rates.HasAccelerations() ? &accelerations : nullptr;
      const std::string step =
          AnimationFrameName(animator.DataStep(k), animator.DataStep(animator.StepCount() - 1));
      if (options.format == AnimationFormat::kSeg) {
        for (int p = 0; p < animator.PartCount(); ++p) {
          const std::string path = (folder / step / (animator.PartName(p) + ".vel")).string();
          WriteStringAtomically(
              path, FormatSidecar(animator, parts, velocities, a, k, rates.fps(), p, p + 1));
          summary.files.push_back(path);
        }
      } else {
        const std::string path = (folder / (step + ".vel")).string();
        WriteStringAtomically(path, FormatSidecar(animator, parts, velocities, a, k, rates.fps(), 0,
                                                  animator.PartCount()));
        summary.files.push_back(path);
      }
    }
    progress.Update(k + 1);
  }
  for (auto& cache : caches) {
    cache->Finish();
    summary.files.push_back(cache->path());
  }
  progress.Finish();
  std::error_code ec;
  for (const std::string& f : summary.files) summary.bytes += fs::file_size(f, ec);
  return summary;
}

}  // namespace mannequin
