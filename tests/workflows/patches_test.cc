// The patches workflow refuses a frame option without the motion it selects from, before it
// writes anything, and declares the folder and the report it writes.
#include "workflows/patches.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectErrorContaining;
using ::mannequin::testing::FixturePath;
using ::mannequin::testing::TempDir;

TEST(PatchesWorkflow, FrameOptionsWithoutDataAreRefusedBeforeAnythingIsWritten) {
  const std::string dir = TempDir("patches_workflow");
  PatchesRequest request;
  request.mannequin = FixturePath("mannequin");
  request.out = dir + "/patches";
  request.report = dir + "/patches.json";
  PatchesRequest frames = request, stride = request, rest = request;
  frames.frames = FrameRange::Single(3);
  stride.stride = 2;
  rest.rest_frame = 0;
  for (const PatchesRequest& r : {frames, stride, rest}) {
    ExpectErrorContaining([&] { RunPatches(r); }, "needs --data");
  }
  EXPECT_FALSE(std::filesystem::exists(request.out));
  EXPECT_FALSE(std::filesystem::exists(request.report));
}

TEST(PatchesWorkflow, DeclaresTheFolderAndTheReportAskedFor) {
  PatchesRequest request;
  request.out = "p";
  EXPECT_EQ(PatchesOutputs(request).size(), 1u);
  request.report = "p.json";
  ASSERT_EQ(PatchesOutputs(request).size(), 2u);
  EXPECT_EQ(PatchesOutputs(request)[1].path, "p.json");
}

}  // namespace
}  // namespace mannequin
