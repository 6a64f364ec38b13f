#include "io/mocap/c3d_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "core/units.h"
#include "io/mocap/read_warnings.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

constexpr std::size_t kBlock = 512;

// Bounds-checked access to the file's bytes in the file's processor format.
class Bytes {
 public:
  Bytes(const std::string& name, std::string_view data) : name_(name), data_(data) {}

  std::size_t size() const { return data_.size(); }
  const char* data() const { return data_.data(); }
  bool Has(std::size_t offset, std::size_t count) const {
    return offset <= data_.size() && count <= data_.size() - offset;
  }
  void set_processor(C3dProcessor p) { processor_ = p; }
  C3dProcessor processor() const { return processor_; }

  void Need(std::size_t offset, std::size_t count, const std::string& field) const {
    if (!Has(offset, count)) {
      Fail(field, "needs bytes " + std::to_string(offset) + ".." + std::to_string(offset + count) +
                      " but the file has " + std::to_string(data_.size()) +
                      " bytes (truncated or corrupt)");
    }
  }
  std::uint8_t U8(std::size_t offset, const std::string& field) const {
    Need(offset, 1, field);
    return static_cast<std::uint8_t>(data_[offset]);
  }
  std::int8_t I8(std::size_t offset, const std::string& field) const {
    return static_cast<std::int8_t>(U8(offset, field));
  }
  std::uint16_t U16(std::size_t offset, const std::string& field) const {
    Need(offset, 2, field);
    return DecodeU16(reinterpret_cast<const std::uint8_t*>(data_.data()) + offset);
  }
  std::int16_t I16(std::size_t offset, const std::string& field) const {
    return static_cast<std::int16_t>(U16(offset, field));
  }
  float F32(std::size_t offset, const std::string& field) const {
    Need(offset, 4, field);
    return DecodeF32(reinterpret_cast<const std::uint8_t*>(data_.data()) + offset);
  }
  std::string Text(std::size_t offset, std::size_t count, const std::string& field) const {
    Need(offset, count, field);
    return std::string(data_.substr(offset, count));
  }

  std::uint16_t DecodeU16(const std::uint8_t* b) const {
    if (processor_ == C3dProcessor::kMips) return static_cast<std::uint16_t>((b[0] << 8) | b[1]);
    return static_cast<std::uint16_t>(b[0] | (b[1] << 8));
  }
  float DecodeF32(const std::uint8_t* b) const {
    std::uint32_t bits = 0;
    switch (processor_) {
      case C3dProcessor::kIntel:
        bits = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
        break;
      case C3dProcessor::kMips:
        bits = b[3] | (b[2] << 8) | (b[1] << 16) | (static_cast<std::uint32_t>(b[0]) << 24);
        break;
      case C3dProcessor::kDec: {
        // VAX F_floating: 16-bit words in the order (sign, exponent, high mantissa) then
        // (low mantissa), each little-endian; exponent bias 128 with the hidden bit as 0.1f.
        // Swapping the words gives IEEE bits whose value is 4x the VAX value (bias 127, 1.f).
        // A zero exponent is zero (or a reserved operand) in VAX.
        if ((b[1] & 0x7f) == 0 && (b[0] & 0x80) == 0) return 0.0f;
        bits = b[2] | (b[3] << 8) | (b[0] << 16) | (static_cast<std::uint32_t>(b[1]) << 24);
        float f;
        std::memcpy(&f, &bits, 4);
        return f / 4.0f;
      }
    }
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw Error(ErrorLocation{name_, 0, field}, what);
  }

 private:
  const std::string& name_;
  std::string_view data_;
  C3dProcessor processor_ = C3dProcessor::kIntel;
};

std::string TrimText(std::string_view s) {
  std::size_t end = s.size();
  while (end > 0 && (s[end - 1] == ' ' || s[end - 1] == '\0' || s[end - 1] == '\t')) --end;
  std::size_t begin = 0;
  while (begin < end && (s[begin] == ' ' || s[begin] == '\t')) ++begin;
  return std::string(s.substr(begin, end - begin));
}

// `count` bytes of a char parameter's data from `offset`, as text.
std::string_view Chars(const std::vector<std::uint8_t>& data, std::size_t offset,
                       std::size_t count) {
  return std::string_view(reinterpret_cast<const char*>(data.data()) + offset, count);
}

