#include "io/contact/nodal_forces_file.h"

#include <charconv>
#include <unordered_map>

#include "body/body_model.h"
#include "core/error.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

// File node number -> 0-based index, per segment.
std::vector<std::unordered_map<int, int>> NodeIndices(std::span<const BodySegment> segments) {
  std::vector<std::unordered_map<int, int>> out(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Mesh& mesh = segments[s].mesh;
    for (int i = 0; i < static_cast<int>(mesh.nodes.size()); ++i) out[s][mesh.NumberOf(i)] = i;
  }
  return out;
}

}  // namespace

std::vector<NodalForce> ParseNodalForces(const std::string& name, std::string text,
                                         std::span<const BodySegment> segments, int frame_count) {
  if (segments.size() != static_cast<std::size_t>(kSegmentCount))
    throw Error(ErrorLocation{name, 0, "segments"},
                "needs the 15 segments of the mannequin to resolve node numbers");
  const auto node_index = NodeIndices(segments);
  TextReader reader = TextReader::FromString(name, std::move(text));
  std::vector<NodalForce> forces;
  // (frame, segment, node) -> line, to name both lines of a node listed twice.
  std::unordered_map<long long, int> seen;
  std::vector<std::string_view> tokens;
  while (reader.NextNonBlankLine('#')) {
    reader.TokensInto(tokens);
    if (tokens.size() != 6)
      reader.Fail("forces", "expected 6 fields 'frame segment node fx fy fz', got " +
                                std::to_string(tokens.size()));
    NodalForce f;
    const long long frame = reader.ParseInt(tokens[0], "frame");
    if (frame < 0 || frame >= frame_count)
      reader.Fail("frame", "frame " + std::string(tokens[0]) +
                               " is outside the motion's frames 0.." +
                               std::to_string(frame_count - 1) + " (frames count from 0)");
    f.frame = static_cast<int>(frame);
    const auto segment = SegmentIndex(tokens[1]);
    if (!segment)
      reader.Fail("segment",
                  "unknown segment '" + std::string(tokens[1]) +
                      "' (expected a canonical segment name of SPEC 3, e.g. right_hand)");
    f.segment = *segment;
    const long long number = reader.ParseInt(tokens[2], "node");
    const auto& indices = node_index[f.segment];
    const auto it =
        number < 1 || number > (1LL << 30) ? indices.end() : indices.find(static_cast<int>(number));
    if (it == indices.end())
      reader.Fail("node", "segment " + std::string(tokens[1]) + " has no node " +
                              std::string(tokens[2]) + " (node numbers as in its segment file)");
    f.node = it->second;
    f.force = {reader.ParseDouble(tokens[3], "fx"), reader.ParseDouble(tokens[4], "fy"),
               reader.ParseDouble(tokens[5], "fz")};
    const long long key = (frame * kSegmentCount + f.segment) * (1LL << 31) + f.node;
    const auto [earlier, inserted] = seen.emplace(key, reader.line_number());
    if (!inserted)
      reader.Fail("node", "node " + std::string(tokens[2]) + " of " + std::string(tokens[1]) +
                              " at frame " + std::string(tokens[0]) + " is already on line " +
                              std::to_string(earlier->second));
    forces.push_back(f);
  }
  return forces;
}

std::vector<NodalForce> ReadNodalForcesFile(const std::string& path,
                                            std::span<const BodySegment> segments,
                                            int frame_count) {
  return ParseNodalForces(path, ReadTextFile(path), segments, frame_count);
}

std::string FormatNodalForces(const std::vector<NodalForce>& forces,
                              std::span<const BodySegment> segments) {
  std::string out = "# mannequin nodal forces: frame segment node fx fy fz (N, scan axes)\n";
  char buffer[64];
  auto number = [&](double v) {
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, ec == std::errc() ? end : buffer);
  };
  for (const NodalForce& f : forces) {
    out += std::to_string(f.frame) + ' ' + std::string(kSegmentNames[f.segment]) + ' ' +
           std::to_string(segments[f.segment].mesh.NumberOf(f.node));
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      number(f.force[c]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace mannequin
