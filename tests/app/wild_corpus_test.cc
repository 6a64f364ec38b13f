// The wild corpus (tests/app/wild_corpus.h) through `mannequin segment --mesh X --out D` alone:
// a representative sample per source body in CI (a few seconds), the whole corpus by hand
// (`app_tests --gtest_also_run_disabled_tests --gtest_filter='WildCorpus*CrossProduct'`, a
// Markdown table on stdout and in $TMPDIR), and the generator's own shapes.
#include "tests/app/wild_corpus.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "io/mesh/load_mesh.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::CliResult;
using ::mannequin::testing::RunCli;
using ::mannequin::testing::RunWildVariant;
using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;
using ::mannequin::testing::WildCrossProduct;
using ::mannequin::testing::WildFormat;
using ::mannequin::testing::WildFrame;
using ::mannequin::testing::WildOutcome;
using ::mannequin::testing::WildPose;
using ::mannequin::testing::WildSample;
using ::mannequin::testing::WildSource;
using ::mannequin::testing::WildSourceAvailable;
using ::mannequin::testing::WildTopology;
using ::mannequin::testing::WildVariant;
using ::mannequin::testing::WriteWildVariant;

// An STL holds floats: the same body as the OBJ's doubles, to well under a millimetre.
constexpr double kSameStatureM = 1e-3;

std::string Problems(const WildOutcome& o) {
  std::string s;
  for (const auto& p : o.problems) s += "\n  " + p;
  return s;
}

// Issue 25's "must reach" on the sample: each variant a usable mannequin (stature 1.4-2.1 m,
// feet +x, left +y, every joint edge one closed loop shared by its two segments) or refused
// in one line in under a second; the rigged glb in a T-pose also aligned to CMU 131_01 frame 0
// at RMS <= 5 mm.
TEST(WildCorpusCli, SampleBecomesUsableMannequinsOrIsRefused) {
  const std::string dir = TempDir("wild_corpus_sample");
  for (const WildVariant& v : WildSample()) {
    if (!WildSourceAvailable(v.source)) {
      MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath("bodies/smpl_man_tpose.obj"));
      continue;
    }
    const bool align = v.source == WildSource::kGlb && v.pose == WildPose::kTPose;
    const WildOutcome o = RunWildVariant(v, dir, align);
    EXPECT_TRUE(o.problems.empty()) << v.Name() << Problems(o);
    if (align) {
      EXPECT_TRUE(o.rms_m.has_value()) << v.Name();
    }
  }
}

