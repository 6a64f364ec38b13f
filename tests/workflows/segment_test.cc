// The segment workflow on the synthetic mannequin welded into one OBJ: the 15 files and the
// report written, the reading's notes sent to the log before the cut, the outputs declared;
// a request that says twice how big the body is refused before anything is written.
#include "workflows/segment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "body/synth_mannequin.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/obj.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectErrorContaining;
using ::mannequin::testing::FixturePath;
using ::mannequin::testing::TempDir;

SegmentRequest SyntheticRequest(const std::string& dir) {
  const std::string obj = dir + "/body.obj";
  WriteObjFile(obj, WeldSegments(GenerateSyntheticMannequin().segments));
  SegmentRequest request;
  request.mesh = obj;
  request.landmarks = FixturePath("landmarks/synthetic_true_centres.yaml");
  request.out = dir + "/out";
  request.report = dir + "/report.json";
  return request;
}

TEST(SegmentWorkflow, WritesTheFifteenFilesAndLogsTheReadingFirst) {
  const std::string dir = TempDir("segment_workflow");
  const SegmentRequest request = SyntheticRequest(dir);
  std::vector<std::string> notes;
  WorkflowLog log;
  log.on_note = [&](const std::string& n) { notes.push_back(n); };
  const SegmentResult result = RunSegment(request, log);
  EXPECT_TRUE(result.open_edges.empty());
  EXPECT_EQ(result.inputs.units, "m");
  EXPECT_EQ(notes, result.inputs.notes);
  for (int s = 0; s < kSegmentCount; ++s) {
    EXPECT_TRUE(std::filesystem::exists(MannequinSegmentPath(request.out, s))) << s;
  }
  EXPECT_TRUE(std::filesystem::exists(request.report));
  const std::vector<WorkflowOutput> outputs = SegmentOutputs(request);
  ASSERT_EQ(outputs.size(), 2u);  // no picture asked for
  EXPECT_EQ(outputs[0].path, request.out);
  EXPECT_EQ(outputs[1].path, request.report);
}

TEST(SegmentWorkflow, HeightAndScaleTogetherAreRefusedBeforeAnythingIsWritten) {
  const std::string dir = TempDir("segment_workflow_refused");
  SegmentRequest request = SyntheticRequest(dir);
  request.height = 1.8;
  request.scale = 2.0;
  ExpectErrorContaining([&] { RunSegment(request); }, "give one");
  EXPECT_FALSE(std::filesystem::exists(request.out));
  EXPECT_FALSE(std::filesystem::exists(request.report));
}

}  // namespace
}  // namespace mannequin
