#include "io/render/mannequin_render.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "io/legacy/data_file.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;
namespace fs = std::filesystem;

// A square of side 2 * half in the plane x = depth (facing the front camera), centred on (y, z).
Mesh FrontSquare(double depth, double y, double z, double half) {
  Mesh mesh;
  mesh.nodes = {Vector3d(depth, y - half, z - half), Vector3d(depth, y + half, z - half),
                Vector3d(depth, y + half, z + half), Vector3d(depth, y - half, z + half)};
  mesh.polygons = {Polygon::Quad(0, 1, 2, 3)};
  return mesh;
}

Bgr Pixel(const Image& image, const Eigen::Vector2d& p) {
  return image.at(static_cast<int>(std::floor(p.y())), static_cast<int>(std::floor(p.x())));
}

// A frame of one colour, as a video's frame source makes it.
Image Plain(ImageSize size, int i) {
  return Image(size.width, size.height, Bgr{static_cast<std::uint8_t>(10 * i), 100, 200});
}

TEST(RenderScene8, TargetsAreCrossesAtTheirProjections) {
  RenderScene scene;
  const Mesh square = FrontSquare(0, 0, 1, 0.3);
  scene.parts = {{"torso", &square, {0.3, 0.5, 0.8}}};
  scene.targets = {Vector3d(0, 0.1, 1.1)};
  RenderOptions options;
  options.width = 400;
  options.height = 300;
  const Image image = RenderScene8(scene, options);
  EXPECT_EQ(Pixel(image, ProjectToImage(scene, options, 0, scene.targets[0])), kTargetMarkerBgr);
}

TEST(RenderScene8, NearerPolygonsHideFartherOnesWhateverTheOrder) {
  const Mesh near_square = FrontSquare(0.5, 0, 1, 0.2);
  const Mesh far_square = FrontSquare(-0.5, 0, 1, 0.4);
  RenderOptions options;
  options.width = 300;
  options.height = 300;
  options.views = RenderViews::kFront;
  options.legend = false;
  options.ambient = 1.0;  // colours unshaded, so they are exact
  for (bool near_first : {true, false}) {
    RenderScene scene;
    const RenderPart near_part{"near", &near_square, {1, 0, 0}};
    const RenderPart far_part{"far", &far_square, {0, 0, 1}};
    scene.parts = near_first ? std::vector{near_part, far_part} : std::vector{far_part, near_part};
    const Image image = RenderScene8(scene, options);
    const auto centre = ProjectToImage(scene, options, 0, Vector3d(0, 0, 1));
    EXPECT_EQ(Pixel(image, centre), (Bgr{0, 0, 255})) << near_first;  // red, BGR
    const auto outer = ProjectToImage(scene, options, 0, Vector3d(0, 0.3, 1));
    EXPECT_EQ(Pixel(image, outer), (Bgr{255, 0, 0})) << near_first;  // blue
  }
}

TEST(RenderScene8, FacesTowardsTheLightAreBrighter) {
  // Two squares side by side: one facing the front (+x), one turned 80 degrees away.
  Mesh facing = FrontSquare(0, -0.5, 1, 0.2);
  Mesh turned = FrontSquare(0, 0.5, 1, 0.2);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.4, Vector3d::UnitZ()).toRotationMatrix();
  for (auto& p : turned.nodes) p = Vector3d(0, 0.5, 1) + r * (p - Vector3d(0, 0.5, 1));
  RenderScene scene;
  scene.parts = {{"a", &facing, {0.8, 0.8, 0.8}}, {"b", &turned, {0.8, 0.8, 0.8}}};
  RenderOptions options;
  options.views = RenderViews::kFront;
  options.light_direction = Vector3d(1, 0, 0);
  options.legend = false;
  const Image image = RenderScene8(scene, options);
  const int lit = Pixel(image, ProjectToImage(scene, options, 0, Vector3d(0, -0.5, 1))).g;
  const int dim = Pixel(image, ProjectToImage(scene, options, 0, Vector3d(0, 0.5, 1))).g;
  EXPECT_EQ(lit, 204);  // 0.8 * 255, fully lit
  EXPECT_LT(dim, lit - 80);
}

TEST(RenderScene8, BadOptionsAreErrors) {
  RenderScene scene;
  RenderOptions options;
  options.width = 10;
  EXPECT_THROW(RenderScene8(scene, options), Error);
  options = {};
  options.ambient = 2;
  EXPECT_THROW(RenderScene8(scene, options), Error);
  options = {};
  options.light_direction = Vector3d::Zero();
  EXPECT_THROW(RenderScene8(scene, options), Error);
}

