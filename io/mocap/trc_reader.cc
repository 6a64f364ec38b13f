#include "io/mocap/trc_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_set>

#include "core/units.h"
#include "io/mocap/read_warnings.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Cells of a row: split at tabs when the line has any (so blank cells survive), else at
// whitespace. Cells are trimmed.
std::vector<std::string_view> Cells(std::string_view line) {
  std::vector<std::string_view> cells;
  if (line.find('\t') == std::string_view::npos) return SplitWhitespace(line);
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    cells.push_back(Trim(
        line.substr(start, tab == std::string_view::npos ? line.size() - start : tab - start)));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  // Trailing empty cells carry nothing (writers often end rows with a tab).
  while (!cells.empty() && cells.back().empty()) cells.pop_back();
  return cells;
}

std::string Lower(std::string_view text) {
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

bool IsNanText(std::string_view cell) {
  const std::string lower = Lower(cell);
  return lower == "nan" || lower == "-nan";
}

// A count of the header: an integer, or a number with an integral value ("100.0", as some
// writers print every header value).
long long HeaderCount(const std::string& text, const ErrorLocation& where) {
  double number = 0.0;
  if (TryParseFiniteDouble(text, &number) && number == std::floor(number) &&
      std::abs(number) < 9e15) {
    return static_cast<long long>(number);
  }
  return ParseInteger(text, where);  // throws, naming the text
}

// The two header lines (field names, values), split at any run of blanks and tabs, as OpenSim
// reads them: its own files separate the values by two tabs, and no field name or value holds
// a blank. Field names in any case ("Units", "UNITS", "units"), as writers differ.
struct TrcHeader {
  std::string name;
  int values_line = 0;
  std::map<std::string, std::string, std::less<>> fields;

  const std::string& Field(const std::string& key) const {
    auto it = fields.find(Lower(key));
    if (it == fields.end()) {
      throw Error(ErrorLocation{name, values_line - 1, key}, "missing header field '" + key + "'");
    }
    return it->second;
  }
  ErrorLocation At(const std::string& key) const { return ErrorLocation{name, values_line, key}; }
};

TrcHeader ReadHeader(TextReader& reader, const std::string& name) {
  reader.RequireLine("PathFileType header line");
  if (Trim(reader.line()).substr(0, 12) != "PathFileType") {
    reader.Fail("header", "expected a TRC file starting with 'PathFileType'");
  }
  reader.RequireLine("header field names (DataRate, NumFrames, NumMarkers, Units, ...)");
  const std::vector<std::string_view> keys = SplitWhitespace(reader.line());
  reader.RequireLine("header field values");
  TrcHeader header{name, reader.line_number(), {}};
  const std::vector<std::string_view> values = SplitWhitespace(reader.line());
  if (values.size() < keys.size()) {
    reader.Fail("header values", "expected " + std::to_string(keys.size()) +
                                     " values under the field names, found " +
                                     std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < keys.size(); ++i) header.fields[Lower(keys[i])] = values[i];
  return header;
}

// The marker name row (Frame# Time names...): the labels, a warning when NumMarkers differs.
void ReadMarkerNames(TextReader& reader, const TrcHeader& header, long long markers,
                     MocapRecording& rec, std::vector<std::string>* warnings) {
  reader.RequireLine("marker name row (Frame# Time names...)");
  const std::vector<std::string_view> name_cells = Cells(reader.line());
  if (name_cells.size() < 2 || name_cells[0] != "Frame#") {
    reader.Fail("marker names", "expected a row starting with 'Frame#' and 'Time'");
  }
  std::unordered_set<std::string_view> seen;  // views into the line (the reader owns the text)
  for (std::size_t i = 2; i < name_cells.size(); ++i) {
    if (name_cells[i].empty()) continue;
    if (!seen.insert(name_cells[i]).second) {
      reader.Fail("marker names", "duplicate marker name '" + std::string(name_cells[i]) + "'");
    }
    rec.labels.emplace_back(name_cells[i]);
  }
  if (rec.labels.empty()) reader.Fail("marker names", "the row names no marker");
  if (static_cast<long long>(rec.labels.size()) != markers) {
    AddReadWarning(warnings, header.At("NumMarkers"),
                   "NumMarkers is " + std::to_string(markers) + " but the marker name row (line " +
                       std::to_string(reader.line_number()) + ") names " +
                       std::to_string(rec.labels.size()) + "; read the named markers");
  }
}

// The frame rows, counted before storing, so a huge NumFrames allocates nothing. Returns the
// row count; an empty or NaN cell is a missing marker.
int ReadFrameRows(TextReader& reader, MocapRecording& rec) {
  const std::size_t n = rec.labels.size();
  int rows = 0;
  while (reader.NextNonBlankLine()) {
    const std::vector<std::string_view> cells = Cells(reader.line());
    if (cells.size() > 2 + 3 * n) {
      reader.Fail("frame row", "expected at most " + std::to_string(2 + 3 * n) +
                                   " cells (Frame#, Time, " + std::to_string(n) +
                                   " markers x 3), found " + std::to_string(cells.size()));
    }
    if (cells.size() < 2) reader.Fail("frame row", "expected Frame# and Time");
    reader.ParseInt(cells[0], "Frame#");
    reader.ParseDouble(cells[1], "Time");
    for (std::size_t m = 0; m < n; ++m) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      bool absent = false;
      for (int k = 0; k < 3; ++k) {
        const std::size_t c = 2 + 3 * m + static_cast<std::size_t>(k);
        const std::string_view cell = c < cells.size() ? cells[c] : std::string_view();
        if (cell.empty() || IsNanText(cell)) {
          absent = true;
        } else if (!TryParseFiniteDouble(cell, &p[k])) {
          // The field is named only for the message (a string per cell slowed every read).
          reader.ParseDouble(cell, "marker " + rec.labels[m] + " " + "XYZ"[k]);
        }
      }
      rec.positions.push_back(absent ? Eigen::Vector3d::Zero() : p);
      rec.missing.push_back(absent ? 1 : 0);
    }
    ++rows;
    if (rows == std::numeric_limits<int>::max()) reader.Fail("frame row", "too many frame rows");
  }
  return rows;
}

}  // namespace