std::size_t ElementCount(const C3dParameter& p) {
  std::size_t n = 1;
  for (int d : p.dimensions) n *= static_cast<std::size_t>(d);
  return n;
}

class Parameters {
 public:
  Parameters(const Bytes& bytes, std::map<std::string, C3dParameter>& table)
      : bytes_(bytes), table_(table) {}

  const C3dParameter* Find(const std::string& key) const {
    auto it = table_.find(key);
    return it == table_.end() ? nullptr : &it->second;
  }

  // Numeric element `index` of a parameter (int16 read as unsigned when `unsigned16`).
  std::optional<double> Number(const std::string& key, bool unsigned16 = false,
                               std::size_t index = 0) const {
    const C3dParameter* p = Find(key);
    if (!p || index >= ElementCount(*p)) return std::nullopt;
    const auto* b = p->data.data();
    switch (p->type) {
      case 1:
        return static_cast<double>(b[index]);
      case 2: {
        const std::uint16_t u = bytes_.DecodeU16(b + 2 * index);
        return unsigned16 ? static_cast<double>(u)
                          : static_cast<double>(static_cast<std::int16_t>(u));
      }
      case 4:
        return static_cast<double>(bytes_.DecodeF32(b + 4 * index));
      default:
        return std::nullopt;
    }
  }

  // A char parameter as strings: dimensions [length, count...] give count strings.
  std::vector<std::string> Strings(const std::string& key) const {
    const C3dParameter* p = Find(key);
    std::vector<std::string> out;
    if (!p || p->type != -1) return out;
    if (p->dimensions.empty()) {
      out.push_back(TrimText(Chars(p->data, 0, p->data.size())));
      return out;
    }
    const std::size_t length = static_cast<std::size_t>(p->dimensions[0]);
    if (length == 0) return out;
    const std::size_t count = p->data.size() / length;
    for (std::size_t i = 0; i < count; ++i) {
      out.push_back(TrimText(Chars(p->data, i * length, length)));
    }
    return out;
  }

 private:
  const Bytes& bytes_;
  std::map<std::string, C3dParameter>& table_;
};

