#pragma once
// Video encoding through OpenCV's videoio, which lives in a plugin (io/render/video/) loaded on
// the first video write. Why: linking videoio makes every process map ~200 more shared
// libraries (FFmpeg, GStreamer, libdc1394, GDAL via imgcodecs, ...), ~0.3 s of CPU at each start
// of the CLI even for commands that write no video, and a batch starts the CLI once per step.

#include <string>

#include "io/render/image.h"

namespace mannequin {

// One open video file; frames must all have the size it was opened with.
class VideoSink {
 public:
  virtual ~VideoSink() = default;
  virtual void Write(const Image& frame) = 0;
  // Flushes and closes the file; later writes are ignored.
  virtual void Close() = 0;
};

// The plugin's table; its one exported symbol, mannequin_video_plugin(), returns it. Bump the
// version when the layout changes, so a stale plugin beside a new binary is refused, not misread.
inline constexpr int kVideoPluginVersion = 2;  // 2: frames as Image, not cv::Mat
struct VideoPlugin {
  int version = kVideoPluginVersion;
  // An open video (caller owns it), or nullptr when OpenCV has no encoder or backend for it.
  VideoSink* (*open)(const std::string& path, int fourcc, double fps, ImageSize size) = nullptr;
};

// The loaded plugin. Looks, in order, at $MANNEQUIN_VIDEO_PLUGIN, under
// <executable>/../lib/mannequin/ (an installed CLI, even in a moved prefix), in this build tree
// and under the configured install prefix; throws Error naming every place it looked when none
// loads.
const VideoPlugin& LoadVideoPlugin();

// FOURCC code as cv::VideoWriter::fourcc computes it (that function lives in videoio).
constexpr int FourCc(char c1, char c2, char c3, char c4) {
  return (c1 & 255) | ((c2 & 255) << 8) | ((c3 & 255) << 16) | ((c4 & 255) << 24);
}

}  // namespace mannequin
