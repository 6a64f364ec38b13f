// Joint-angle history files (SPEC 4.4): columns checked against the model, `# dofs:` names,
// bad numbers named by line and column.
#include "io/model/joint_angle_history_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/model/dh_model_file.h"

namespace mannequin {
namespace {

using ::testing::HasSubstr;

DhModel ThreeDofs() {
  return ParseDhModel("m.yaml", R"(name: three
dofs:
  - {name: tz, type: prismatic, d: 0, a: 0, alpha: 0, theta: 0}
  - {name: hip, type: revolute, d: 0, a: 0.4, alpha: 0, theta: 0}
  - {name: knee, type: revolute, d: 0, a: 0.4, alpha: 0, theta: 0}
)");
}

Error HistoryError(const std::string& text) {
  const DhModel model = ThreeDofs();
  try {
    ParseJointAngleHistory("h.angles", text, &model);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an Error for:\n" << text;
  return Error("no error");
}

TEST(JointAngleHistoryFile, ReadsStepsCommentsAndHeader) {
  const DhModel model = ThreeDofs();
  const JointAngleHistory h = ParseJointAngleHistory("h.angles",
                                                     "# walking, 100 Hz\n"
                                                     "#  dofs: tz hip knee\n"
                                                     "\n"
                                                     "0 0.1 -0.2   # first step\n"
                                                     "\t0.01 +0.2 1e-3\r\n"
                                                     "# a comment between steps\n"
                                                     "0.02 0.3 0\n",
                                                     &model);
  EXPECT_EQ(h.dof_names, (std::vector<std::string>{"tz", "hip", "knee"}));
  ASSERT_EQ(h.StepCount(), 3);
  EXPECT_EQ(h.dof_count, 3);
  EXPECT_DOUBLE_EQ(h.Step(0)[2], -0.2);
  EXPECT_DOUBLE_EQ(h.Step(1)[1], 0.2);
  EXPECT_DOUBLE_EQ(h.Step(1)[2], 1e-3);
  EXPECT_DOUBLE_EQ(h.Step(2)[0], 0.02);
}

TEST(JointAngleHistoryFile, HeaderIsOptional) {
  const DhModel model = ThreeDofs();
  const JointAngleHistory h = ParseJointAngleHistory("h.angles", "0 0 0\n1 2 3\n", &model);
  EXPECT_TRUE(h.dof_names.empty());
  EXPECT_EQ(h.StepCount(), 2);
}

TEST(JointAngleHistoryFile, ColumnCountMustMatchTheModel) {
  Error e = HistoryError("0 0 0\n0 0\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().field, "time step 2");
  EXPECT_THAT(e.problem(), HasSubstr("expected 3 values"));
  EXPECT_THAT(e.problem(), HasSubstr("got 2"));
  e = HistoryError("# dofs: tz hip knee\n0 0 0 0\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_THAT(e.problem(), HasSubstr("model 'three'"));
}

TEST(JointAngleHistoryFile, HeaderNamesMustMatchTheModelInOrder) {
  Error e = HistoryError("# dofs: tz knee hip\n0 0 0\n");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().field, "# dofs column 2");
  EXPECT_THAT(e.problem(), HasSubstr("'knee'"));
  EXPECT_THAT(e.problem(), HasSubstr("'hip'"));
  e = HistoryError("# dofs: tz hip\n0 0 0\n");
  EXPECT_THAT(e.problem(), HasSubstr("names 2 DOFs, the model has 3"));
  e = HistoryError("# dofs: tz hip knee ankle\n0 0 0\n");
  EXPECT_THAT(e.problem(), HasSubstr("names 4 DOFs"));
  e = HistoryError("# dofs:\n0 0 0\n");
  EXPECT_THAT(e.problem(), HasSubstr("names no DOFs"));
  e = HistoryError("# dofs: tz hip knee\n# dofs: tz hip knee\n0 0 0\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_THAT(e.problem(), HasSubstr("second"));
  e = HistoryError("0 0 0\n# dofs: tz hip knee\n0 0 0\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_THAT(e.problem(), HasSubstr("before the first step"));
}

TEST(JointAngleHistoryFile, BadNumbersNameLineAndColumn) {
  struct Case {
    const char* text;
    int line;
    const char* field;
    const char* what;
  };
  const Case cases[] = {
      {"0 0 0\n0 nan 0\n", 2, "column 2 (hip)", "finite"},
      {"0 0 inf\n", 1, "column 3 (knee)", "finite"},
      {"0 0 0\n0 0 0\n-1e999 0 0\n", 3, "column 1 (tz)", "finite"},
      {"0 0.1rad 0\n", 1, "column 2 (hip)", "expected a number"},
      {"0,0 0 0\n", 1, "column 1 (tz)", "expected a number"},
      {"0 0 0x1\n", 1, "column 3 (knee)", "expected a number"},
  };
  for (const Case& c : cases) {
    const Error e = HistoryError(c.text);
    EXPECT_EQ(e.where().file, "h.angles") << c.text;
    EXPECT_EQ(e.where().line, c.line) << c.text;
    EXPECT_EQ(e.where().field, c.field) << c.text;
    EXPECT_THAT(e.problem(), HasSubstr(c.what)) << c.text;
  }
}

TEST(JointAngleHistoryFile, EmptyHistoryIsAnError) {
  for (const char* text : {"", "\n\n", "# dofs: tz hip knee\n", "# only a comment\n"}) {
    EXPECT_THAT(HistoryError(text).problem(), HasSubstr("no time steps")) << text;
  }
}

TEST(JointAngleHistoryFile, WithoutModelColumnsFollowTheHeaderOrFirstLine) {
  JointAngleHistory h = ParseJointAngleHistory("h", "# dofs: a b\n1 2\n3 4\n", nullptr);
  EXPECT_EQ(h.dof_count, 2);
  EXPECT_THROW(ParseJointAngleHistory("h", "# dofs: a b\n1 2 3\n", nullptr), Error);
  h = ParseJointAngleHistory("h", "1 2 3 4\n", nullptr);
  EXPECT_EQ(h.dof_count, 4);
  EXPECT_THROW(ParseJointAngleHistory("h", "1 2 3 4\n1 2\n", nullptr), Error);
}

TEST(JointAngleHistoryFile, WriterRoundTripsWithHeaderAndComment) {
  const DhModel model = ThreeDofs();
  JointAngleHistory h;
  h.dof_names = {"tz", "hip", "knee"};
  h.dof_count = 3;
  h.values = {0.0, 0.123456789, -1.5, 0.01, -0.0, 2.0};
  const std::string text = FormatJointAngleHistory(h, "two lines\nof comment");
  EXPECT_THAT(text, HasSubstr("# dofs: tz hip knee\n# two lines\n# of comment\n"));
  const JointAngleHistory back = ParseJointAngleHistory("h", text, &model);
  EXPECT_EQ(back.dof_names, h.dof_names);
  EXPECT_EQ(back.values, h.values);  // 9 decimals are exact for these values
}

TEST(JointAngleHistoryFile, RateLineGivesStepsPerSecondAndRoundTrips) {
  const DhModel model = ThreeDofs();
  JointAngleHistory h = ParseJointAngleHistory("h", "# rate: 100\n0 0 0\n", &model);
  EXPECT_EQ(h.rate_hz, 100);
  h = ParseJointAngleHistory("h", "# rate: 59.94 Hz\n# dofs: tz hip knee\n0 0 0\n", &model);
  EXPECT_DOUBLE_EQ(h.rate_hz, 59.94);
  EXPECT_EQ(ParseJointAngleHistory("h", "0 0 0\n", &model).rate_hz, 0);  // unknown
  const JointAngleHistory back = ParseJointAngleHistory("h", FormatJointAngleHistory(h), &model);
  EXPECT_DOUBLE_EQ(back.rate_hz, 59.94);
  EXPECT_THAT(FormatJointAngleHistory(h), HasSubstr("# rate: 59.94 Hz\n"));
}

TEST(JointAngleHistoryFile, BadRateLinesAreErrors) {
  for (const char* text :
       {"# rate: 0\n0 0 0\n", "# rate: -5\n0 0 0\n", "# rate: fast\n0 0 0\n",
        "# rate: 100 kHz\n0 0 0\n", "# rate: 100\n# rate: 50\n0 0 0\n", "# rate:\n0 0 0\n"}) {
    const Error e = HistoryError(text);
    EXPECT_THAT(e.what(), HasSubstr("h.angles:")) << text;
    EXPECT_THAT(e.what(), HasSubstr("# rate")) << text;
  }
}

}  // namespace
}  // namespace mannequin
