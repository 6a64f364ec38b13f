#include "io/batch/manifest_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "batch/cli_flags.h"
#include "core/error.h"
#include "core/quality_gate.h"
#include "io/batch/step_option_keys.h"
#include "io/text_reader.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

// The shared YAML reader, plus where relative paths start and the manifest's own values.
struct Context : YamlReader {
  Context(std::string name, std::string base_dir)
      : YamlReader(std::move(name)), base(std::move(base_dir)) {}
  std::string base;
  std::string String(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "expected a text value");
    return node.as<std::string>();
  }
  std::string PathOf(const YAML::Node& node, const std::string& field) const {
    const std::string value = String(node, field);
    if (value.empty()) Fail(node, field, "expected a path");
    const fs::path p(value);
    return p.is_absolute() ? value : (fs::path(base) / p).lexically_normal().string();
  }
  std::vector<std::string> Strings(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) Fail(node, field, "expected a list");
    std::vector<std::string> out;
    for (const auto& item : node) out.push_back(String(item, field));
    return out;
  }
  std::string Name(const YAML::Node& node, const std::string& field) const {
    const std::string name = String(node, field);
    if (name.empty() || name.find_first_of("/\\ \t") != std::string::npos || name == "." ||
        name == "..") {
      Fail(node, field, "expected a name without '/', spaces or dots only (it names a folder)");
    }
    return name;
  }
};

// `steps`: known names, put in the fixed order of kBatchStepOrder.
std::vector<std::string> ParseSteps(const Context& c, const YAML::Node& root) {
  std::vector<std::string> steps;
  if (!root["steps"])
    c.Fail(root, "steps", "missing: list the steps to run, e.g. [align, animate]");
  for (const auto& s : c.Strings(root["steps"], "steps")) {
    if (std::find(kBatchStepOrder.begin(), kBatchStepOrder.end(), s) == kBatchStepOrder.end()) {
      c.Fail(root["steps"], "steps", "unknown step '" + s + "'");
    }
    steps.push_back(s);
  }
  std::vector<std::string> ordered;
  for (const auto& s : kBatchStepOrder) {
    if (std::find(steps.begin(), steps.end(), s) != steps.end()) ordered.push_back(s);
  }
  return ordered;
}

// A step block read: its flags (the registered keys' flags, then `args`), and its keys.
struct StepBlock {
  std::vector<std::string> flags;
  std::string file;                              // the options file of its file keys ("" none)
  std::map<std::string, YAML::Node> registered;  // the registered keys given
  std::map<std::string, std::string> values;     // the keys `kept`: their values' text
};

// A key whose flag the planner passes itself, from the key's value (animate's format and
// stride, render's sheet): the flag is refused in `args` (the step would get it twice).
struct PlannerKey {
  std::string name;  // the registered key ("" : none, the planner's alone)
  std::string flag;  // its flag
};

const std::vector<PlannerKey>& PlannerKeysOf(const std::string& step) {
  static const std::map<std::string, std::vector<PlannerKey>> keys = {
      {cli::kAnimateCommand, {{"format", cli::kFormat}, {"stride", cli::kStride}}},
      {cli::kRenderCommand, {{"sheet", cli::kSheet}}},
      // control-points' --from is the motion's kind (mocap, or fk for a history).
      {cli::kControlPointsCommand, {{"", cli::kFrom}}}};
  static const std::vector<PlannerKey> none;
  const auto it = keys.find(step);
  return it == keys.end() ? none : it->second;
}

// `args` giving a flag the planner passes: refused naming the key to use.
void RefusePlannerFlags(const Context& c, const YAML::Node& node, const std::string& what,
                        const std::vector<std::string>& args, const std::vector<PlannerKey>& kept) {
  for (const std::string& arg : args) {
    for (const PlannerKey& key : kept) {
      if (arg != key.flag && arg.rfind(key.flag + "=", 0) != 0) continue;
      c.Fail(node, what,
             key.flag + ": the planner passes it" +
                 (key.name.empty() ? "" : "; give the key '" + key.name + "'"));
    }
  }
}

