// `mannequin torques` end to end on the fixture mannequin and skeleton, and `animate
// --velocities` (docs/contact.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "body/body_model.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/point_cache.h"
#include "io/model/dh_model_file.h"
#include "io/text_reader.h"
#include "tests/app/turning_mannequin.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

struct TorqueInputs {
  std::string root, angles, forces;
};

// The fixture skeleton raising its right arm (r_shoulder_3 at 1 rad/s, 100 Hz) from the neutral
// posture the fixture mannequin is in, and 10 N down on a right-hand node at every frame.
TorqueInputs WriteTorqueInputs(const std::string& tag, const std::string& forces_text = "") {
  TorqueInputs in;
  in.root = testing::TempDir(tag);
  const DhModel model = ReadDhModelFile(testing::FixturePath("dh/full_body.yaml"));
  const int raise = model.DofIndex("r_shoulder_3");
  in.angles = in.root + "/raise.angles";
  std::ofstream angles(in.angles);
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < model.DofCount(); ++i) angles << (i == raise ? 0.01 * k : 0.0) << ' ';
    angles << '\n';
  }
  in.forces = in.root + "/cloth.forces";
  std::ofstream forces(in.forces);
  if (forces_text.empty()) {
    forces << "# frame segment node fx fy fz\n";
    for (int k = 0; k < 5; ++k) forces << k << " right_hand 7 0 0 -10\n";
  } else {
    forces << forces_text;
  }
  return in;
}

