#include "io/batch/manifest_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "batch/cli_outputs.h"
#include "core/error.h"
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

// `gates`, `animate`, `align` and `retarget`: what the planner passes to those steps.
void ParseStepOptions(const Context& c, const YAML::Node& root, BatchManifest& m) {
  if (const auto g = root["gates"]) {
    c.OnlyKeys(g, "gates", {"max_rms", "max_error"});
    if (g["max_rms"]) m.gates.max_rms = c.Number(g["max_rms"], "gates.max_rms");
    if (g["max_error"]) m.gates.max_error = c.Number(g["max_error"], "gates.max_error");
  }
  if (const auto a = root["animate"]) {
    c.OnlyKeys(a, "animate", {"format", "stride"});
    if (a["format"]) {
      m.animate_format = c.String(a["format"], "animate.format");
      const auto& formats = cli::kAnimateFormats;  // animate --format's, glb aside
      if (std::find(formats.begin(), formats.end(), m.animate_format) == formats.end())
        c.Fail(a["format"], "animate.format", "expected seg, obj, ply or gltf");
    }
    if (a["stride"]) {
      const double stride = c.Number(a["stride"], "animate.stride");
      if (stride < 1 || stride != static_cast<int>(stride))
        c.Fail(a["stride"], "animate.stride", "expected a whole number >= 1");
      m.animate_stride = static_cast<int>(stride);
    }
  }
  if (const auto a = root["align"]) {
    c.OnlyKeys(a, "align", {"args"});
    if (a["args"]) m.align_args = c.Strings(a["args"], "align.args");
  }

  if (const auto a = root["retarget"]) {
    c.OnlyKeys(a, "retarget", {"args"});
    if (a["args"]) m.retarget_args = c.Strings(a["args"], "retarget.args");
  }
}

BatchSubject ParseSubject(const Context& c, const YAML::Node& s, std::set<std::string>& names) {
  c.OnlyKeys(s, "subjects[]",
             {"name", "mannequin", "mesh", "landmarks", "segment_args", "model", "stature"});
  BatchSubject subject;
  if (!s["name"]) c.Fail(s, "subjects[].name", "missing");
  subject.name = c.Name(s["name"], "subjects[].name");
  const std::string field = "subjects." + subject.name;
  if (!names.insert("s:" + subject.name).second) c.Fail(s["name"], field, "duplicate subject name");
  if (s["mannequin"]) subject.mannequin = c.PathOf(s["mannequin"], field + ".mannequin");
  if (s["mesh"]) subject.mesh = c.PathOf(s["mesh"], field + ".mesh");
  if (s["landmarks"]) subject.landmarks = c.PathOf(s["landmarks"], field + ".landmarks");
  if (s["segment_args"])
    subject.segment_args = c.Strings(s["segment_args"], field + ".segment_args");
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

BatchMotion ParseMotion(const Context& c, const YAML::Node& mo, std::set<std::string>& names) {
  c.OnlyKeys(mo, "motions[]", {"name", "angles", "mocap", "data", "map", "args"});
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
  if (mo["args"]) motion.control_point_args = c.Strings(mo["args"], field + ".args");
  return motion;
}

}  // namespace

BatchManifest ParseManifestNodes(const std::string& name, const std::string& text,
                                 const std::string& base_dir);

BatchManifest ParseManifest(const std::string& name, const std::string& text,
                            const std::string& base_dir) {
  try {
    return ParseManifestNodes(name, text, base_dir);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorLocation{name, e.mark.line + 1, "yaml"}, e.msg);
  }
}

BatchManifest ParseManifestNodes(const std::string& name, const std::string& text,
                                 const std::string& base_dir) {
  const Context c(name, base_dir);
  const YAML::Node root = YAML::Load(text);
  if (!root.IsMap())
    throw Error(ErrorLocation{name, 1, "manifest"}, "expected a mapping at the top level");
  c.OnlyKeys(root, "manifest",
             {"output", "steps", "gates", "animate", "align", "retarget", "subjects", "motions"});
  BatchManifest m;
  m.path = name;
  m.output = root["output"] ? c.PathOf(root["output"], "output")
                            : (fs::path(base_dir) / "batch-out").string();
  m.steps = ParseSteps(c, root);
  ParseStepOptions(c, root, m);
  if (!root["subjects"] || !root["subjects"].IsSequence() || root["subjects"].size() == 0) {
    c.Fail(root, "subjects", "expected a non-empty list of subjects");
  }
  std::set<std::string> names;  // "s:<subject>", "m:<motion>"
  for (const auto& s : root["subjects"]) m.subjects.push_back(ParseSubject(c, s, names));
  if (!root["motions"] || !root["motions"].IsSequence() || root["motions"].size() == 0) {
    c.Fail(root, "motions", "expected a non-empty list of motions");
  }
  for (const auto& mo : root["motions"]) m.motions.push_back(ParseMotion(c, mo, names));
  return m;
}

BatchManifest ReadManifestFile(const std::string& path) {
  const std::string base = fs::path(path).parent_path().string();
  return ParseManifest(path, ReadTextFile(path), base.empty() ? "." : base);
}

}  // namespace mannequin