MocapRecording ParseTrc(const std::string& name, std::string text,
                        std::vector<std::string>* warnings) {
  TextReader reader = TextReader::FromString(name, std::move(text));
  const TrcHeader header = ReadHeader(reader, name);
  MocapRecording rec;
  rec.format = "trc";
  rec.source = name;
  rec.rate_hz = ParseFiniteDouble(header.Field("DataRate"), header.At("DataRate"));
  if (!(rec.rate_hz > 0.0)) throw Error(header.At("DataRate"), "must be positive");
  const long long frames = HeaderCount(header.Field("NumFrames"), header.At("NumFrames"));
  const long long markers = HeaderCount(header.Field("NumMarkers"), header.At("NumMarkers"));
  if (frames < 0) throw Error(header.At("NumFrames"), "must not be negative");
  if (markers < 0) throw Error(header.At("NumMarkers"), "must not be negative");
  rec.units = header.Field("Units");
  rec.metres_per_unit = MetresPerLengthUnit(rec.units).value_or(0.0);
  ReadMarkerNames(reader, header, markers, rec, warnings);
  reader.RequireLine("coordinate row (X1 Y1 Z1 ...)");
  const int rows = ReadFrameRows(reader, rec);
  // The rows are what counts (a header count goes stale when rows are cut or added by hand).
  if (rows != frames) {
    AddReadWarning(warnings, header.At("NumFrames"),
                   "NumFrames is " + std::to_string(frames) + " but the file holds " +
                       std::to_string(rows) + " frame rows; read " + std::to_string(rows));
  }
  rec.frame_count = rows;
  return rec;
}

MocapRecording ReadTrcFile(const std::string& path, std::vector<std::string>* warnings) {
  return ParseTrc(path, ReadTextFile(path), warnings);
}

}  // namespace mannequin
