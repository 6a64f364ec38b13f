#include "io/config/align_options_file.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>

#include "body/body_model.h"
#include "calib/option_fields.h"
#include "io/text_reader.h"
#include "io/yaml/axes_block.h"
#include "io/yaml/option_yaml.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {
namespace {

class AlignOptionsParser : public YamlReader {
 public:
  using YamlReader::YamlReader;

  AlignOptions Parse(const std::string& text, AlignOptions out) {
    const YAML::Node root = Load(text);
    if (root.IsNull()) return out;  // an empty file keeps every default
    // The registered fields and keys (calib/option_fields.h), the structured ones read here.
    ReadOptionKeys(*this, root, "align options", AlignOptionFields(), out,
                   [&](const std::string& key, const YAML::Node& node) {
                     if (key == "weights") {
                       Weights(node, out);
                     } else if (key == "offset_priors") {
                       OffsetPriors(node, out);
                     } else if (key == "axes") {
                       out.body_from_mannequin = ParseAxesBlock(*this, node);
                     }
                   });
    try {
      out.Check();
    } catch (const Error& e) {
      throw Error(ErrorLocation{file(), 0, ""}, e.problem());
    }
    return out;
  }

 private:
  void Weights(const YAML::Node& node, AlignOptions& out) const {
    if (!node.IsMap()) Fail(node, "weights", "expected a map from joint name to weight");
    for (const auto& [name, value] : Entries(node, "weights", {})) {
      const auto number = ControlPointNumber(name);
      if (!number || *number > kJointCount) {
        Fail(value, "weights", "unknown joint '" + name + "' (expected a SPEC 3 joint name)");
      }
      const double w = Number(value, "weights." + name);
      if (w < 0.0) Fail(value, "weights." + name, "expected a weight >= 0");
      out.joint_weight[*number - 1] = w;
    }
  }

  void OffsetPriors(const YAML::Node& node, AlignOptions& out) const {
    if (!node.IsMap()) {
      Fail(node, "offset_priors",
           "expected a map from neck, pelvis_torso, right_shoulder, left_shoulder, right_hip, "
           "left_hip");
    }
    for (const auto& [name, value] : Entries(node, "offset_priors", {})) {
      const auto number = ControlPointNumber(name);
      const int slot = number && *number <= kJointCount ? OffsetSlotOfJoint(*number - 1) : -1;
      const int shoulder = name == "right_shoulder" ? 0 : name == "left_shoulder" ? 1 : -1;
      if (slot < 0 && shoulder < 0) {
        Fail(value, "offset_priors",
             "unknown offset joint '" + name +
                 "' (expected neck, pelvis_torso, right_shoulder, left_shoulder, right_hip, "
                 "left_hip)");
      }
      OffsetPrior& prior =
          slot >= 0 ? out.offset_prior_in_body[slot] : out.shoulder_offset_prior_in_body[shoulder];
      const std::string field = "offset_priors." + name;
      const auto fields = Keys(value, field, {"mean", "sigma"});
      if (auto m = fields.find("mean"); m != fields.end()) {
        prior.mean = Vector3(m->second, field + ".mean");
      }
      if (auto s = fields.find("sigma"); s != fields.end()) {
        const Eigen::Vector3d sigma = Vector3(s->second, field + ".sigma");
        if (!(sigma.array() > 0.0).all())
          Fail(s->second, field + ".sigma", "expected sigmas > 0 (m)");
        prior.sigma = sigma;
      }
    }
  }
};

}  // namespace

AlignOptions ParseAlignOptionsFile(const std::string& name, const std::string& text,
                                   const AlignOptions& base) {
  return AlignOptionsParser(name).Parse(text, base);
}

AlignOptions ReadAlignOptionsFile(const std::string& path, const AlignOptions& base) {
  return ParseAlignOptionsFile(path, ReadTextFile(path), base);
}

std::string AlignOptionsPathBesideMannequin(const std::string& directory) {
  return (std::filesystem::path(directory) / kAlignOptionsFileName).string();
}

}  // namespace mannequin
