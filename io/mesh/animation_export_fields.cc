#include "io/mesh/animation_export_fields.h"

#include <array>
#include <string_view>
#include <utility>

namespace mannequin {
namespace {

constexpr std::array<std::pair<AnimationFormat, std::string_view>, 4> kFormatNames = {{
    {AnimationFormat::kSeg, "seg"},
    {AnimationFormat::kObj, "obj"},
    {AnimationFormat::kPly, "ply"},
    {AnimationFormat::kGltf, "gltf"},
}};

bool ChooseFormat(AnimationExportOptions& o, std::string_view name) {
  if (name == "glb") name = "gltf";  // the file's extension, as the CLI always took it
  for (const auto& [format, format_name] : kFormatNames) {
    if (format_name != name) continue;
    o.format = format;
    return true;
  }
  return false;
}

}  // namespace

std::string AnimationFormatName(AnimationFormat format) {
  for (const auto& [f, name] : kFormatNames)
    if (f == format) return std::string(name);
  return "";
}

const OptionRegistry<AnimationExportOptions>& AnimationExportOptionFields() {
  static const OptionRegistry<AnimationExportOptions> fields = [] {
    OptionRegistry<AnimationExportOptions> r;
    std::vector<std::string> formats;
    for (const auto& [format, name] : kFormatNames) formats.emplace_back(name);
    r.Choice("format",
             "Output format (seg: OUT/frame_NNNN/<part>.seg; obj, ply: OUT/frame_NNNN.obj|.ply, "
             "NNNN the data frame; gltf, also glb: one .glb)",
             formats, ChooseFormat,
             [](AnimationExportOptions& o) { return AnimationFormatName(o.format); })
        .NamedChoice<GltfLayout>(
            "layout",
            "gltf: a node per part (parts) or one skinned mesh, a joint per group (skinned)",
            {{"parts", GltfLayout::kNodePerPart}, {"skinned", GltfLayout::kSkinned}},
            [](AnimationExportOptions& o) -> GltfLayout& { return o.gltf_layout; });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