TEST(WriteVideo, WritesAFileOrSaysThatNoCodecIsAvailable) {
  const std::string path = testing::TempDir("video") + "/walk.avi";
  const ImageSize size{160, 120};
  auto frame = [&](int i) { return Plain(size, i); };
  try {
    WriteVideo(path, 5, frame, size, 10);
    EXPECT_TRUE(fs::exists(path));
    EXPECT_GT(fs::file_size(path), 0u);
    // Read back through videoio itself: the plugin wrote a real video of 5 frames.
    cv::VideoCapture video(path);
    ASSERT_TRUE(video.isOpened());
    EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 5);
    cv::Mat first;
    ASSERT_TRUE(video.read(first));
    EXPECT_EQ(first.size(), cv::Size(size.width, size.height));
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no usable encoder"), std::string::npos) << e.what();
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_THROW(WriteVideo(testing::TempDir("video") + "/walk.gif", 5, frame, size, 10), Error);
  EXPECT_THROW(WriteVideo(path, 0, frame, size, 10), Error);
}

// Browsers play H.264 in MP4 and VP9 in WebM; Debian's OpenCV encodes both through FFmpeg
// (libx264, libvpx). Decoded back, the stream is that codec at the rate asked for.
TEST(WriteVideo, Mp4IsH264AndWebmIsVp9AtTheGivenRate) {
  const ImageSize size{160, 120};
  auto frame = [&](int i) { return Plain(size, i); };
  struct Case {
    const char* file;
    std::vector<std::string> fourccs;  // as FFmpeg reports the stream's codec
    const char* name;
  };
  for (const Case& c : {Case{"walk.mp4", {"avc1", "h264", "H264"}, "H.264"},
                        Case{"walk.webm", {"VP90", "vp09", "vp90"}, "VP9"}}) {
    const std::string path = testing::TempDir("browser_video") + "/" + c.file;
    EXPECT_EQ(VideoCodecName(path), c.name);
    WriteVideo(path, 12, frame, size, 120);
    cv::VideoCapture video(path);
    ASSERT_TRUE(video.isOpened()) << path;
    const int code = static_cast<int>(video.get(cv::CAP_PROP_FOURCC));
    const std::string fourcc{char(code & 0xff), char((code >> 8) & 0xff), char((code >> 16) & 0xff),
                             char((code >> 24) & 0xff)};
    // WebM (Matroska) stores no fourcc: FFmpeg reports 0 for its VP9 stream.
    const bool webm_without_tag = std::string(c.name) == "VP9" && code == 0;
    EXPECT_TRUE(webm_without_tag ||
                std::find(c.fourccs.begin(), c.fourccs.end(), fourcc) != c.fourccs.end())
        << c.file << ": " << fourcc;
    EXPECT_NEAR(video.get(cv::CAP_PROP_FPS), 120, 0.01) << c.file;
    cv::Mat first;
    ASSERT_TRUE(video.read(first));
    EXPECT_EQ(first.size(), cv::Size(size.width, size.height));
  }
  // H.264 and VP9 (4:2:0) need even sizes.
  const ImageSize odd{161, 120};
  auto odd_frame = [&](int) { return Plain(odd, 0); };
  EXPECT_THROW(WriteVideo(testing::TempDir("odd") + "/x.mp4", 2, odd_frame, odd, 10), Error);
}

TEST(ResidualChart, ParsesTheAlignmentReportAndRendersBars) {
  const ResidualChart chart =
      ParseResidualReport("r.json",
                          R"({"units": "m", "joints": [{"name": "neck", "error": 0.004},
          {"name": "right_knee", "error": 0.012}], "rms": 0.0089, "max": 0.012})");
  ASSERT_EQ(chart.bars.size(), 2u);
  EXPECT_EQ(chart.bars[1].name, "right_knee");
  EXPECT_DOUBLE_EQ(chart.bars[1].error, 0.012);
  EXPECT_DOUBLE_EQ(chart.rms, 0.0089);
  const Image image = RenderResidualChart(chart, 640, 300);
  EXPECT_EQ(image.width(), 640);
  EXPECT_EQ(image.height(), 300);
}

TEST(ResidualChart, MalformedReportsNameTheField) {
  auto message = [](const std::string& json) {
    try {
      ParseResidualReport("r.json", json);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{").find("r.json"), std::string::npos);
  EXPECT_NE(message("{}").find("joints"), std::string::npos);
  EXPECT_NE(message(R"({"joints": [{"name": "neck"}]})").find("joints[0].error"),
            std::string::npos);
  EXPECT_NE(message(R"({"joints": [{"error": 1}]})").find("joints[0].name"), std::string::npos);
  EXPECT_NE(message(R"({"joints": [{"name": "a", "error": -1}]})").find(">= 0"), std::string::npos);
  EXPECT_NE(message(R"({"joints": []})").find("empty"), std::string::npos);
  EXPECT_NE(message(R"({"joints": [{"name": "a", "error": 1}], "units": "mm"})").find("units"),
            std::string::npos);
}

}  // namespace
}  // namespace mannequin