// An item's name as stored (trailing blanks and NULs dropped), in upper case: one string per
// item (the section holds hundreds and is read on every load).
std::string ItemName(const Bytes& bytes, std::size_t offset, std::size_t length,
                     const std::string& field) {
  bytes.Need(offset, length, field);
  const char* text = bytes.data() + offset;
  std::size_t end = length;
  while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\0' || text[end - 1] == '\t')) --end;
  std::size_t begin = 0;
  while (begin < end && (text[begin] == ' ' || text[begin] == '\t')) ++begin;
  std::string name(text + begin, end - begin);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

void ReadParameterSection(const Bytes& bytes, std::size_t section, std::size_t section_end,
                          std::map<std::string, C3dParameter>& table) {
  std::map<int, std::string> groups;
  struct Pending {
    int group_id;
    C3dParameter parameter;
  };
  std::vector<Pending> pending;
  std::size_t pos = section + 4;
  const std::string field = "parameter section";
  while (pos + 2 <= section_end) {
    const int name_length = std::abs(static_cast<int>(bytes.I8(pos, field)));
    const int id = bytes.I8(pos + 1, field);
    if (name_length == 0 || id == 0) break;
    std::string item_name = ItemName(bytes, pos + 2, static_cast<std::size_t>(name_length), field);
    const std::size_t link = pos + 2 + static_cast<std::size_t>(name_length);
    if (!bytes.Has(link, 2)) bytes.Need(link, 2, field + " (" + item_name + " link)");
    const int next_offset = bytes.I16(link, field);
    std::size_t p = link + 2;
    // The item's name in messages, built only when one is thrown.
    auto fail = [&](const std::string& what) { bytes.Fail(field + " (" + item_name + ")", what); };
    if (id < 0) {
      groups[-id] = std::move(item_name);
    } else {
      C3dParameter parameter;
      if (!bytes.Has(p, 2)) bytes.Need(p, 2, field + " (" + item_name + ")");
      parameter.type = bytes.I8(p, field);
      if (parameter.type != -1 && parameter.type != 1 && parameter.type != 2 &&
          parameter.type != 4) {
        fail("parameter type must be -1, 1, 2 or 4, found " + std::to_string(parameter.type));
      }
      const int dims = bytes.U8(p + 1, field);
      if (dims > 7) fail("more than 7 dimensions");
      p += 2;
      if (!bytes.Has(p, static_cast<std::size_t>(dims))) {
        bytes.Need(p, static_cast<std::size_t>(dims), field + " (" + item_name + ")");
      }
      std::size_t elements = 1;
      for (int d = 0; d < dims; ++d) {
        parameter.dimensions.push_back(bytes.U8(p + static_cast<std::size_t>(d), field));
        elements *= static_cast<std::size_t>(parameter.dimensions.back());
        if (elements > section_end) fail("dimensions larger than the section");
      }
      p += static_cast<std::size_t>(dims);
      const std::size_t size = elements * static_cast<std::size_t>(std::abs(parameter.type));
      if (p + size > section_end) fail("data runs past the parameter section");
      if (!bytes.Has(p, size)) bytes.Need(p, size, field + " (" + item_name + ")");
      const auto* first = reinterpret_cast<const std::uint8_t*>(bytes.data()) + p;
      parameter.data.assign(first, first + size);
      parameter.name = std::move(item_name);
      pending.push_back({id, std::move(parameter)});
    }
    if (next_offset == 0) break;
    const std::size_t next = link + static_cast<std::size_t>(next_offset);
    // Links must move forward inside the section (a backward link would loop forever).
    if (next_offset < 0 || next <= pos || next > section_end) {
      if (next_offset < 0 || next <= pos) {
        const std::string& named = id < 0 ? groups[-id] : pending.back().parameter.name;
        bytes.Fail(field + " (" + named + ")",
                   "link to the next item points backwards (" + std::to_string(next_offset) + ")");
      }
      break;
    }
    pos = next;
  }
  for (auto& item : pending) {
    auto g = groups.find(item.group_id);
    item.parameter.group = g == groups.end() ? "GROUP" + std::to_string(item.group_id) : g->second;
    const std::string key = item.parameter.group + ":" + item.parameter.name;
    table.emplace(key, std::move(item.parameter));  // first definition wins
  }
}

// Point labels: the file's, "pointN" for a point it leaves unnamed, repeats renamed with a
// suffix _2, _3, ... so that every label is addressable. Hashed, so that 65535 identical labels
// stay linear (a linear search per label was cubic). A made-up "pointN" can repeat only a file
// label that starts with "point" (a renamed label holds '_', a made-up one never does), so
// when none does, the made-up labels skip the hash set (a header may claim 65535 points).
std::vector<std::string> PointLabels(std::vector<std::string> file_labels, int points) {
  const std::size_t count = static_cast<std::size_t>(std::max(points, 0));
  file_labels.resize(std::min(file_labels.size(), count));
  const bool file_names_points =
      std::any_of(file_labels.begin(), file_labels.end(),
                  [](const std::string& label) { return label.rfind("point", 0) == 0; });
  std::vector<std::string> labels(count);
  std::unordered_set<std::string_view> used;  // views of final labels (the vector never grows)
  used.reserve(file_labels.size());
  std::unordered_map<std::string, int> next_suffix;
  for (std::size_t i = 0; i < count; ++i) {
    std::string& label = labels[i];
    const bool named = i < file_labels.size() && !file_labels[i].empty();
    label = named ? std::move(file_labels[i]) : "point" + std::to_string(i + 1);
    if (!named && !file_names_points) continue;
    if (used.count(label)) {
      int& k = next_suffix.try_emplace(label, 2).first->second;
      std::string unique;
      do {
        unique = label + "_" + std::to_string(k++);
      } while (used.count(unique));
      label = std::move(unique);
    }
    used.insert(label);
  }
  return labels;
}

// Frame count: the parameter section's when it has one, as the C3D specification and BTK
// do (TRIAL:ACTUAL_START/END_FIELD, two 16-bit words each, for more than 65535 frames; else
// POINT:FRAMES, whose 16-bit integer may hold up to 65535), else the header's 16-bit range. A
// header that disagrees (and did not merely overflow at 65535) is a warning.
long long FrameCount(const std::string& name, const C3dDetails& details,
                     const Parameters& parameters, std::vector<std::string>* warnings) {
  long long header = 0;
  if (details.header_last_frame >= details.header_first_frame) {
    header = details.header_last_frame - details.header_first_frame + 1;
  }
  std::optional<long long> from_parameters;
  std::string parameter_name;
  const auto point_frames = parameters.Number("POINT:FRAMES", true);
  if (point_frames && std::isfinite(*point_frames) && *point_frames >= 0 && *point_frames < 1e9) {
    from_parameters = static_cast<long long>(*point_frames);
    parameter_name = "POINT:FRAMES";
  }
  const auto start_lo = parameters.Number("TRIAL:ACTUAL_START_FIELD", true, 0);
  const auto start_hi = parameters.Number("TRIAL:ACTUAL_START_FIELD", true, 1);
  const auto end_lo = parameters.Number("TRIAL:ACTUAL_END_FIELD", true, 0);
  const auto end_hi = parameters.Number("TRIAL:ACTUAL_END_FIELD", true, 1);
  if (start_lo && start_hi && end_lo && end_hi) {
    const long long start =
        static_cast<long long>(*start_lo) + 65536LL * static_cast<long long>(*start_hi);
    const long long end =
        static_cast<long long>(*end_lo) + 65536LL * static_cast<long long>(*end_hi);
    if (end >= start && (!from_parameters || end - start + 1 > *from_parameters)) {
      from_parameters = end - start + 1;
      parameter_name = "TRIAL:ACTUAL_START_FIELD/END_FIELD";
    }
  }
  if (!from_parameters) return header;
  const bool header_overflowed = details.header_last_frame == 65535 && *from_parameters > header;
  if (*from_parameters != header && !header_overflowed) {
    AddReadWarning(warnings, ErrorLocation{name, 0, "frame count"},
                   "the header's frames " + std::to_string(details.header_first_frame) + ".." +
                       std::to_string(details.header_last_frame) + " make " +
                       std::to_string(header) + " frames but " + parameter_name + " says " +
                       std::to_string(*from_parameters) + "; read " +
                       std::to_string(*from_parameters) + " (the parameter section)");
  }
  return *from_parameters;
}

// Frames of one point whose coordinates are not finite, for one warning per point.
struct NonFiniteSamples {
  int count = 0, first = 0, last = 0;
  void Add(int frame) {
    if (count++ == 0) first = frame;
    last = frame;
  }
};

// Vicon names a subject's points "Prefix:Label" and declares the prefix in
// SUBJECTS:LABEL_PREFIXES: with one subject, its prefix is dropped from the labels (the maps
// name markers without it), unless that would make two labels the same.
void StripDeclaredPrefix(const std::string& name, const std::vector<std::string>& prefixes,
                         MocapRecording& rec, std::vector<std::string>* warnings) {
  std::vector<std::string> declared;
  for (const std::string& p : prefixes) {
    if (!p.empty()) declared.push_back(p);
  }
  if (declared.size() != 1) return;
  const std::string& prefix = declared.front();
  std::vector<std::string> stripped = rec.labels;
  int changed = 0;
  for (std::string& label : stripped) {
    if (label.size() > prefix.size() && label.compare(0, prefix.size(), prefix) == 0) {
      label.erase(0, prefix.size());
      ++changed;
    }
  }
  std::vector<std::string> sorted = stripped;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    AddReadWarning(
        warnings, ErrorLocation{name, 0, "SUBJECTS:LABEL_PREFIXES"},
        "the declared prefix '" + prefix + "' is kept: without it two labels would be the same");
    return;
  }
  if (changed > 0) rec.labels = std::move(stripped);
}

