#include "body/distance_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <thread>

#include "body/patches.h"
#include "body/synth_mannequin.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

// m, as the patch fit uses it (kPatchGridSpacingPerTolerance of its 5 mm default tolerance)
constexpr double kSpacing = 0.002;
constexpr double kMaxDistance = 0.01;  // m

// Points within kMaxDistance - 2 spacings of a closed ellipsoid's and of the fixture's capped
// torso's surface, outside the solid (where the patch walks ask): the grid's distance against
// the exact one, within kInterpolationError spacings wherever the point is more than a spacing
// off the surface, never more than half a spacing below it anywhere.
TEST(DistanceGrid, InterpolatesTheExactDistanceNearTheSurface) {
  const SyntheticMannequin body = GenerateSyntheticMannequin();
  const ClosedSkin capped = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
  const ClosedSkin closed = CloseSkin(EllipsoidMesh(Vector3d(0.05, 0.07, 0.1), 48));
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), along(0.0, 1.0);
  for (const ClosedSkin* solid : {&closed, &capped}) {
    const SurfaceIndex index(*solid);
    const DistanceGrid grid(index, solid->box, kSpacing, kMaxDistance);
    double worst = 0.0, worst_below = 0.0;
    int measured = 0;
    for (int i = 0; i < 300; ++i) {
      const auto& face = solid->skin[random() % solid->skin.size()];
      const Vector3d u(unit(random), unit(random), unit(random));
      const Vector3d p =
          face[random() % 3] + (kMaxDistance - 2.0 * kSpacing) * along(random) * u.normalized();
      if (index.Inside(p)) continue;
      const double exact = index.Distance(p), interpolated = grid.Distance(p);
      ASSERT_LT(interpolated, std::numeric_limits<double>::infinity()) << p.transpose();
      worst_below = std::max(worst_below, exact - interpolated);
      if (exact > kSpacing) worst = std::max(worst, std::abs(interpolated - exact));
      ++measured;
    }
    std::printf(
        "%s: %d points outside, worst |grid - exact| %.3f mm off the surface, %.3f mm "
        "below anywhere (spacing %.1f mm)\n",
        solid == &closed ? "closed ellipsoid" : "capped torso", measured, 1e3 * worst,
        1e3 * worst_below, 1e3 * kSpacing);
    EXPECT_GT(measured, 100);
    EXPECT_LE(worst, DistanceGrid::kInterpolationError * kSpacing);
    EXPECT_LE(worst_below, 0.5 * kSpacing);
  }
}

// Far from the surface or off the grid the distance is not within max_distance: +infinity.
TEST(DistanceGrid, FarPointsAreBeyondTheMaximum) {
  const ClosedSkin solid = CloseSkin(EllipsoidMesh(Vector3d(0.05, 0.05, 0.05), 24));
  const SurfaceIndex index(solid);
  const DistanceGrid grid(index, solid.box, kSpacing, kMaxDistance);
  const double infinity = std::numeric_limits<double>::infinity();
  EXPECT_EQ(grid.Distance(Vector3d::Zero()), infinity);          // 5 cm deep inside
  EXPECT_EQ(grid.Distance(Vector3d(0.07, 0.0, 0.0)), infinity);  // 2 cm out, on the grid
  EXPECT_EQ(grid.Distance(Vector3d(1.0, 0.0, 0.0)), infinity);   // off the grid
  EXPECT_EQ(grid.Distance(Vector3d(std::nan(""), 0.0, 0.0)), infinity);
  EXPECT_LT(grid.Distance(Vector3d(0.053, 0.0, 0.0)), 0.004);
}

// A grid's fixed cost: one pointer per block of 8^3 cells over the box grown by max_distance.
TEST(DistanceGrid, CountsItsBlocks) {
  const Eigen::AlignedBox3d unit(Vector3d::Zero(), Vector3d::Ones());
  EXPECT_EQ(DistanceGrid::BlockCount(unit, 0.01, 0.0), 13.0 * 13.0 * 13.0);    // 100 cells a side
  EXPECT_EQ(DistanceGrid::BlockCount(unit, 0.01, 0.025), 14.0 * 14.0 * 14.0);  // 105 cells
  EXPECT_GT(DistanceGrid::BlockCount(unit, 1e-5, 0.0), 1e12);  // counted, not allocated
}

// Blocks measured by several threads at once give the answers of one thread.
TEST(DistanceGrid, AnswersDoNotDependOnTheThreads) {
  const ClosedSkin solid = CloseSkin(EllipsoidMesh(Vector3d(0.04, 0.05, 0.06), 32));
  const SurfaceIndex index(solid);
  std::vector<Vector3d> points;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), out(0.0, kMaxDistance);
  for (int i = 0; i < 400; ++i) {  // within the band the walks ask (outside, near the surface)
    const auto& face = solid.skin[random() % solid.skin.size()];
    const Vector3d u(unit(random), unit(random), unit(random));
    points.push_back(face[0] + out(random) * u.normalized());
  }
  const DistanceGrid serial(index, solid.box, kSpacing, kMaxDistance);
  std::vector<double> expected;
  for (const Vector3d& p : points) expected.push_back(serial.Distance(p));
  const DistanceGrid shared(index, solid.box, kSpacing, kMaxDistance);
  std::vector<double> a(points.size()), b(points.size());
  std::thread other([&] {
    for (std::size_t i = 0; i < points.size(); ++i) a[i] = shared.Distance(points[i]);
  });
  for (std::size_t i = points.size(); i-- > 0;) b[i] = shared.Distance(points[i]);
  other.join();
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(a[i], expected[i]) << i;
    ASSERT_EQ(b[i], expected[i]) << i;
  }
}

}  // namespace
}  // namespace mannequin
