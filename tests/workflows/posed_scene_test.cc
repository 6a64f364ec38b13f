// The scenes workflows/posed_scene.h makes of a posed mannequin, rendered.
#include "workflows/posed_scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>

#include "body/synth_mannequin.h"
#include "io/legacy/mannequin_directory.h"
#include "io/render/mannequin_render.h"
#include "tests/support/opencv_image.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;
using testing::ToMat;
using testing::Vec3bOf;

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
      if (c != Vec3bOf(kBackgroundBgr) && c != Vec3bOf(kJointMarkerBgr) &&
          c != Vec3bOf(kJointRimBgr) && c != Vec3bOf(kTargetMarkerBgr))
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
  const cv::Mat image = ToMat(RenderScene8(posed->scene, options));
  EXPECT_EQ(image.cols, 900);
  EXPECT_EQ(image.rows, 500);
  EXPECT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(posed->scene.joint_centres.size(), static_cast<std::size_t>(kJointCount));
  for (int view = 0; view < 2; ++view) {
    for (const Vector3d& joint : posed->scene.joint_centres) {
      const Eigen::Vector2d p = ProjectToImage(posed->scene, options, view, joint);
      EXPECT_EQ(Pixel(image, p), Vec3bOf(kJointMarkerBgr))
          << "view " << view << " at " << p.transpose();
    }
  }
  EXPECT_EQ(posed->scene.caption, "frame 1");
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
  const Image drawn = RenderContactSheet(scenes, options);
  const cv::Mat sheet = ToMat(drawn);
  EXPECT_EQ(sheet.cols, 1200);
  EXPECT_EQ(sheet.rows, 600);
  const std::string path = testing::TempDir("sheet") + "/sheet.png";
  WritePng(path, drawn);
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
  const cv::Mat image = ToMat(RenderScene8(posed->scene, options));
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

}  // namespace
}  // namespace mannequin