// What the 512-byte header says, and where the parameter section lies.
struct C3dHeader {
  std::size_t section = 0, section_end = 0;  // the parameter section's bytes
  int points = 0, analog = 0;                // point count, analog words per frame
  double scale = 0.0, rate = 0.0;            // the header's POINT:SCALE and POINT:RATE
  int data_start = 0;                        // first block of the point data
};

C3dHeader ReadHeader(Bytes& bytes, std::string_view data, C3dDetails& details) {
  C3dHeader header;
  if (data.size() < kBlock) bytes.Fail("header", "shorter than the 512-byte C3D header");
  const int parameter_block = bytes.U8(0, "header");
  if (bytes.U8(1, "header") != 0x50) {
    bytes.Fail("header", "byte 2 must be 0x50 (80): not a C3D file");
  }
  if (parameter_block < 1) bytes.Fail("header", "parameter block number must be at least 1");
  header.section = (static_cast<std::size_t>(parameter_block) - 1) * kBlock;
  const int processor_code = bytes.U8(header.section + 3, "parameter section header");
  if (processor_code < 84 || processor_code > 86) {
    bytes.Fail("parameter section header",
               "processor type must be 84 (Intel), 85 (DEC) or 86 (MIPS/SGI), found " +
                   std::to_string(processor_code));
  }
  details.processor = static_cast<C3dProcessor>(processor_code - 83);
  bytes.set_processor(details.processor);
  const int parameter_blocks = bytes.U8(header.section + 2, "parameter section header");
  header.section_end =
      std::min(bytes.size(), header.section + std::max(1, parameter_blocks) * kBlock);
  header.points = bytes.U16(2, "header point count");
  header.analog = bytes.U16(4, "header analog count");
  details.header_first_frame = bytes.U16(6, "header first frame");
  details.header_last_frame = bytes.U16(8, "header last frame");
  header.scale = bytes.F32(12, "header scale");
  header.data_start = bytes.U16(16, "header data start");
  header.rate = bytes.F32(20, "header frame rate");
  return header;
}

