#include "io/contact/nodal_forces_file.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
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
  const MappedText mapped = MapTextFile(path);
  if (mapped.text.starts_with(kBinaryForcesMagic))
    return ParseNodalForcesBinary(path, mapped.text, segments, frame_count);
  return ParseNodalForces(path, std::string(mapped.text), segments, frame_count);
}

namespace {

static_assert(std::endian::native == std::endian::little,
              "the binary forces format is read and written as the host's little-endian bytes");
constexpr std::size_t kBinaryHeaderBytes = 40;
constexpr std::uint32_t kBinaryVersion = 1;

template <typename T>
T Load(const char* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}

template <typename T>
void Append(std::string& out, T value) {
  char bytes[sizeof value];
  std::memcpy(bytes, &value, sizeof value);
  out.append(bytes, sizeof value);
}

// The first node of every segment in the file's node numbering (and the total at the end).
std::vector<std::uint32_t> SegmentStarts(std::span<const BodySegment> segments) {
  std::vector<std::uint32_t> starts(segments.size() + 1, 0);
  for (std::size_t s = 0; s < segments.size(); ++s)
    starts[s + 1] = starts[s] + static_cast<std::uint32_t>(segments[s].mesh.nodes.size());
  return starts;
}

}  // namespace

std::vector<NodalForce> ParseNodalForcesBinary(const std::string& name, std::string_view bytes,
                                               std::span<const BodySegment> segments,
                                               int frame_count) {
  if (segments.size() != static_cast<std::size_t>(kSegmentCount))
    throw Error(ErrorLocation{name, 0, "segments"},
                "needs the 15 segments of the mannequin to resolve node numbers");
  auto fail = [&](const std::string& field, const std::string& what) {
    throw Error(ErrorLocation{name, 0, field}, what);
  };
  if (bytes.size() < kBinaryHeaderBytes || !bytes.starts_with(kBinaryForcesMagic))
    fail("header", "expected the 40-byte binary forces header starting 'mannequin-forces'");
  const char* header = bytes.data();
  const auto version = Load<std::uint32_t>(header + 16);
  if (version != kBinaryVersion)
    fail("version", "expected version 1, got " + std::to_string(version));
  const auto scalar = Load<std::uint32_t>(header + 20);
  if (scalar != 4 && scalar != 8)
    fail("scalar",
         "expected 4 (float32) or 8 (float64) bytes per value, got " + std::to_string(scalar));
  const std::string_view units(header + 24, 8);
  if (units != std::string_view("N\0\0\0\0\0\0\0", 8))
    fail("units", "expected the force unit 'N' (NUL-padded to 8 bytes)");
  const auto count = Load<std::uint64_t>(header + 32);
  const std::size_t record = 8 + 3 * scalar;
  const std::size_t body = bytes.size() - kBinaryHeaderBytes;
  if (body % record != 0 || body / record != count)
    fail("count", "the header names " + std::to_string(count) + " records of " +
                      std::to_string(record) + " bytes, the file holds " + std::to_string(body) +
                      " bytes after the header");
  const std::vector<std::uint32_t> starts = SegmentStarts(segments);
  const std::uint32_t nodes = starts.back();
  // The frame each node was last loaded in (+1; 0 = never), to find a node twice in a frame.
  std::vector<std::uint32_t> last_frame(nodes, 0);
  std::vector<NodalForce> forces(count);
  std::uint32_t previous_frame = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const char* at = bytes.data() + kBinaryHeaderBytes + i * record;
    auto where = [&](const char* field) { return "record " + std::to_string(i) + " " + field; };
    const auto frame = Load<std::uint32_t>(at);
    const auto node = Load<std::uint32_t>(at + 4);
    if (frame >= static_cast<std::uint32_t>(frame_count))
      fail(where("frame"), "frame " + std::to_string(frame) +
                               " is outside the motion's frames 0.." +
                               std::to_string(frame_count - 1));
    if (frame < previous_frame)
      fail(where("frame"), "frame " + std::to_string(frame) + " after frame " +
                               std::to_string(previous_frame) +
                               " (records come in non-decreasing frame order)");
    previous_frame = frame;
    if (node >= nodes)
      fail(where("node"), "node " + std::to_string(node) + " is beyond the mannequin's " +
                              std::to_string(nodes) + " nodes (0-based, SPEC 3 segment order)");
    if (last_frame[node] == frame + 1)
      fail(where("node"),
           "node " + std::to_string(node) + " is already loaded at frame " + std::to_string(frame));
    last_frame[node] = frame + 1;
    NodalForce& f = forces[i];
    f.frame = static_cast<int>(frame);
    f.segment =
        static_cast<int>(std::upper_bound(starts.begin(), starts.end(), node) - starts.begin()) - 1;
    f.node = static_cast<int>(node - starts[f.segment]);
    for (int c = 0; c < 3; ++c) {
      f.force[c] = scalar == 4 ? double(Load<float>(at + 8 + 4 * c)) : Load<double>(at + 8 + 8 * c);
      if (!std::isfinite(f.force[c]))
        fail(where(c == 0 ? "fx" : c == 1 ? "fy" : "fz"), "expected a finite force (N)");
    }
  }
  return forces;
}

std::string FormatNodalForcesBinary(const std::vector<NodalForce>& forces,
                                    std::span<const BodySegment> segments, int scalar_bytes) {
  if (scalar_bytes != 4 && scalar_bytes != 8)
    throw Error("binary forces: scalar_bytes must be 4 or 8, got " + std::to_string(scalar_bytes));
  const std::vector<std::uint32_t> starts = SegmentStarts(segments);
  std::string out(kBinaryForcesMagic);
  Append<std::uint32_t>(out, kBinaryVersion);
  Append<std::uint32_t>(out, static_cast<std::uint32_t>(scalar_bytes));
  out.append("N\0\0\0\0\0\0\0", 8);
  Append<std::uint64_t>(out, forces.size());
  out.reserve(out.size() + forces.size() * (8 + 3 * scalar_bytes));
  for (const NodalForce& f : forces) {
    Append<std::uint32_t>(out, static_cast<std::uint32_t>(f.frame));
    Append<std::uint32_t>(out, starts[f.segment] + static_cast<std::uint32_t>(f.node));
    for (int c = 0; c < 3; ++c) {
      if (scalar_bytes == 4)
        Append<float>(out, static_cast<float>(f.force[c]));
      else
        Append<double>(out, f.force[c]);
    }
  }
  return out;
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
