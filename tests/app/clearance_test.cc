// `mannequin clearance` end to end (workflows/clearance.h): a garment lying on the fixture
// mannequin's right forearm as it raises the arm gives penalty forces whose power, resolved by
// `torques` through the DH model, equals sum f . v over the animated node velocities (the
// torques' own virtual-work check); malformed caches and meshes exit 2 and write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "body/body_model.h"
#include "io/contact/nodal_forces_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/point_cache.h"
#include "io/model/dh_model_file.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

struct Inputs {
  std::string root, model, angles, data, mannequin, garment, garment_mesh;
  int first_node = 0;  // of the forearm in the animated node order
  MannequinSegments segments;
};

// The fixture skeleton raising its right arm over 5 frames (as torques_test), its control
// points, the animated positions and velocities, and a garment whose vertices are the right
// forearm's nodes (distance 0: every vertex presses with k x the contact distance).
Inputs WriteInputs(const std::string& tag) {
  Inputs in;
  in.root = testing::TempDir(tag);
  in.model = testing::FixturePath("dh/full_body.yaml");
  in.mannequin = testing::FixturePath("mannequin");
  const DhModel model = ReadDhModelFile(in.model);
  const int raise = model.DofIndex("r_shoulder_3");
  in.angles = in.root + "/raise.angles";
  std::ofstream angles(in.angles);
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < model.DofCount(); ++i) angles << (i == raise ? 0.01 * k : 0.0) << ' ';
    angles << '\n';
  }
  angles.close();
  in.data = in.root + "/raise.dat";
  EXPECT_EQ(RunCli({"fk", "--model", in.model, "--angles", in.angles, "--out", in.data}).exit_code,
            0);
  const auto animate = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                               in.root + "/anim", "--format", "ply", "--velocities"});
  EXPECT_EQ(animate.exit_code, 0) << animate.err;
  in.segments = ReadMannequinDirectory(in.mannequin);
  const int forearm = *SegmentIndex("right_lower_arm");
  for (int s = 0; s < forearm; ++s) in.first_node += int(in.segments[s].mesh.nodes.size());
  const Mesh& mesh = in.segments[forearm].mesh;
  const Pc2Cache positions = ReadPc2File(in.root + "/anim/positions.pc2");
  in.garment = in.root + "/sleeve.pc2";
  Pc2Header header = positions.header;
  header.points = static_cast<int>(mesh.nodes.size());
  Pc2Writer writer(in.garment, header);
  for (const Eigen::Matrix3Xf& frame : positions.frames)
    writer.AppendFrame(frame.middleCols(in.first_node, header.points).cast<double>());
  writer.Finish();
  in.garment_mesh = in.root + "/sleeve.obj";
  std::ofstream obj(in.garment_mesh);
  for (const Eigen::Vector3d& p : mesh.nodes)
    obj << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const Polygon& polygon : mesh.polygons) {
    obj << 'f';
    for (int c = 0; c < polygon.size; ++c) obj << ' ' << polygon.nodes[c] + 1;
    obj << '\n';
  }
  return in;
}

TEST(ClearanceCli, PenaltyForcesPowerEqualsTorquesPower) {
  const Inputs in = WriteInputs("cli_clearance_power");
  const std::string report = in.root + "/c.json", forces = in.root + "/c.forces";
  const auto r = RunCli({"clearance", "--mannequin", in.mannequin, "--data", in.data, "--garment",
                         in.garment, "--garment-mesh", in.garment_mesh, "--out", report, "--forces",
                         forces, "--stiffness", "500"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(ReadTextFile(report));
  EXPECT_EQ(json["units"], "m");
  ASSERT_EQ(json["frames"].size(), 5u);
  const auto& forearm = json["frames"][3]["segments"]["right_lower_arm"];
  EXPECT_GT(forearm["vertices"].get<int>(), 0);
  EXPECT_NEAR(forearm["min"].get<double>(), 0.0, 1e-5);  // float32 cache
  EXPECT_NEAR(forearm["contact"].get<double>(), 1.0, 0.05);
  EXPECT_NE(ReadTextFile(forces).find("# k 500 N/m, d (contact distance) 0.005 m"),
            std::string::npos);

  const auto t = RunCli({"torques", "--model", in.model, "--angles", in.angles, "--mannequin",
                         in.mannequin, "--forces", forces, "--out", in.root + "/t.json"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto torques = nlohmann::json::parse(ReadTextFile(in.root + "/t.json"));
  const Pc2Cache velocities = ReadPc2File(in.root + "/anim/velocities.pc2");
  std::vector<BodySegment> segments(in.segments.begin(), in.segments.end());
  std::vector<int> first(kSegmentCount, 0);
  for (int s = 1; s < kSegmentCount; ++s)
    first[s] = first[s - 1] + static_cast<int>(segments[s - 1].mesh.nodes.size());
  std::vector<double> power(5, 0.0);
  for (const NodalForce& f : ReadNodalForcesFile(forces, segments, 5))
    power[f.frame] +=
        f.force.dot(velocities.frames[f.frame].col(first[f.segment] + f.node).cast<double>());
  for (int k = 1; k < 5; ++k) {  // frame 0: the arm at rest has some speed already
    EXPECT_NE(power[k], 0.0) << k;
    EXPECT_NEAR(torques["frames"][k]["total_power"].get<double>(), power[k],
                1e-4 * std::abs(power[k]) + 1e-9)
        << "frame " << k;
  }
}

TEST(ClearanceCli, MalformedCachesAndMeshesExitTwoAndWriteNothing) {
  const Inputs in = WriteInputs("cli_clearance_bad");
  const std::string good_cache = ReadTextFile(in.garment);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(in.root + "/" + name, std::ios::binary) << text;
    return in.root + "/" + name;
  };
  std::string wrong_points = good_cache;
  wrong_points[16] ^= 1;  // points per frame off by one
  std::string beyond = good_cache;
  const float late = 3.0f;  // 5 samples from data frame 3 reach beyond the 5 frames
  std::memcpy(beyond.data() + 20, &late, 4);
  struct Case {
    std::string cache, mesh, expected;
  };
  for (const Case& c : {
           Case{write("sig.pc2", "POINTCACHE3" + good_cache.substr(11)), in.garment_mesh,
                "sig.pc2"},
           Case{write("short.pc2", good_cache.substr(0, good_cache.size() - 4)), in.garment_mesh,
                "short.pc2"},
           Case{write("points.pc2", wrong_points), in.garment_mesh, "points.pc2"},
           Case{write("beyond.pc2", beyond), in.garment_mesh, "beyond.pc2"},
           Case{in.garment, write("bad.obj", "v 0 0 0\nv 1 0\nf 1 2 3\n"), "bad.obj"},
           Case{in.garment, write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
                "index.obj"},
       }) {
    SCOPED_TRACE(c.expected);
    const std::string out = in.root + "/bad.json";
    const auto r = RunCli({"clearance", "--mannequin", in.mannequin, "--data", in.data, "--garment",
                           c.cache, "--garment-mesh", c.mesh, "--out", out});
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
}  // namespace mannequin