// Units nobody states are the ones that make the body an adult first: an OBJ 68.9 units tall is
// an adult in inches, not a 0.69 m child in centimetres; a glb 175 units tall (glTF states
// metres) is one in centimetres, with a warning; a game character 5.1 units tall is no 0.51 m
// body in decimetres but refused, asking for its height.
TEST(WildCorpusCli, UnitsNobodyStatesAreTheOnesThatMakeAnAdult) {
  const std::string dir = TempDir("wild_corpus_units");
  const WildSource s = WildSource::kSynthetic;
  WildOutcome o =
      RunWildVariant({s, WildFrame{"in", "y", "z"}, {}, {}, WildFormat::kObj}, dir, false);
  EXPECT_TRUE(o.problems.empty()) << Problems(o);
  EXPECT_NEAR(o.stature, 1.75, 0.01);
  EXPECT_NE(o.err.find("units: in, from the mesh's height of 68.9 units along y (an adult is"),
            std::string::npos)
      << o.err;
  o = RunWildVariant({s, WildFrame{"cm", "z", "x"}, {}, {}, WildFormat::kGlb}, dir, false);
  EXPECT_TRUE(o.problems.empty()) << Problems(o);
  EXPECT_NEAR(o.stature, 1.75, 0.01);
  EXPECT_NE(o.err.find("warning: glTF 2.0"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("units: m ("), std::string::npos) << o.err;  // no note left saying m
  EXPECT_NE(o.err.find("states units m, which make the body 175 m tall; units cm instead"),
            std::string::npos)
      << o.err;
  o = RunWildVariant({s, WildFrame{"game", "y", "z"}, {}, {}, WildFormat::kObj}, dir, false);
  EXPECT_TRUE(o.problems.empty()) << Problems(o);  // refused in one line, in under a second
  EXPECT_NE(o.err.find("5.1 m tall in units m along up y"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--height H"), std::string::npos) << o.err;
}

// A scan of someone standing at an angle to the scanner: MakeHuman (A-pose) turned 20 deg about
// up is estimated turned to face front (its hands were "only 40.8 cm from the median plane"
// before), its landmarks turned back: a usable mannequin in the file's own frame.
TEST(WildCorpusCli, BodyTurnedToTheScannerIsEstimatedFacingFront) {
  if (!WildSourceAvailable(WildSource::kMakeHuman)) {
    MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath("makehuman/base.obj"));
    return;
  }
  const std::string dir = TempDir("wild_corpus_heading");
  const WildOutcome o = RunWildVariant(
      {WildSource::kMakeHuman, WildFrame{"m", "y", "z", false, 20.0}, {}, {}, WildFormat::kObj},
      dir, false);
  EXPECT_TRUE(o.problems.empty()) << Problems(o);
  EXPECT_NE(o.err.find("heading: the body stands 20.0 deg off the axes"), std::string::npos)
      << o.err;
}

// Turned 30 deg with +Z up in a glb (glTF says +Y), the A-pose body looked like its length along
// a horizontal axis as well ("more than one axis looks like the body's length"): the longest
// by a clear margin is its length, so up is read from the body and the format's +Y overruled.
TEST(WildCorpusCli, TurnedAPoseBodyIsTallerThanItsArmsSpan) {
  if (!WildSourceAvailable(WildSource::kMakeHuman)) {
    MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath("makehuman/base.obj"));
    return;
  }
  const std::string dir = TempDir("wild_corpus_turned_length");
  const WildOutcome o = RunWildVariant(
      {WildSource::kMakeHuman, WildFrame{"m", "z", "x", false, -30.0}, {}, {}, WildFormat::kGlb},
      dir, false);
  EXPECT_TRUE(o.problems.empty()) << Problems(o);
  EXPECT_NE(o.err.find("up z from the body's shape"), std::string::npos) << o.err;
}

// A vertex-clustered MakeHuman (1-2k faces, pinched into sides used by three to six polygons)
// cannot be cut into segments align accepts: refused in one line naming the segment, the open
// chain and the count of such sides (the notes that went before it are held back: the one line
// says why); `mannequin --verbose` prints the notes before it.
TEST(WildCorpusCli, NonManifoldSurfaceIsRefusedInOneLineWithItsCount) {
  if (!WildSourceAvailable(WildSource::kMakeHuman)) {
    MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath("makehuman/base.obj"));
    return;
  }
  const std::string dir = TempDir("wild_corpus_clustered");
  const WildVariant v{
      WildSource::kMakeHuman, WildFrame{}, WildTopology::kClustered, {}, WildFormat::kObj};
  const WildOutcome o = RunWildVariant(v, dir, false);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.stderr_lines, 1) << o.err;
  EXPECT_NE(o.err.find("an edge is not one closed loop"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("sides used by more than two polygons (first at nodes "), std::string::npos)
      << o.err;
  const CliResult verbose = RunCli(
      {"--verbose", "segment", "--mesh", dir + "/" + v.Name(), "--out", dir + "/verbose.out"});
  EXPECT_EQ(verbose.exit_code, 2);
  const std::size_t note = verbose.err.find("mannequin: note: ");
  const std::size_t refusal = verbose.err.find("mannequin: the cut is no mannequin");
  ASSERT_NE(note, std::string::npos) << verbose.err;
  EXPECT_LT(note, refusal) << verbose.err;
  EXPECT_NE(verbose.err.find("have none to peel"), std::string::npos) << verbose.err;
}

// A scanner's STL (binary and ASCII: one vertex per triangle corner, no units) and 3MF (+Z up,
// in mm) of the MakeHuman skin and of the synthetic mannequin, cut from `--mesh X --out D`
// alone, are held to the bars of the OBJ of the same body: a usable mannequin (stature 1.4-2.1
// m, feet +x, left +y, every joint edge one closed loop shared by its two segments) of the
// OBJ's stature.
TEST(WildCorpusCli, StlAnd3mfBodiesMeetTheBarsOfTheirObj) {
  const std::string dir = TempDir("wild_corpus_stl");
  for (WildSource source : {WildSource::kMakeHuman, WildSource::kSynthetic}) {
    if (!WildSourceAvailable(source)) {
      MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath("makehuman/base.obj"));
      continue;
    }
    const WildFrame scanner{"mm", "z", "x"};
    const WildOutcome obj = RunWildVariant({source, scanner, {}, {}, WildFormat::kObj}, dir, false);
    EXPECT_TRUE(obj.problems.empty()) << Problems(obj);
    for (WildFormat format : {WildFormat::kStl, WildFormat::kStlAscii, WildFormat::k3mf}) {
      const WildVariant v{source, scanner, {}, {}, format};
      const WildOutcome stl = RunWildVariant(v, dir, false);
      EXPECT_TRUE(stl.problems.empty()) << v.Name() << Problems(stl);
      EXPECT_TRUE(stl.loops_shared) << v.Name();
      EXPECT_NEAR(stl.stature, obj.stature, kSameStatureM) << v.Name();
      if (format != WildFormat::k3mf) {
        EXPECT_NE(stl.err.find("triangle corners welded into"), std::string::npos) << stl.err;
      }
      EXPECT_NE(stl.err.find("units: mm, from the mesh's height"), std::string::npos) << stl.err;
    }
  }
}