TEST(TorquesCommand, WritesTorquesPowerAndWorkAsJsonAndMarkdown) {
  const TorqueInputs in = WriteTorqueInputs("cli_torques");
  const auto r = RunCli({"torques", "--model", testing::FixturePath("dh/full_body.yaml"),
                         "--angles", in.angles, "--mannequin", testing::FixturePath("mannequin"),
                         "--forces", in.forces, "--out", in.root + "/t.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(ReadTextFile(in.root + "/t.json"));
  EXPECT_EQ(json["units"]["revolute"], "N m");
  EXPECT_EQ(json["units"]["prismatic"], "N");
  ASSERT_EQ(json["frames"].size(), 5u);
  EXPECT_EQ(json["frames"][2]["frame"], 2);
  // The hand hangs out to the right: the frontal shoulder axis carries 10 N x ~0.6 m.
  const double tau = json["frames"][0]["tau"]["r_shoulder_3"].get<double>();
  EXPECT_GT(tau, 4.0);
  EXPECT_LT(tau, 8.0);
  EXPECT_EQ(json["frames"][0]["tau"]["l_shoulder_3"].get<double>(), 0.0);
  // The arm turns at 1 rad/s: work = tau x 0.04 rad (to the tau's change over 2 degrees).
  EXPECT_NEAR(json["work"]["r_shoulder_3"].get<double>(), tau * 0.04, 0.01 * tau * 0.04);
  EXPECT_TRUE(json["joints"].is_array());
  EXPECT_TRUE(json["frames"][0]["groups"].contains("right_lower_arm"));
  const std::string markdown = ReadTextFile(in.root + "/t.md");
  EXPECT_NE(markdown.find("| r_shoulder |"), std::string::npos) << markdown;
  EXPECT_NE(r.out.find("5 frames"), std::string::npos) << r.out;
  // render --torques: a chart of it; a file that is not a torques report is exit 2.
  const auto chart = RunCli({"render", "--torques", in.root + "/t.json", "--out",
                             in.root + "/t.png", "--width", "640", "--height", "360"});
  ASSERT_EQ(chart.exit_code, 0) << chart.err;
  EXPECT_GT(fs::file_size(in.root + "/t.png"), 1000u);
  const auto bad = RunCli({"render", "--torques", in.forces, "--out", in.root + "/bad.png"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_FALSE(fs::exists(in.root + "/bad.png"));
}

TEST(TorquesCommand, MocapDataGivesGroupWrenchesInGroupAxes) {
  const TorqueInputs in = WriteTorqueInputs("cli_torques_mocap", "0 right_hand 7 0 0 -10\n");
  const auto r = RunCli({"torques", "--data", testing::FixturePath("mannequin/control_points.dat"),
                         "--mannequin", testing::FixturePath("mannequin"), "--forces", in.forces,
                         "--out", in.root + "/w.json", "--report", in.root + "/w.md"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(ReadTextFile(in.root + "/w.json"));
  EXPECT_EQ(json["source"], "mocap");
  const auto& force = json["frames"][0]["groups"]["right_lower_arm"]["force"];
  EXPECT_NEAR(std::hypot(force[0].get<double>(), force[1].get<double>(), force[2].get<double>()),
              10.0, 1e-9);
  EXPECT_EQ(json["frames"][0]["groups"]["left_lower_arm"]["force"][2].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(in.root + "/w.md"));
}

TEST(TorquesCommand, BadForcesExitTwoNamingFileAndLine) {
  for (const char* text : {"0 right_hand 7 0 0 -10\n0 nose 1 0 0 0\n",
                           "0 right_hand 7 0 0 -10\n9 right_hand 7 0 0 -10\n",
                           "0 right_hand 7 0 0 -10\n0 torso 7 0 nan 0\n",
                           "0 right_hand 7 0 0 -10\n0 torso 99999 0 0 0\n"}) {
    SCOPED_TRACE(text);
    const TorqueInputs in = WriteTorqueInputs("cli_torques_bad", text);
    const auto r = RunCli({"torques", "--model", testing::FixturePath("dh/full_body.yaml"),
                           "--angles", in.angles, "--mannequin", testing::FixturePath("mannequin"),
                           "--forces", in.forces, "--out", in.root + "/t.json"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("cloth.forces"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(":2"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(in.root + "/t.json"));
  }
}

// The loop closed end to end: the node velocities `animate --velocities` hands to a contact
// model, a viscous drag f = -c v on the right hand's nodes handed back, and `torques`' power
// sum_j tau_j dq_j/dt equals sum_n f_n . v_n (both O(h^2) approximations of the same rigid
// motion; the caches are float32, ~1e-7 relative).
TEST(TorquesCommand, PowerEqualsForcesTimesAnimatedVelocities) {
  const TorqueInputs in = WriteTorqueInputs("cli_torques_loop");
  const std::string model = testing::FixturePath("dh/full_body.yaml");
  const std::string mannequin = testing::FixturePath("mannequin");
  ASSERT_EQ(RunCli({"fk", "--model", model, "--angles", in.angles, "--out", in.root + "/raise.dat"})
                .exit_code,
            0);
  const auto animate =
      RunCli({"animate", "--mannequin", mannequin, "--data", in.root + "/raise.dat", "--out",
              in.root + "/anim", "--format", "ply", "--velocities"});
  ASSERT_EQ(animate.exit_code, 0) << animate.err;
  const Pc2Cache velocities = ReadPc2File(in.root + "/anim/velocities.pc2");
  // The right hand's nodes in the cache: segments in SPEC 3 order, nodes in file order.
  const MannequinSegments segments = ReadMannequinDirectory(mannequin);
  const int hand = *SegmentIndex("right_hand");
  int first = 0;
  for (int s = 0; s < hand; ++s) first += static_cast<int>(segments[s].mesh.nodes.size());
  const double c = 2.0;  // N s/m
  std::ofstream forces(in.forces);
  std::vector<double> expected(velocities.frames.size(), 0.0);
  for (std::size_t k = 0; k < velocities.frames.size(); ++k) {
    for (int i = 0; i < static_cast<int>(segments[hand].mesh.nodes.size()); ++i) {
      const Eigen::Vector3d v = velocities.frames[k].col(first + i).cast<double>();
      forces << k << " right_hand " << segments[hand].mesh.NumberOf(i) << ' ' << -c * v.x() << ' '
             << -c * v.y() << ' ' << -c * v.z() << '\n';
      expected[k] -= c * v.squaredNorm();
    }
  }
  forces.close();
  const auto r = RunCli({"torques", "--model", model, "--angles", in.angles, "--mannequin",
                         mannequin, "--forces", in.forces, "--out", in.root + "/t.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(ReadTextFile(in.root + "/t.json"));
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_LT(expected[k], 0.0);
    EXPECT_NEAR(json["frames"][k]["total_power"].get<double>(), expected[k],
                1e-4 * std::abs(expected[k]))
        << "frame " << k;
  }
}

TEST(AnimateVelocities, PointCachesAndSidecarsBesideTheSequence) {
  const testing::TurningMannequin in = testing::WriteTurningMannequin("cli_velocities", 4, 0.1);
  const std::string out = in.root + "/out";
  const auto r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", out,
                         "--format", "obj", "--fps", "50", "--velocities", "--accelerations"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"positions.pc2", "velocities.pc2", "accelerations.pc2", "frame_0000.vel",
                        "frame_0003.vel", "frame_0000.obj"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const Pc2Cache positions = ReadPc2File(out + "/positions.pc2");
  const Pc2Cache velocities = ReadPc2File(out + "/velocities.pc2");
  ASSERT_EQ(positions.header.samples, 4);
  ASSERT_EQ(velocities.header.points, positions.header.points);
  // Turning about the vertical by 0.1 rad per step at 50 Hz: the central differences of the
  // control points are the rigid field w x P with |w| = sin(0.1) x 50 rad/s exactly (the chord
  // of the turn), so |v| = |w| |r_xy| for every node (r from the vertical axis through the
  // origin), to the caches' float precision.
  const auto& x = positions.frames[1];
  const auto& v = velocities.frames[1];
  for (int i = 0; i < x.cols(); i += 17) {
    const double radius = std::hypot(x(0, i), x(1, i));
    EXPECT_NEAR(v.col(i).cast<double>().norm(), 50 * std::sin(0.1) * radius, 1e-5) << i;
  }
  const std::string sidecar = ReadTextFile(out + "/frame_0001.vel");
  EXPECT_NE(sidecar.find("# part node vx vy vz ax ay az"), std::string::npos);
  EXPECT_NE(sidecar.find("\nhead 1 "), std::string::npos);
}

}  // namespace
}  // namespace mannequin
