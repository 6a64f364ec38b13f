#include "io/report/align_report_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "io/report/align_report.h"

namespace mannequin {
namespace {

std::string ErrorOf(const std::string& json) {
  try {
    ParseAlignReport("r.json", json);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(AlignReportReader, ReadsBackWhatAlignWrites) {
  AlignmentResult r;
  for (int j = 0; j < kJointCount; ++j) r.final.joints[j].error = 0.001 * (j + 1);
  r.final.rms = 0.0035;
  r.final.max = 0.014;
  const AlignReportInput input{&r, AlignOptions{}, QualityGate{}, "mannequin/", "walk.dat", {}};
  const AlignReportSummary back = ParseAlignReport("align.json", AlignReportJson(input));
  ASSERT_EQ(back.joints.size(), static_cast<std::size_t>(kJointCount));
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(back.joints[j].name, kJoints[j].name);
    EXPECT_DOUBLE_EQ(back.joints[j].error, 0.001 * (j + 1));
  }
  EXPECT_DOUBLE_EQ(back.rms.value(), 0.0035);
  EXPECT_DOUBLE_EQ(back.max.value(), 0.014);
}

TEST(AlignReportReader, RmsAndMaxAreOptionalAndNullMeansNone) {
  const auto a = ParseAlignReport("r.json", R"({"joints": [{"name": "neck", "error": 0.004}]})");
  EXPECT_FALSE(a.rms.has_value());
  EXPECT_FALSE(a.max.has_value());
  // A residual align could not compute is written as null (NaN has no JSON spelling).
  AlignmentResult r;
  r.final.rms = std::numeric_limits<double>::quiet_NaN();
  const AlignReportInput input{&r, AlignOptions{}, QualityGate{}, "m/", "t.dat", {}};
  EXPECT_FALSE(ParseAlignReport("align.json", AlignReportJson(input)).rms.has_value());
}

TEST(AlignReportReader, MalformedReportsNameTheFileAndTheField) {
  EXPECT_NE(ErrorOf("{").find("r.json"), std::string::npos);
  EXPECT_NE(ErrorOf("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf("[]").find("joints"), std::string::npos);
  EXPECT_NE(ErrorOf("{}").find("joints"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": {}})").find("joints"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": []})").find("empty"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [3]})").find("joints[0].name"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"name": "neck"}]})").find("joints[0].error"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"error": 1}]})").find("joints[0].name"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"name": "a", "error": 0}, {"name": "b", "error": -1}]})")
                .find("joints[1].error"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"name": "a", "error": "1"}]})").find("metres"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"name": "a", "error": 1}], "rms": "small"})").find("rms"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"name": "a", "error": 1}], "max": [1]})").find("max"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"name": "a", "error": 1}], "units": "mm"})").find("units"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"joints": [{"name": "a", "error": 1}], "units": 1})").find("units"),
            std::string::npos);
}

TEST(AlignReportReader, AMissingFileIsAnErrorNamingIt) {
  try {
    ReadAlignReport("/nonexistent/align.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/align.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace mannequin