// The generator makes what it says: a decimated figure of 1-2k faces, a subdivision of 4x the
// faces, unwelded seams that add coincident nodes, pieces and a split skin as separate parts.
TEST(WildCorpus, VariantsHaveTheShapesTheyAreNamedFor) {
  const std::string dir = TempDir("wild_corpus_shapes");
  const WildSource s = WildSource::kSynthetic;
  auto read = [&](WildTopology t, WildFormat f = WildFormat::kObj) {
    return LoadMeshFile(WriteWildVariant({s, WildFrame{}, t, {}, f}, dir));
  };
  const Mesh base = read(WildTopology::kAsIs);
  const Mesh decimated = read(WildTopology::kDecimated);
  EXPECT_GE(decimated.polygons.size(), 1000u);
  EXPECT_LE(decimated.polygons.size(), 2000u);
  EXPECT_EQ(read(WildTopology::kSubdivided).polygons.size(), 4 * base.polygons.size());
  const Mesh seams = read(WildTopology::kUnweldedSeams);
  EXPECT_GT(seams.nodes.size(), base.nodes.size());
  EXPECT_EQ(seams.polygons.size(), base.polygons.size());
  EXPECT_GT(read(WildTopology::kWithPieces).polygons.size(), base.polygons.size());
  EXPECT_GT(read(WildTopology::kSplitSkin).nodes.size(), base.nodes.size());
}

// The whole corpus, by hand: a Markdown table of every variant's outcome.
TEST(WildCorpusCli, DISABLED_CrossProduct) {
  const std::string dir = TempDir("wild_corpus_all");
  const std::string table_path = dir + "/table.md";
  std::ofstream table(table_path);
  auto line = [&](const std::string& s) {
    table << s << "\n";
    std::cout << s << std::endl;
  };
  line(
      "| variant | expected | exit | s | stature m | feet +x | left +y | loops | rms mm | verdict "
      "|");
  line("|---|---|---|---|---|---|---|---|---|---|");
  int failures = 0, runs = 0;
  // WILD_CORPUS_ALIGN=1: align the metre variants as they are; WILD_CORPUS_ROUND_TRIP=1: the
  // landmarks -> segment --landmarks round trip on every variant; WILD_CORPUS_ONLY=text: only
  // the variants whose name contains it.
  const char* align_env = std::getenv("WILD_CORPUS_ALIGN");
  const bool round_trip = std::getenv("WILD_CORPUS_ROUND_TRIP") != nullptr;
  const char* only = std::getenv("WILD_CORPUS_ONLY");  // only the variants whose name has it
  for (const WildVariant& v : WildCrossProduct()) {
    if (!WildSourceAvailable(v.source)) continue;
    if (only != nullptr && v.Name().find(only) == std::string::npos) continue;
    const bool align = align_env != nullptr && v.topology == WildTopology::kAsIs &&
                       v.frame.units == "m" && !v.ExpectRefusal();
    const WildOutcome o = RunWildVariant(v, dir, align, round_trip);
    ++runs;
    char row[1200];
    std::snprintf(row, sizeof row, "| %s | %s | %d | %.2f | %.3f | %s | %s | %s | %s | %s |",
                  v.Name().c_str(), v.ExpectRefusal() ? "refuse" : "mannequin", o.exit_code,
                  o.seconds, o.stature, o.feet_forward ? "y" : "-", o.left_at_plus_y ? "y" : "-",
                  o.loops_shared ? "y" : "-",
                  o.rms_m ? std::to_string(*o.rms_m * 1000).substr(0, 4).c_str() : "",
                  o.problems.empty() ? "ok" : o.problems.front().substr(0, 300).c_str());
    line(row);
    failures += !o.problems.empty();
  }
  line("\n" + std::to_string(runs - failures) + " of " + std::to_string(runs) + " ok");
  std::cout << "table: " << table_path << std::endl;
}

}  // namespace
}  // namespace mannequin