// Rate, units and labels (POINT:LABELS, then LABELS2, LABELS3 ... for more than 255 points).
void ReadPointParameters(const Parameters& parameters, const C3dHeader& header,
                         MocapRecording& rec) {
  const int points = header.points;
  const double rate = parameters.Number("POINT:RATE").value_or(header.rate);
  rec.rate_hz = std::isfinite(rate) && rate > 0.0 ? rate : 0.0;
  const auto units = parameters.Strings("POINT:UNITS");
  rec.units = units.empty() ? "" : units[0];
  rec.metres_per_unit = MetresPerLengthUnit(rec.units).value_or(0.0);
  std::vector<std::string> labels = parameters.Strings("POINT:LABELS");
  for (int k = 2; static_cast<int>(labels.size()) < points; ++k) {
    const auto more = parameters.Strings("POINT:LABELS" + std::to_string(k));
    if (more.empty()) break;
    labels.insert(labels.end(), more.begin(), more.end());
  }
  rec.labels = PointLabels(std::move(labels), points);
}

// Where the point data lies: its first byte and the bytes of one frame.
struct PointDataLayout {
  std::size_t offset = 0;       // first byte of frame 0
  std::size_t word = 2;         // bytes per value (4 for floats)
  std::size_t frame_bytes = 0;  // bytes per frame (points and analog words)
};

PointDataLayout PointData(Bytes& bytes, const C3dHeader& header, const Parameters& parameters,
                          const C3dDetails& details) {
  const auto data_start_parameter = parameters.Number("POINT:DATA_START", true);
  const int data_start =
      data_start_parameter ? static_cast<int>(*data_start_parameter) : header.data_start;
  if (data_start < 2) bytes.Fail("data start", "data start block must be 2 or more");
  PointDataLayout layout;
  layout.offset = (static_cast<std::size_t>(data_start) - 1) * kBlock;
  layout.word = details.real_storage ? 4 : 2;
  layout.frame_bytes =
      (static_cast<std::size_t>(header.points) * 4 + static_cast<std::size_t>(header.analog)) *
      layout.word;
  return layout;
}

// Frames the file promises, refused when it holds fewer.
void CheckFramesPresent(Bytes& bytes, const PointDataLayout& layout, long long frames) {
  if (layout.frame_bytes == 0 || frames <= 0) return;
  const std::size_t available = layout.offset <= bytes.size() ? bytes.size() - layout.offset : 0;
  if (static_cast<unsigned long long>(frames) > available / layout.frame_bytes) {
    bytes.Fail("point data", "the header promises " + std::to_string(frames) + " frames of " +
                                 std::to_string(layout.frame_bytes) + " bytes from byte " +
                                 std::to_string(layout.offset) + ", but the file holds only " +
                                 std::to_string(available / layout.frame_bytes) + " (truncated)");
  }
}

