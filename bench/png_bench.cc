// PNG encoding of a contact-sheet-like picture (1600 x 1000, flat background, antialiased
// shapes and text): io/render's zlib encoder against OpenCV's imencode (libpng), the encoder it
// replaced. Counter: bytes written.
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/baselines.h"
#include "io/render/png_encoder.h"

namespace mannequin {
namespace {

const cv::Mat& Sheet() {
  static const cv::Mat sheet = [] {
    cv::Mat image(1000, 1600, CV_8UC3, cv::Scalar(250, 250, 250));
    for (int i = 0; i < 8; ++i) {
      const cv::Point centre(100 + 200 * i, 480);
      cv::ellipse(image, centre, cv::Size(45, 260), 8.0 * i, 0, 360,
                  cv::Scalar(180, 140 + 10 * i, 90), cv::FILLED, cv::LINE_AA);
      cv::circle(image, centre - cv::Point(0, 300), 40, cv::Scalar(90, 160, 200), cv::FILLED,
                 cv::LINE_AA);
      cv::putText(image, "step " + std::to_string(10 * i), cv::Point(60 + 200 * i, 960),
                  cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
    return image;
  }();
  return sheet;
}

void BM_EncodePng(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const cv::Mat& sheet = Sheet();
    const std::string png =
        EncodePng(PixelRows{sheet.data, sheet.cols, sheet.rows, sheet.channels(), sheet.step});
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
void BM_ImencodePngBaseline(benchmark::State& state) {
  std::vector<unsigned char> png;
  for (auto _ : state) {
    cv::imencode(".png", Sheet(), png);
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(png.size());
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImencodePngBaseline)->Unit(benchmark::kMillisecond);
MANNEQUIN_BASELINE({"PNG, 1600x1000 sheet: zlib encoder vs cv::imencode", "BM_EncodePng",
                    "BM_ImencodePngBaseline", bench::Clock::kCpu, 1.0, ""});

}  // namespace
}  // namespace mannequin
