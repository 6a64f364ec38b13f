// The plugin behind io/render/video_plugin.h, the only code that links OpenCV's videoio.
// Loaded with dlopen by the first video write of a process.
#include <opencv2/videoio.hpp>

#include "io/render/video_plugin.h"

namespace {

class OpenCvVideoSink final : public mannequin::VideoSink {
 public:
  explicit OpenCvVideoSink(cv::VideoWriter writer) : writer_(std::move(writer)) {}
  void Write(const mannequin::Image& frame) override {
    // A cv::Mat header over the frame's pixels (no copy); VideoWriter only reads them.
    const cv::Mat pixels(frame.height(), frame.width(), CV_8UC3,
                         const_cast<std::uint8_t*>(frame.data()), frame.stride());
    if (writer_.isOpened()) writer_.write(pixels);
  }
  void Close() override { writer_.release(); }

 private:
  cv::VideoWriter writer_;
};

mannequin::VideoSink* Open(const std::string& path, int fourcc, double fps,
                           mannequin::ImageSize size) {
  cv::VideoWriter writer;
  writer.open(path, fourcc, fps, cv::Size(size.width, size.height), true);
  if (!writer.isOpened()) return nullptr;
  return new OpenCvVideoSink(std::move(writer));
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const mannequin::VideoPlugin*
mannequin_video_plugin() {
  static const mannequin::VideoPlugin plugin{mannequin::kVideoPluginVersion, &Open};
  return &plugin;
}