// Every frame's points: a negative residual word marks a point not seen in that frame; a
// non-finite coordinate is a gap too, with one warning per point.
void ReadPoints(const Bytes& bytes, std::string_view data, const PointDataLayout& layout,
                const C3dDetails& details, MocapRecording& rec,
                std::vector<std::string>* warnings) {
  const int points = rec.LabelCount();
  const auto* base = reinterpret_cast<const std::uint8_t*>(data.data());
  std::vector<NonFiniteSamples> non_finite(static_cast<std::size_t>(points));
  for (int f = 0; f < rec.frame_count; ++f) {
    const std::size_t frame_offset =
        layout.offset + static_cast<std::size_t>(f) * layout.frame_bytes;
    for (int i = 0; i < points; ++i) {
      const std::uint8_t* b = base + frame_offset + static_cast<std::size_t>(i) * 4 * layout.word;
      Eigen::Vector3d p;
      double residual;
      if (details.real_storage) {
        for (int k = 0; k < 3; ++k) p[k] = bytes.DecodeF32(b + 4 * k);
        residual = bytes.DecodeF32(b + 12);
      } else {
        for (int k = 0; k < 3; ++k) {
          p[k] = static_cast<std::int16_t>(bytes.DecodeU16(b + 2 * k)) * details.scale;
        }
        residual = static_cast<std::int16_t>(bytes.DecodeU16(b + 6));
      }
      const std::size_t index = rec.Index(f, i);
      if (!(residual >= 0.0)) {
        rec.missing[index] = 1;
        continue;
      }
      if (!p.allFinite()) {
        // A gap, as ezc3d and BTK read it (writers leave NaN in unused points).
        rec.missing[index] = 1;
        non_finite[i].Add(f);
        continue;
      }
      rec.positions[index] = p;
    }
  }
  for (int i = 0; i < points; ++i) {
    if (non_finite[i].count == 0) continue;
    AddReadWarning(warnings, ErrorLocation{rec.source, 0, "point data"},
                   "point '" + rec.labels[i] +
                       "' has a non-finite coordinate with a valid "
                       "residual in " +
                       std::to_string(non_finite[i].count) + " frame(s) (" +
                       std::to_string(non_finite[i].first) + ".." +
                       std::to_string(non_finite[i].last) + ", from 0); read as missing");
  }
}

// Subject measurements (Vicon's PROCESSING group: LeftKneeWidth, InterAsisDistance, ...):
// the first number of every numeric parameter, for joint maps that read them.
void ReadSubjectParameters(const C3dDetails& details, const Parameters& parameters,
                           MocapRecording& rec) {
  for (const auto& [key, parameter] : details.parameters) {
    if (parameter.group != "PROCESSING" || parameter.type == -1) continue;
    if (const auto value = parameters.Number(key); value && std::isfinite(*value)) {
      rec.subject_parameters[parameter.name] = *value;
    }
  }
}

}  // namespace

MocapRecording ParseC3d(const std::string& name, std::string_view data, C3dDetails* details_out,
                        std::vector<std::string>* warnings) {
  C3dDetails details;
  Bytes bytes(name, data);
  const C3dHeader header = ReadHeader(bytes, data, details);
  ReadParameterSection(bytes, header.section, header.section_end, details.parameters);
  const Parameters parameters(bytes, details.parameters);

  MocapRecording rec;
  rec.format = "c3d";
  rec.source = name;
  details.analog_words_per_frame = header.analog;
  const double scale = parameters.Number("POINT:SCALE").value_or(header.scale);
  if (!std::isfinite(scale) || scale == 0.0) {
    bytes.Fail("POINT:SCALE", "must be a finite non-zero number");
  }
  details.real_storage = scale < 0.0;
  details.scale = std::abs(scale);
  ReadPointParameters(parameters, header, rec);
  const PointDataLayout layout = PointData(bytes, header, parameters, details);
  long long frames = FrameCount(name, details, parameters, warnings);
  rec.first_frame_number = details.header_first_frame;
  CheckFramesPresent(bytes, layout, frames);
  if (header.points == 0) frames = std::min<long long>(frames, 65535);  // nothing per frame
  rec.Allocate(static_cast<int>(frames));
  ReadPoints(bytes, data, layout, details, rec, warnings);
  StripDeclaredPrefix(name, parameters.Strings("SUBJECTS:LABEL_PREFIXES"), rec, warnings);
  ReadSubjectParameters(details, parameters, rec);
  if (details_out) *details_out = std::move(details);
  return rec;
}

MocapRecording ReadC3dFile(const std::string& path, C3dDetails* details,
                           std::vector<std::string>* warnings) {
  return ParseC3d(path, ReadTextFile(path), details, warnings);
}

}  // namespace mannequin
