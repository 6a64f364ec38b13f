#include "io/render/mannequin_render.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "body/synth_mannequin.h"
#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/render/posed_scene.h"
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

cv::Vec3b Pixel(const cv::Mat& image, const Eigen::Vector2d& p) {
  return image.at<cv::Vec3b>(static_cast<int>(std::floor(p.y())),
                             static_cast<int>(std::floor(p.x())));
}

struct Fixture {
  AnimationParts parts;
  ControlPointSeries data;
};

// The synthetic mannequin turning 0.3 rad a step about the vertical and walking
// `metres_per_step` forward (+x).
Fixture MakeFixture(int steps, double metres_per_step = 0.0) {
  Fixture f;
  SynthOptions synth;
  synth.loop_nodes = 16;
  const SyntheticMannequin m = GenerateSyntheticMannequin(synth);
  const std::string dir = testing::TempDir("render_mannequin");
  WriteMannequinDirectory(dir, m.segments);
  f.parts = LoadAnimationParts(dir);
  f.data.point_count = kControlPointCount;
  const auto& neutral = m.joints.neutral_control_points;
  for (int s = 0; s < steps; ++s) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3 * s, Vector3d::UnitZ()).toRotationMatrix();
    std::vector<Vector3d> points;
    for (const auto& p : neutral) points.push_back(r * p + Vector3d(metres_per_step * s, 0, 0));
    f.data.AppendStep(points);
  }
  return f;
}

// Whether a body pixel (neither background nor a marker) lies within `radius` px of `p`.
bool BodyNear(const cv::Mat& image, const Eigen::Vector2d& p, int radius) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = static_cast<int>(std::floor(p.x())) + dx;
      const int y = static_cast<int>(std::floor(p.y())) + dy;
      if (x < 0 || y < 0 || x >= image.cols || y >= image.rows) continue;
      const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
      if (c != kBackgroundBgr && c != kJointMarkerBgr && c != kJointRimBgr && c != kTargetMarkerBgr)
        return true;
    }
  }
  return false;
}

TEST(RenderScene8, HasTheRequestedSizeAndMarkersAtProjectedJointCentres) {
  const Fixture f = MakeFixture(3);
  const PosedSceneMaker maker(f.parts, &f.data);
  const auto posed = maker.Scene(1);
  RenderOptions options;
  options.width = 900;
  options.height = 500;
  const cv::Mat image = RenderScene8(posed->scene, options);
  EXPECT_EQ(image.cols, 900);
  EXPECT_EQ(image.rows, 500);
  EXPECT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(posed->scene.joint_centres.size(), static_cast<std::size_t>(kJointCount));
  for (int view = 0; view < 2; ++view) {
    for (const Vector3d& joint : posed->scene.joint_centres) {
      const Eigen::Vector2d p = ProjectToImage(posed->scene, options, view, joint);
      EXPECT_EQ(Pixel(image, p), kJointMarkerBgr) << "view " << view << " at " << p.transpose();
    }
  }
  EXPECT_EQ(posed->scene.caption, "frame 1");
}

TEST(RenderScene8, TargetsAreCrossesAtTheirProjections) {
  RenderScene scene;
  const Mesh square = FrontSquare(0, 0, 1, 0.3);
  scene.parts = {{"torso", &square, {0.3, 0.5, 0.8}}};
  scene.targets = {Vector3d(0, 0.1, 1.1)};
  RenderOptions options;
  options.width = 400;
  options.height = 300;
  const cv::Mat image = RenderScene8(scene, options);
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
    const cv::Mat image = RenderScene8(scene, options);
    const auto centre = ProjectToImage(scene, options, 0, Vector3d(0, 0, 1));
    EXPECT_EQ(Pixel(image, centre), cv::Vec3b(0, 0, 255)) << near_first;  // red, BGR
    const auto outer = ProjectToImage(scene, options, 0, Vector3d(0, 0.3, 1));
    EXPECT_EQ(Pixel(image, outer), cv::Vec3b(255, 0, 0)) << near_first;  // blue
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
  const cv::Mat image = RenderScene8(scene, options);
  const int lit = Pixel(image, ProjectToImage(scene, options, 0, Vector3d(0, -0.5, 1)))[1];
  const int dim = Pixel(image, ProjectToImage(scene, options, 0, Vector3d(0, 0.5, 1)))[1];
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

TEST(ContactSheet, HasTheRequestedSizeAndABodyInEveryCell) {
  const Fixture f = MakeFixture(12);
  const PosedSceneMaker maker(f.parts, &f.data);
  std::vector<std::unique_ptr<PosedScene>> posed;
  std::vector<RenderScene> scenes;
  for (int k = 0; k < 12; k += 2) {
    posed.push_back(maker.Scene(k));
    scenes.push_back(posed.back()->scene);
  }
  RenderOptions options;
  options.width = 1200;
  options.height = 600;
  const cv::Mat sheet = RenderContactSheet(scenes, options);
  EXPECT_EQ(sheet.cols, 1200);
  EXPECT_EQ(sheet.rows, 600);
  const std::string path = testing::TempDir("sheet") + "/sheet.png";
  WritePng(path, sheet);
  const cv::Mat back = cv::imread(path);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cols, 1200);
  EXPECT_EQ(back.rows, 600);
  EXPECT_EQ(cv::norm(back, sheet, cv::NORM_INF), 0);  // PNG is lossless
}

