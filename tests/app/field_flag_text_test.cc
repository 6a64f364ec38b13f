// A registered field's flag text is read and checked once (SetFieldFromFlagText,
// io/cli_values.h) for the CLI (app/option_flags.h) and a batch manifest's args
// (io/batch/step_option_keys.h): the messages of both, pinned for each kind, are the same
// except where the CLI lets CLI11 read a plain or whole number (CLI11's own message). A text's
// registered check runs at the flag, in a YAML file and in a manifest's key alike.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/option_flags.h"
#include "io/axis_name.h"
#include "io/batch/step_option_keys.h"
#include "io/yaml/option_yaml.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {
namespace {

struct Probe {
  double gate = 0.01;           // a length
  double factor = 1.0;          // a plain number
  int count = 4;                // a whole number
  std::string style = "plain";  // plain or fancy
  std::string axis;             // a signed axis, "" when not given
  void Check() const {}
};

std::optional<std::string> Positive(double value) {
  if (!(value > 0.0)) return "expected a number > 0";
  return std::nullopt;
}

const OptionRegistry<Probe>& ProbeFields() {
  static const OptionRegistry<Probe> fields = [] {
    OptionRegistry<Probe> r;
    r.Length(
         "gate", "A gate", [](Probe& p) -> double& { return p.gate; }, Positive)
        .BareNumberCheck([](std::string_view text, double metres) -> std::optional<std::string> {
          if (metres > 1.0) return "a bare " + std::string(text) + " is over 1 m: write its unit";
          return std::nullopt;
        })
        .Number(
            "factor", "", "A factor", [](Probe& p) -> double& { return p.factor; }, Positive)
        .Integer(
            "count", "A count", [](Probe& p) -> int& { return p.count; }, Positive)
        .Choice(
            "style", "A style", {"plain", "fancy"},
            [](Probe& p, std::string_view name) {
              if (name != "plain" && name != "fancy") return false;
              p.style = std::string(name);
              return true;
            },
            [](Probe& p) { return p.style; })
        .Text("axis", "An axis", [](Probe& p) -> std::string& { return p.axis; })
        .TextCheck([](std::string_view text) { return SignedAxisProblem(text); });
    return r;
  }();
  return fields;
}

// The CLI's message for `flag value`: "--flag: problem" (main prints it after "error: ").
std::string CliMessage(const std::string& flag, const std::string& value) {
  CLI::App cli;
  Probe probe;
  for (const auto& field : ProbeFields().fields()) app::AddFieldFlag(&cli, field, probe, [] {});
  std::vector<std::string> args = {value, flag};  // CLI11 takes them last first
  try {
    cli.parse(args);
  } catch (const Error& e) {
    return e.where().field + ": " + e.problem();
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

// A manifest's message for the same flag in a step's args: "--flag: problem".
std::string ManifestMessage(const std::string& flag, const std::string& value) {
  StepOptionKeys keys;
  keys.Add(ProbeFields());
  const YamlReader reader("m.yaml");
  const YAML::Node node = reader.Load("args: [x]\n")["args"];
  try {
    keys.CheckArgs(reader, node, "probe.args", {flag, value}, {});
  } catch (const Error& e) {
    return e.problem();
  }
  return "";
}

struct Case {
  std::string kind, flag, value;
  std::string cli;       // the CLI's message
  std::string manifest;  // the manifest's, "" when the CLI's
};

TEST(FieldFlagText, CliAndManifestSayTheSameForEachKind) {
  const std::string axes = "expected one of x, y, z, -x, -y, -z, got 'w'";
  const std::vector<Case> cases = {
      {"length with unit", "--gate", "-1mm", "--gate: expected a number > 0", ""},
      {"length with a unit it does not know", "--gate", "1parsec",
       "--gate: expected a number, got '1parsec'", ""},
      {"bare length", "--gate", "25", "--gate: a bare 25 is over 1 m: write its unit", ""},
      {"number", "--factor", "-1", "--factor: expected a number > 0", ""},
      {"number CLI11 reads", "--factor", "abc", "Could not convert: --factor = abc",
       "--factor: expected a number, got 'abc'"},
      {"integer", "--count", "0", "--count: expected a number > 0", ""},
      {"integer CLI11 reads", "--count", "2.5", "Could not convert: --count = 2.5",
       "--count: expected an integer, got '2.5'"},
      {"choice", "--style", "bold", "--style: expected plain or fancy, got 'bold'", ""},
      {"text", "--axis", "w", "--axis: " + axes, ""},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(CliMessage(c.flag, c.value), c.cli) << c.kind;
    EXPECT_EQ(ManifestMessage(c.flag, c.value), c.manifest.empty() ? c.cli : c.manifest) << c.kind;
  }
  for (const char* good : {"10mm", "0.5"}) EXPECT_EQ(CliMessage("--gate", good), "") << good;
  EXPECT_EQ(CliMessage("--axis", "-Y"), "");
  EXPECT_EQ(ManifestMessage("--axis", "-Y"), "");
}

// The text's registered check in a YAML options file and in a manifest's step key: the same
// problem as at the flag, located at the file's line and key.
TEST(FieldFlagText, TextCheckRunsInYamlFilesAndManifestKeys) {
  const std::string problem = "expected one of x, y, z, -x, -y, -z, got 'w'";
  const YamlReader reader("probe.yaml");
  Probe probe;
  try {
    ReadOptionKeys(reader, reader.Load("count: 2\naxis: w\n"), "probe", ProbeFields(), probe);
    ADD_FAILURE() << "axis: w read";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().field, "axis");
    EXPECT_EQ(e.problem(), problem);
  }
  const YAML::Node block = reader.Load("{axis: w}");
  try {
    StepOptionKeys::SetFieldFromYaml(ProbeFields().Get("axis"), block["axis"], reader, "probe.axis",
                                     probe);
    ADD_FAILURE() << "probe.axis: w read";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "probe.axis");
    EXPECT_EQ(e.problem(), problem);
  }
  EXPECT_EQ(CliMessage("--axis", "w"), "--axis: " + problem);
  ReadOptionKeys(reader, reader.Load("axis: ''\n"), "probe", ProbeFields(), probe);
  EXPECT_EQ(probe.axis, "");  // empty: not given, never checked
}

}  // namespace
}  // namespace mannequin