// A step block `what` (a map): the step's registered keys (`keys`, null: none) and `args`
// (checked by `keys`); the keys `kept` (which the planner passes itself) as their values
// instead of flags.
StepBlock ReadStepBlock(const Context& c, const YAML::Node& block, const std::string& what,
                        const StepOptionKeys* keys, const std::vector<PlannerKey>& kept = {}) {
  std::vector<std::string_view> allowed;
  if (keys != nullptr) allowed.assign(keys->Names().begin(), keys->Names().end());
  allowed.push_back("args");
  StepBlock out;
  std::vector<std::string> args;
  for (const auto& [key, node] : c.Entries(block, what, allowed)) {
    if (key == "args") {
      args = c.Strings(node, what + ".args");
    } else {
      out.registered.emplace(key, node);
    }
  }
  if (const auto frame = out.registered.find("frame");
      frame != out.registered.end() && out.registered.count("frames") != 0) {
    // As --frame excludes --frames (workflows/frame_fields.h).
    c.Fail(frame->second, what + ".frame", "excludes frames (one frame K or a range A:B)");
  }
  if (keys != nullptr) {
    out.file = keys->FileText(c, out.registered, what);
    for (const StepFlag& flag : keys->Flags(c, out.registered, what)) {
      const bool planned = std::any_of(
          kept.begin(), kept.end(), [&](const PlannerKey& key) { return key.name == flag.name; });
      if (planned && !flag.args.empty()) {
        out.values[flag.name] = flag.args.back();
      } else {
        out.flags.insert(out.flags.end(), flag.args.begin(), flag.args.end());
      }
    }
    if (block["args"]) keys->CheckArgs(c, block["args"], what + ".args", args, out.registered);
    if (block["args"]) RefusePlannerFlags(c, block["args"], what + ".args", args, kept);
  }
  out.flags.insert(out.flags.end(), args.begin(), args.end());
  return out;
}

// `gates`: QualityGateFields' keys (metres), checked as align's --max-rms/--max-error check
// them (the planner passes them as bare numbers).
void ReadGates(const Context& c, const YAML::Node& node, QualityGate& gates) {
  const auto& fields = QualityGateFields();
  const std::vector<std::string> names = fields.Names();
  for (const auto& [key, value] :
       c.Entries(node, "gates", std::vector<std::string_view>(names.begin(), names.end()))) {
    StepOptionKeys::SetFieldFromYaml(fields.Get(key), value, c, "gates." + key, gates);
  }
}

const StepOptionKeys* KeysOf(const BatchStepKeys& keys, const std::string& step) {
  const auto it = keys.find(step);
  return it == keys.end() ? nullptr : &it->second;
}

// `gates` and the step blocks: what the planner passes to those steps.
void ParseStepOptions(const Context& c, const YAML::Node& root, const BatchStepKeys& keys,
                      BatchManifest& m) {
  if (const auto g = root["gates"]) {
    ReadGates(c, g, m.gates);
  }
  for (const std::string& step : kBatchStepBlocks) {
    const YAML::Node block = root[step];
    if (!block) continue;
    // The planner passes animate's format and stride and render's sheet itself (the demo
    // sets animate's too).
    const StepBlock read = ReadStepBlock(c, block, step, KeysOf(keys, step), PlannerKeysOf(step));
    m.step_flags[step] = read.flags;
    if (!read.file.empty()) m.step_files[step] = read.file;
    if (const auto format = read.values.find("format"); format != read.values.end())
      m.animate_format = format->second;
    if (const auto stride = read.values.find("stride"); stride != read.values.end())
      m.animate_stride = std::stoi(stride->second);
    if (const auto sheet = read.values.find("sheet"); sheet != read.values.end())
      m.render_sheet = std::stoi(sheet->second);
  }
}