TEST(PosedScene, OneLaterFrameIsPosedFromTheRestFrameWithItsJointCentresOnTheBody) {
  // The mannequin stands in frame 0's posture; frame 5 alone (as `render --frame 5` draws it)
  // has walked 2.5 m and turned 1.5 rad: the meshes must follow, so every joint dot lies on
  // the body in both views (drawn from the rest posture, they were metres away from it).
  constexpr int kFrame = 5;
  constexpr double kMetresPerStep = 0.5;
  const Fixture f = MakeFixture(kFrame + 1, kMetresPerStep);
  AnimationOptions one_frame;
  one_frame.frames = FrameRange::Single(kFrame);
  one_frame.rest_step = 0;
  const PosedSceneMaker maker(f.parts, &f.data, one_frame);
  ASSERT_EQ(maker.StepCount(), 1);
  const auto posed = maker.Scene(0);
  EXPECT_EQ(posed->scene.caption, "frame 5");
  // The posed nodes are the rest nodes moved by frame 5's rigid motion (all groups share it).
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3 * kFrame, Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d t(kMetresPerStep * kFrame, 0, 0);
  constexpr double kRigid = 1e-9;  // metres
  for (std::size_t p = 0; p < posed->meshes.size(); ++p) {
    const auto& rest = f.parts.nodes[p];
    for (std::size_t i = 0; i < rest.size(); ++i)
      ASSERT_NEAR((posed->meshes[p].nodes[i] - (r * rest[i] + t)).norm(), 0, kRigid) << p;
  }
  RenderOptions options;
  options.width = 900;
  options.height = 500;
  const cv::Mat image = RenderScene8(posed->scene, options);
  const int kOnTheBody = options.marker_radius + 3;  // pixels from the dot's centre
  for (int view = 0; view < 2; ++view) {
    for (const Vector3d& joint : posed->scene.joint_centres) {
      const Eigen::Vector2d p = ProjectToImage(posed->scene, options, view, joint);
      EXPECT_TRUE(BodyNear(image, p, kOnTheBody)) << "view " << view << " at " << p.transpose();
    }
  }
}

TEST(PosedScene, WithoutDataShowsTheMannequinAndItsEdgeCentroids) {
  const Fixture f = MakeFixture(1);
  const PosedSceneMaker maker(f.parts, nullptr);
  EXPECT_EQ(maker.StepCount(), 1);
  const auto posed = maker.Scene(0);
  EXPECT_EQ(posed->scene.joint_centres.size(), static_cast<std::size_t>(kJointCount));
  EXPECT_EQ(posed->scene.caption, "mannequin");
}

TEST(WriteVideo, WritesAFileOrSaysThatNoCodecIsAvailable) {
  const std::string path = testing::TempDir("video") + "/walk.avi";
  const cv::Size size(160, 120);
  auto frame = [&](int i) { return cv::Mat(size, CV_8UC3, cv::Scalar(10 * i, 100, 200)); };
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
    EXPECT_EQ(first.size(), size);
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
  const cv::Size size(160, 120);
  auto frame = [&](int i) { return cv::Mat(size, CV_8UC3, cv::Scalar(10 * i, 100, 200)); };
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
    EXPECT_EQ(first.size(), size);
  }
  // H.264 and VP9 (4:2:0) need even sizes.
  const cv::Size odd(161, 120);
  auto odd_frame = [&](int) { return cv::Mat(odd, CV_8UC3, cv::Scalar(0, 0, 0)); };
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
  const cv::Mat image = RenderResidualChart(chart, 640, 300);
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 300);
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
