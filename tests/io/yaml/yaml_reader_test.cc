// The YAML helpers every reader of io/ shares: where errors point, strict keys, scalars.
#include "io/yaml/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

namespace mannequin {
namespace {

using ::testing::HasSubstr;

Error ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an Error";
  return Error("none");
}

TEST(YamlReader, SyntaxErrorsNameFileAndLine) {
  const YamlReader r("m.yaml");
  const Error e = ErrorOf([&] { r.Load("a: 1\nb: [1, 2\n"); });
  EXPECT_EQ(e.where().file, "m.yaml");
  EXPECT_GE(e.where().line, 2);
  EXPECT_THAT(e.problem(), HasSubstr("YAML syntax error"));
}

TEST(YamlReader, KeysReturnsTheEntriesAndRefusesUnknownOrRepeatedKeys) {
  const YamlReader r("m.yaml");
  const auto keys = r.Keys(r.Load("a: 1\nb: two\n"), "top", {"a", "b", "c"});
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys.at("b").Scalar(), "two");

  Error e = ErrorOf([&] { r.Keys(r.Load("a: 1\nd: 2\n"), "top", {"a", "b"}); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().field, "top.d");
  EXPECT_THAT(e.problem(), HasSubstr("unknown key 'd' (expected one of a, b)"));

  // yaml-cpp keeps both entries of a repeated key; a reader must not pick one silently.
  e = ErrorOf([&] { r.Keys(r.Load("a: 1\nb: 2\na: 3\n"), "top", {"a", "b"}); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_THAT(e.problem(), HasSubstr("duplicate key 'a'"));

  e = ErrorOf([&] { r.Keys(r.Load("[1, 2]\n"), "top", {"a"}); });
  EXPECT_THAT(e.problem(), HasSubstr("expected a map of a"));
  e = ErrorOf([&] { r.Keys(r.Load("? [1, 2]\n: 3\n"), "top", {"a"}); });
  EXPECT_THAT(e.problem(), HasSubstr("expected a key name"));
}

TEST(YamlReader, EntriesKeepFileOrderAndAcceptAnyNameWhenNoneAreListed) {
  const YamlReader r("m.yaml");
  const auto entries = r.Entries(r.Load("zeta: 1\nalpha: 2\n"), "names", {});
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].first, "zeta");
  EXPECT_EQ(entries[1].first, "alpha");
  EXPECT_THAT(ErrorOf([&] { r.Entries(r.Load("x: 1\nx: 2\n"), "names", {}); }).problem(),
              HasSubstr("duplicate key 'x'"));
  EXPECT_THAT(ErrorOf([&] { r.OnlyKeys(r.Load("x: 1\n"), "names", {"y"}); }).problem(),
              HasSubstr("unknown key 'x'"));
}

TEST(YamlReader, ScalarsNumbersAndVectors) {
  const YamlReader r("m.yaml");
  const YAML::Node root = r.Load("n: 0.25\nv: [1, 2, 3.5]\nbad: nan\nlist: [1]\nshort: [1, 2]\n");
  EXPECT_EQ(r.Number(root["n"], "n"), 0.25);
  EXPECT_EQ(r.Vector3(root["v"], "v"), Eigen::Vector3d(1, 2, 3.5));
  Error e = ErrorOf([&] { r.Number(root["bad"], "bad"); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().field, "bad");
  EXPECT_THAT(ErrorOf([&] { r.Number(root["list"], "list"); }).problem(),
              HasSubstr("expected a number"));
  EXPECT_THAT(ErrorOf([&] { r.Scalar(root["list"], "list"); }).problem(),
              HasSubstr("expected a single value"));
  EXPECT_THAT(ErrorOf([&] { r.Vector3(root["short"], "short"); }).problem(),
              HasSubstr("expected [x, y, z]"));
}

TEST(JoinNames, CommaSeparated) {
  EXPECT_EQ(JoinNames({}), "");
  EXPECT_EQ(JoinNames({"a"}), "a");
  EXPECT_EQ(JoinNames({"a", "b", "c"}), "a, b, c");
}

}  // namespace
}  // namespace mannequin