BatchSubject ParseSubject(const Context& c, const YAML::Node& s, const BatchStepKeys& keys,
                          std::set<std::string>& names) {
  c.OnlyKeys(
      s, "subjects[]",
      {"name", "mannequin", "mesh", "landmarks", "segment", "segment_args", "model", "stature"});
  BatchSubject subject;
  if (!s["name"]) c.Fail(s, "subjects[].name", "missing");
  subject.name = c.Name(s["name"], "subjects[].name");
  const std::string field = "subjects." + subject.name;
  if (!names.insert("s:" + subject.name).second) c.Fail(s["name"], field, "duplicate subject name");
  if (s["mannequin"]) subject.mannequin = c.PathOf(s["mannequin"], field + ".mannequin");
  if (s["mesh"]) subject.mesh = c.PathOf(s["mesh"], field + ".mesh");
  if (s["landmarks"]) subject.landmarks = c.PathOf(s["landmarks"], field + ".landmarks");
  // The segment block's keys, then segment_args (checked as its args).
  const StepOptionKeys* segment_keys = KeysOf(keys, "segment");
  StepBlock segment;
  if (s["segment"]) segment = ReadStepBlock(c, s["segment"], field + ".segment", segment_keys);
  subject.segment_flags = segment.flags;
  if (s["segment_args"]) {
    const std::string what = field + ".segment_args";
    const auto args = c.Strings(s["segment_args"], what);
    if (segment_keys) segment_keys->CheckArgs(c, s["segment_args"], what, args, segment.registered);
    subject.segment_flags.insert(subject.segment_flags.end(), args.begin(), args.end());
  }
  if (s["model"]) subject.model = c.PathOf(s["model"], field + ".model");
  if (s["stature"]) subject.stature = c.Number(s["stature"], field + ".stature");
  if (subject.mannequin.empty() == subject.mesh.empty()) {
    c.Fail(s, field, "expected exactly one of 'mannequin' (a folder) or 'mesh' (with 'landmarks')");
  }
  if (!subject.mesh.empty() && subject.landmarks.empty())
    c.Fail(s, field + ".landmarks", "missing (needed with 'mesh')");
  return subject;
}

// A motion's kind and file: exactly one of angles, mocap or data.
void ParseMotionFile(const Context& c, const YAML::Node& mo, const std::string& field,
                     BatchMotion& motion) {
  int kinds = 0;
  if (mo["angles"]) {
    motion.kind = MotionKind::kAngles;
    motion.path = c.PathOf(mo["angles"], field + ".angles");
    ++kinds;
  }
  if (mo["mocap"]) {
    motion.kind = MotionKind::kMocap;
    motion.path = c.PathOf(mo["mocap"], field + ".mocap");
    ++kinds;
  }
  if (mo["data"]) {
    motion.kind = MotionKind::kData;
    motion.path = c.PathOf(mo["data"], field + ".data");
    ++kinds;
  }
  if (kinds != 1) c.Fail(mo, field, "expected exactly one of 'angles', 'mocap' or 'data'");
}

