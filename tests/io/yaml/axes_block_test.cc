// The one `axes:`/`units:` block parser and printer (io/yaml/axes_block.h): every spelling,
// the round trip, and malformed blocks that name file, line and key.
#include "io/yaml/axes_block.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <functional>
#include <string>

namespace mannequin {
namespace {

using ::testing::HasSubstr;

Eigen::Matrix3d Parse(const std::string& text) {
  const YamlReader r("a.yaml");
  return ParseAxesBlock(r, r.Load(text)["axes"]);
}

Error ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an Error for " << text;
  return Error("none");
}

// SPEC 5's DH axes (x lateral, y vertical, z frontal) as scan_from_file.
Eigen::Matrix3d DhAxes() {
  Eigen::Matrix3d m;
  m << 0, 0, 1,  // frontal = file z
      1, 0, 0,   // lateral = file x
      0, 1, 0;   // vertical = file y
  return m;
}

TEST(AxesBlock, ThreeSpellingsReadTheSameFrame) {
  EXPECT_EQ(Parse("axes: {x: lateral, y: vertical, z: frontal}\n"), DhAxes());
  EXPECT_EQ(Parse("axes: {frontal: z, lateral: x, up: y}\n"), DhAxes());
  EXPECT_EQ(Parse("axes: {front: z, up: y}\n"), DhAxes());
  EXPECT_EQ(Parse("axes:\n  z: frontal\n  x: lateral\n  y: vertical\n"), DhAxes());
  EXPECT_EQ(Parse("axes: {x: frontal, y: lateral, z: vertical}\n"), Eigen::Matrix3d::Identity());
}

TEST(AxesBlock, SignsCaseAndSpaces) {
  Eigen::Matrix3d m;  // frontal = file x, lateral = -z, vertical = y (shipped opensim map)
  m << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  EXPECT_EQ(Parse("axes: {frontal: x, lateral: -z, up: y}\n"), m);
  EXPECT_EQ(Parse("axes: {x: frontal, y: vertical, z: -lateral}\n"), m);
  EXPECT_EQ(Parse("axes: {x: +Frontal, y: ' vertical', z: '- lateral'}\n"), m);
  EXPECT_EQ(Parse("axes: {front: X, up: +y}\n"), m);
}

TEST(AxesBlock, PrinterWritesSpecDirectionAndRoundTrips) {
  EXPECT_EQ(AxesBlockText(DhAxes()), "{x: lateral, y: vertical, z: frontal}");
  const char* blocks[] = {"{x: -frontal, y: -lateral, z: vertical}",
                          "{x: lateral, y: -frontal, z: vertical}",
                          "{x: vertical, y: frontal, z: lateral}"};
  for (const char* block : blocks) {
    const Eigen::Matrix3d m = Parse(std::string("axes: ") + block + "\n");
    EXPECT_EQ(AxesBlockText(m), block);
    EXPECT_NEAR(m.determinant(), 1.0, 0.0);
  }
  Eigen::Matrix3d rotated = Eigen::Matrix3d::Identity();
  rotated(0, 1) = 0.5;
  EXPECT_THROW(AxesBlockText(rotated), Error);
  EXPECT_THROW(AxesBlockText(Eigen::Matrix3d::Zero()), Error);
}

TEST(AxesBlock, MalformedBlocksNameFileLineAndKey) {
  struct Case {
    const char* text;
    int line;
    const char* field;
    const char* problem;
  };
  const Case cases[] = {
      {"axes: {x: lateral, y: lateral, z: frontal}\n", 1, "axes.y", "used twice"},
      {"axes: {x: lateral, y: vertical, z: -frontal}\n", 1, "axes", "left-handed"},
      {"axes:\n  x: lateral\n  y: sideways\n  z: frontal\n", 3, "axes.y",
       "frontal, lateral or vertical"},
      {"axes: {x: lateral, y: vertical}\n", 1, "axes.z", "missing file axis 'z'"},
      {"axes: {frontal: x, lateral: x, up: z}\n", 1, "axes.lateral", "different file axes"},
      {"axes: {frontal: x, lateral: -y, up: z}\n", 1, "axes", "mirror"},
      {"axes: {frontal: x, lateral: y}\n", 1, "axes.up", "missing 'up'"},
      {"axes: {frontal: w, lateral: y, up: z}\n", 1, "axes.frontal", "x, y, z, -x"},
      {"axes: {front: x, up: -x}\n", 1, "axes", "different axes"},
      {"axes: {up: z}\n", 1, "axes", "expected {x: lateral"},
      {"axes: {front: x}\n", 1, "axes.up", "expected front and up"},
      {"axes: {x: lateral, frontal: z}\n", 1, "axes", "expected {x: lateral"},
      {"axes: {x: frontal, vertical: z}\n", 1, "axes.vertical", "not a key"},
      {"axes:\n  x: lateral\n  q: vertical\n", 3, "axes.q", "unknown key 'q'"},
      {"axes: {x: lateral, x: vertical, z: frontal}\n", 1, "axes", "duplicate key 'x'"},
      {"axes: [x, y, z]\n", 1, "axes", "map"},
      {"axes: {x: [lateral], y: vertical, z: frontal}\n", 1, "axes.x", "single value"},
      {"axes:\n", -1, "axes", "map"},  // yaml-cpp marks an empty value on the next line
  };
  for (const Case& c : cases) {
    const Error e = ErrorOf(c.text);
    EXPECT_EQ(e.where().file, "a.yaml") << c.text;
    if (c.line > 0) {
      EXPECT_EQ(e.where().line, c.line) << c.text << e.what();
    }
    EXPECT_THAT(e.where().field, HasSubstr(c.field)) << c.text << e.what();
    EXPECT_THAT(e.problem(), HasSubstr(c.problem)) << c.text << e.what();
  }
}

TEST(UnitsName, EveryTableUnitAnyCaseAndRefusals) {
  const YamlReader r("u.yaml");
  EXPECT_EQ(ParseUnitsName(r, r.Load("units: MM\n")["units"]), 0.001);
  EXPECT_EQ(ParseUnitsName(r, r.Load("units: in\n")["units"]), 0.0254);
  try {
    ParseUnitsName(r, r.Load("a: 1\nunits: yd\n")["units"]);
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().field, "units");
    EXPECT_THAT(e.problem(), HasSubstr("m, dm, cm, mm, in, ft"));
  }
  EXPECT_THROW(ParseUnitsName(r, r.Load("units: [mm]\n")["units"]), Error);
}

}  // namespace
}  // namespace mannequin
