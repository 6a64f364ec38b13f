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
std::string FormatSidecar(const AnimationFrames& frames, const std::vector<BodySegment>& parts,
                          const Eigen::Matrix3Xd& velocities, const Eigen::Matrix3Xd* accelerations,
                          int k, double fps, int first, int last) {
  std::string out = "# mannequin node velocities: data time step " +
                    std::to_string(frames.DataStep(k)) + ", " + std::to_string(fps) + " Hz\n";
  out += accelerations ? "# part node vx vy vz ax ay az (m/s, m/s^2, scan axes)\n"
                       : "# part node vx vy vz (m/s, scan axes)\n";
  for (int p = first; p < last; ++p) {
    const std::string& name = frames.PartName(p);
    const int begin = frames.PartNodeBegin(p);
    for (int i = 0; i < frames.PartNodeCount(p); ++i) {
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

AnimationExportSummary WriteNodeRates(const std::string& out, const AnimationFrames& frames,
                                      const NodeRateFrames& rates,
                                      const std::vector<BodySegment>& parts,
                                      const NodeRatesExportOptions& options) {
  const bool gltf = options.format == AnimationFormat::kGltf;
  const fs::path folder =
      gltf && fs::path(out).extension() == ".glb" ? fs::path(out).parent_path() : fs::path(out);
  AnimationExportSummary summary;
  summary.steps = frames.StepCount();
  Pc2Header header;
  header.points = frames.NodeCount();
  header.samples = frames.StepCount();
  header.start_frame = static_cast<float>(frames.DataStep(0));
  header.sample_rate =
      frames.StepCount() > 1 ? static_cast<float>(frames.DataStep(1) - frames.DataStep(0)) : 1.0f;
  std::vector<std::unique_ptr<Pc2Writer>> caches;
  for (const char* name : {"positions.pc2", "velocities.pc2", "accelerations.pc2"}) {
    if (std::string(name) == "accelerations.pc2" && !rates.HasAccelerations()) break;
    caches.push_back(std::make_unique<Pc2Writer>((folder / name).string(), header));
  }
  ProgressBar progress("writing node velocities", frames.StepCount(), options.show_progress);
  Eigen::Matrix3Xd positions, velocities, accelerations;
  for (int k = 0; k < frames.StepCount(); ++k) {
    frames.Pose(k, positions);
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
          AnimationFrameName(frames.DataStep(k), frames.DataStep(frames.StepCount() - 1));
      if (options.format == AnimationFormat::kSeg) {
        for (int p = 0; p < frames.PartCount(); ++p) {
          const std::string path = (folder / step / (frames.PartName(p) + ".vel")).string();
          WriteStringAtomically(
              path, FormatSidecar(frames, parts, velocities, a, k, rates.Fps(), p, p + 1));
          summary.files.push_back(path);
        }
      } else {
        const std::string path = (folder / (step + ".vel")).string();
        WriteStringAtomically(path, FormatSidecar(frames, parts, velocities, a, k, rates.Fps(), 0,
                                                  frames.PartCount()));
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