BatchMotion ParseMotion(const Context& c, const YAML::Node& mo, const BatchStepKeys& keys,
                        std::set<std::string>& names) {
  c.OnlyKeys(mo, "motions[]", {"name", "angles", "mocap", "data", "map", "control_points", "args"});
  BatchMotion motion;
  if (!mo["name"]) c.Fail(mo, "motions[].name", "missing");
  motion.name = c.Name(mo["name"], "motions[].name");
  const std::string field = "motions." + motion.name;
  if (!names.insert("m:" + motion.name).second) c.Fail(mo["name"], field, "duplicate motion name");
  ParseMotionFile(c, mo, field, motion);
  if (mo["map"]) {
    // A shipped map's name (`cmu`, `plugin-gait`: no folder, no extension) stays a name for
    // `--map` to resolve; anything else is a path relative to the manifest.
    const std::string value = c.String(mo["map"], field + ".map");
    const bool name = value.find('/') == std::string::npos && !fs::path(value).has_extension();
    motion.map = name && !value.empty() ? value : c.PathOf(mo["map"], field + ".map");
  }
  if (motion.kind == MotionKind::kMocap && motion.map.empty())
    c.Fail(mo, field + ".map", "missing (a mocap motion needs a joint map)");
  // The control_points block's keys (mocap reading: units, rate_hz), then args (checked).
  const StepOptionKeys* read_keys = KeysOf(keys, cli::kControlPointsCommand);
  StepBlock read;
  if (mo["control_points"]) {
    if (motion.kind != MotionKind::kMocap)
      c.Fail(mo["control_points"], field + ".control_points", "only for a mocap motion");
    read = ReadStepBlock(c, mo["control_points"], field + ".control_points", read_keys);
  }
  motion.control_point_args = read.flags;
  if (mo["args"]) {
    const auto args = c.Strings(mo["args"], field + ".args");
    if (read_keys) read_keys->CheckArgs(c, mo["args"], field + ".args", args, read.registered);
    RefusePlannerFlags(c, mo["args"], field + ".args", args,
                       PlannerKeysOf(cli::kControlPointsCommand));
    motion.control_point_args.insert(motion.control_point_args.end(), args.begin(), args.end());
  }
  return motion;
}

}  // namespace

BatchManifest ParseManifestNodes(const std::string& name, const std::string& text,
                                 const std::string& base_dir, const BatchStepKeys& keys);

BatchManifest ParseManifest(const std::string& name, const std::string& text,
                            const std::string& base_dir, const BatchStepKeys& keys) {
  try {
    return ParseManifestNodes(name, text, base_dir, keys);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorLocation{name, e.mark.line + 1, "yaml"}, e.msg);
  }
}

BatchManifest ParseManifestNodes(const std::string& name, const std::string& text,
                                 const std::string& base_dir, const BatchStepKeys& keys) {
  const Context c(name, base_dir);
  const YAML::Node root = YAML::Load(text);
  if (!root.IsMap())
    throw Error(ErrorLocation{name, 1, "manifest"}, "expected a mapping at the top level");
  std::vector<std::string_view> top = {"output", "steps", "gates", "subjects", "motions"};
  top.insert(top.end(), kBatchStepBlocks.begin(), kBatchStepBlocks.end());
  c.Entries(root, "manifest", top);
  BatchManifest m;
  m.path = name;
  m.output = root["output"] ? c.PathOf(root["output"], "output")
                            : (fs::path(base_dir) / "batch-out").string();
  m.steps = ParseSteps(c, root);
  ParseStepOptions(c, root, keys, m);
  if (!root["subjects"] || !root["subjects"].IsSequence() || root["subjects"].size() == 0) {
    c.Fail(root, "subjects", "expected a non-empty list of subjects");
  }
  std::set<std::string> names;  // "s:<subject>", "m:<motion>"
  for (const auto& s : root["subjects"]) {
    m.subjects.push_back(ParseSubject(c, s, keys, names));
    const auto& calibrate = m.FlagsOf(cli::kCalibrateCommand);
    if (m.subjects.back().stature &&
        std::find(calibrate.begin(), calibrate.end(), cli::kStature) != calibrate.end()) {
      c.Fail(s["stature"], "subjects." + m.subjects.back().name + ".stature",
             "the calibrate block gives every subject's stature already");
    }
  }
  if (!root["motions"] || !root["motions"].IsSequence() || root["motions"].size() == 0) {
    c.Fail(root, "motions", "expected a non-empty list of motions");
  }
  for (const auto& mo : root["motions"]) m.motions.push_back(ParseMotion(c, mo, keys, names));
  return m;
}

BatchManifest ReadManifestFile(const std::string& path, const BatchStepKeys& keys) {
  const std::string base = fs::path(path).parent_path().string();
  return ParseManifest(path, ReadTextFile(path), base.empty() ? "." : base, keys);
}

}  // namespace mannequin
