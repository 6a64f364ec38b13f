// One frame convention everywhere (SPEC 7.1): the same `--frames 2:5` through every command
// that takes frames uses frames 2, 3 and 4 (from 0, end exclusive), and says so; `--frame K`
// is frame K; the retired flags exit 2 naming their replacement.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>

#include "io/legacy/data_file.h"
#include "io/model/dh_model_file.h"
#include "tests/app/turning_mannequin.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using testing::FixturePath;
using ::testing::HasSubstr;
using testing::RunCli;
using testing::SharedDataPath;

// Eight frames of a history whose frame s moves the body s mm frontally (global_tz).
std::string WriteHistory(const std::string& dir) {
  const int dofs = ReadDhModelFile(FixturePath("dh/full_body.yaml")).DofCount();
  std::string text = "# rate: 100 Hz\n";
  for (int s = 0; s < 8; ++s) {
    text += std::to_string(s / 1000.0);
    for (int i = 1; i < dofs; ++i) text += " 0";
    text += "\n";
  }
  const std::string path = dir + "/eight.angles";
  std::ofstream(path) << text;
  return path;
}

// "frames 2..4" or "frames 2, 3, 4" in a console line -> {2, 3, 4}.
std::vector<int> FramesSaid(const std::string& out) {
  std::smatch m;
  if (std::regex_search(out, m, std::regex(R"(frames (\d+)\.\.(\d+))"))) {
    std::vector<int> frames;
    for (int f = std::stoi(m[1]); f <= std::stoi(m[2]); ++f) frames.push_back(f);
    return frames;
  }
  if (std::regex_search(out, m, std::regex(R"(frames (\d+(, \d+)*))"))) {
    std::vector<int> frames;
    std::stringstream list(m[1].str());
    for (std::string item; std::getline(list, item, ',');) frames.push_back(std::stoi(item));
    return frames;
  }
  return {};
}

struct Row {
  std::string command;
  std::vector<std::string> args;  // without --frames 2:5
  bool needs_shared_data = false;
  // Frames the run used, from its output and files.
  std::function<std::vector<int>(const testing::CliResult&)> frames_used;
};

TEST(FrameConvention, TheSameRangeUsesFramesTwoThreeFourInEveryCommand) {
  const testing::TurningMannequin in = testing::WriteTurningMannequin("frames_table", 7, 0.1);
  const std::string dir = in.root;
  const std::string angles = WriteHistory(dir);
  const std::string model = FixturePath("dh/full_body.yaml");
  const std::string trc = SharedDataPath("opensim/subject01_walk1.trc");
  const std::vector<Row> rows = {
      {"fk",
       {"fk", "--model", model, "--angles", angles, "--json"},
       false,
       [](const testing::CliResult& r) {
         std::vector<int> frames;
         const nlohmann::json json = nlohmann::json::parse(r.out);
         for (const auto& step : json["steps"]) frames.push_back(step["frame"]);
         return frames;
       }},
      {"control-points --from dh",
       {"control-points", "--from", "dh", "--model", model, "--angles", angles, "--out",
        dir + "/dh.dat"},
       false,
       [&](const testing::CliResult& r) {
         EXPECT_EQ(ReadDataFile(dir + "/dh.dat").StepCount(), 3);
         return FramesSaid(r.out);
       }},
      {"control-points --from mocap",
       {"control-points", "--from", "mocap", "--mocap", trc, "--map", "opensim", "--out",
        dir + "/trc.dat"},
       true,
       [&](const testing::CliResult& r) {
         EXPECT_EQ(ReadDataFile(dir + "/trc.dat").StepCount(), 3);
         return FramesSaid(r.out);
       }},
      {"animate",
       {"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", dir + "/obj",
        "--format", "obj"},
       false,
       [&](const testing::CliResult& r) {
         std::vector<int> files;
         for (int f = 0; f < 7; ++f) {
           char name[32];
           std::snprintf(name, sizeof name, "/obj/frame_%04d.obj", f);
           if (fs::exists(dir + name)) files.push_back(f);
         }
         EXPECT_EQ(files, FramesSaid(r.out));
         return files;
       }},
      {"render",
       {"render", "--mannequin", in.mannequin, "--data", in.data, "--sheet", "3", "--out",
        dir + "/sheet.png", "--width", "320", "--height", "180"},
       false,
       [](const testing::CliResult& r) { return FramesSaid(r.out); }},
      {"inspect",
       {"inspect", trc, "--json"},
       true,
       [](const testing::CliResult& r) {
         std::vector<int> frames;
         const nlohmann::json json = nlohmann::json::parse(r.out);
         for (const auto& p : json["positions"]) frames.push_back(p["index"]);
         return frames;
       }},
  };
  for (const Row& row : rows) {
    if (row.needs_shared_data && !fs::exists(trc)) {
      if (testing::SharedDataRequired()) ADD_FAILURE() << "shared data missing: " << trc;
      continue;
    }
    std::vector<std::string> args = row.args;
    args.insert(args.end(), {"--frames", "2:5"});
    const testing::CliResult r = RunCli(args);
    ASSERT_EQ(r.exit_code, 0) << row.command << ": " << r.err;
    EXPECT_THAT(row.frames_used(r), ElementsAre(2, 3, 4)) << row.command << ":\n" << r.out;
  }
}

TEST(FrameConvention, OneFrameIsThatFramesOwnIndex) {
  const testing::TurningMannequin in = testing::WriteTurningMannequin("frame_single", 7, 0.1);
  auto r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                   in.root + "/obj", "--format", "obj", "--frame", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(in.root + "/obj/frame_0005.obj"));
  EXPECT_EQ(std::distance(fs::directory_iterator(in.root + "/obj"), fs::directory_iterator{}), 1);
  r = RunCli({"render", "--mannequin", in.mannequin, "--data", in.data, "--frame", "5", "--out",
              in.root + "/five.png", "--width", "320", "--height", "180"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("(frame 5)"));
  // --frames and --frame exclude each other.
  r = RunCli({"render", "--mannequin", in.mannequin, "--data", in.data, "--frame", "5", "--frames",
              "1:3", "--out", in.root + "/x.png"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(FrameConvention, RetiredFlagsExit2NamingTheNewFlag) {
  const testing::TurningMannequin in = testing::WriteTurningMannequin("frame_retired", 3, 0.1);
  const std::string angles = WriteHistory(in.root);
  const std::string model = FixturePath("dh/full_body.yaml");
  struct Case {
    std::vector<std::string> args;
    std::string replacement;
  };
  const std::vector<Case> cases = {
      {{"fk", "--model", model, "--angles", angles, "--json", "--steps", "1:3"}, "--frames A:B"},
      {{"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", in.root + "/a",
        "--first", "1"},
       "--frames A:B"},
      {{"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", in.root + "/a",
        "--last", "1"},
       "--frames A:B"},
      {{"render", "--mannequin", in.mannequin, "--data", in.data, "--out", in.root + "/r.png",
        "--step", "1"},
       "--frame K"},
  };
  for (const Case& c : cases) {
    const testing::CliResult r = RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[0];
    EXPECT_THAT(r.err, HasSubstr("replaced by " + c.replacement)) << c.args[0];
  }
}

}  // namespace
}  // namespace mannequin
