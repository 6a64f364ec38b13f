#include "io/legacy/segment_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "io/atomic_file.h"
#include "io/legacy/number_format.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

// Guards against absurd counts in corrupt files before anything is allocated for them.
constexpr long long kMaxCount = 50'000'000;

// An integer that must fit the int the format's columns hold.
int IntField(const TextReader& in, std::string_view token, const std::string& field) {
  const long long v = in.ParseInt(token, field);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    in.Fail(field, "integer out of range: " + std::string(token));
  }
  return static_cast<int>(v);
}

// Parses an integer (or a finite double) directly; only a bad token builds the field name
// (`field()`) and goes through TextReader for the message. `fits_int` also requires an int.
template <typename Field>
long long FastInt(const TextReader& in, std::string_view token, const Field& field,
                  bool fits_int = false) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty()) {
    v = in.ParseInt(token, field());  // throws unless the token has a leading '+'
  }
  if (fits_int && (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())) {
    in.Fail(field(), "integer out of range: " + std::string(token));
  }
  return v;
}

template <typename Field>
double FastDouble(const TextReader& in, std::string_view token, const Field& field) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec == std::errc() && end == token.data() + token.size() && std::isfinite(v)) return v;
  return in.ParseDouble(token, field());
}

// Whitespace as TextReader splits tokens at (the line itself holds no '\n').
bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// A fast scanner over one record line: its whitespace-separated numbers, read in place (no
// token vector). It only accepts what the token-by-token path (TokensInto, FastInt,
// FastDouble) would accept with the same value; on anything else (a '+', a long or odd token,
// a wrong count) it returns false and the caller re-reads the line that way, which gives the
// message. So it changes speed, never results or errors. The line ends at its view's end or at
// the first '\n', so it can also read a record in place in the whole text (RecordCursor).
class LineScanner {
 public:
  explicit LineScanner(std::string_view line) : p_(line.data()), end_(line.data() + line.size()) {}
  LineScanner(const char* begin, const char* end) : p_(begin), end_(end) {}

  // A plain decimal integer of at most 18 digits (from_chars would give the same value).
  bool Int(long long& value) {
    if (!StartToken()) return false;
    const bool negative = *p_ == '-';
    const char* q = p_ + (negative ? 1 : 0);
    const char* const first_digit = q;
    long long v = 0;
    while (q != end_ && *q >= '0' && *q <= '9' && q - first_digit < 18) {
      v = v * 10 + (*q - '0');
      ++q;
    }
    if (q == first_digit || !EndOfToken(q)) return false;
    value = negative ? -v : v;
    p_ = q;
    return true;
  }

  // A finite double as from_chars reads it. Plain decimals ("-0.11182696": digits, a point,
  // digits, no exponent) of at most 15 digits are read here: the digits as an exact integer
  // divided by an exact power of ten is one correctly rounded operation, so the value is the
  // one from_chars gives (Clinger's fast path). Anything else goes to from_chars.
  bool Double(double& value) {
    if (!StartToken()) return false;
    if (PlainDecimal(value)) return true;
    const auto [q, ec] = std::from_chars(p_, end_, value);
    if (ec != std::errc() || !EndOfToken(q) || !std::isfinite(value)) return false;
    p_ = q;
    return true;
  }

  // Nothing but whitespace left on the line.
  bool AtEnd() {
    while (p_ != end_ && IsBlank(*p_)) ++p_;
    return p_ == end_ || *p_ == '\n';
  }

  // Where scanning stopped: after AtEnd(), the line's '\n' or the end.
  const char* position() const { return p_; }

 private:
  // Skips to the next token; false when the line has none left.
  bool StartToken() { return !AtEnd(); }
  bool EndOfToken(const char* q) const { return q == end_ || IsBlank(*q) || *q == '\n'; }

  bool PlainDecimal(double& value) {
    static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                              1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                              1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const bool negative = *p_ == '-';
    const char* q = p_ + (negative ? 1 : 0);
    std::uint64_t digits = 0;
    int count = 0;
    const char* const integer_start = q;
    for (; q != end_ && *q >= '0' && *q <= '9'; ++q, ++count) digits = digits * 10 + (*q - '0');
    if (q == integer_start || q == end_ || *q != '.') return false;
    const char* const fraction_start = ++q;
    for (; q != end_ && *q >= '0' && *q <= '9'; ++q, ++count) digits = digits * 10 + (*q - '0');
    const long decimals = q - fraction_start;
    // 15 digits keep `digits` below 2^53 (exact as a double; more may have wrapped and are
    // refused); 10^22 is the last exact power of ten.
    if (decimals == 0 || count > 15 || decimals > 22 || !EndOfToken(q)) return false;
    const double magnitude = static_cast<double>(digits) / kPowersOfTen[decimals];
    value = negative ? -magnitude : magnitude;
    p_ = q;
    return true;
  }

  const char* p_;
  const char* end_;
};

}  // namespace

namespace {

// The title, the node count line (returns the count) and the file's transform.
long long ReadHeader(TextReader& in, BodySegment& seg) {
  if (!in.NextLine()) {
    throw Error(ErrorLocation{in.name(), 1, "title"},
                "empty file, expected a segment file title line");
  }
  seg.title = std::string(in.line());

  in.RequireLine("node count and 3 control-point numbers");
  auto tokens = in.RequireTokens(4, "node count and 3 control-point numbers");
  const long long node_count = in.ParseInt(tokens[0], "node count");
  if (node_count <= 0) in.Fail("node count", "expected a positive node count (empty mesh)");
  if (node_count > kMaxCount) in.Fail("node count", "node count is implausibly large");
  for (int k = 0; k < 3; ++k) {
    const long long cp = in.ParseInt(tokens[k + 1], "control point " + std::to_string(k + 1));
    if (cp < 1 || cp > 1'000'000) {
      in.Fail("control point " + std::to_string(k + 1), "expected a control-point number >= 1");
    }
    seg.control_points[k] = static_cast<int>(cp);
  }

  for (int r = 0; r < 3; ++r) {
    const std::string field = "rotation row " + std::to_string(r + 1);
    in.RequireLine(field);
    tokens = in.RequireTokens(3, field);
    for (int c = 0; c < 3; ++c) seg.world_from_file.linear(r, c) = in.ParseDouble(tokens[c], field);
  }
  in.RequireLine("translation");
  tokens = in.RequireTokens(3, "translation");
  for (int c = 0; c < 3; ++c)
    seg.world_from_file.translation[c] = in.ParseDouble(tokens[c], "translation");
  return node_count;
}

// The node and element loops run once per line of a 230k-polygon scan: a line is scanned in
// place (LineScanner), and field names (`field()`) are built only to throw.
// One node line token by token (the slow path, which names what is wrong).
template <typename Field>
void ReadNodeTokens(TextReader& in, const Field& field, std::vector<std::string_view>& tokens,
                    long long& number, Eigen::Vector3d& p) {
  in.TokensInto(tokens);
  if (tokens.size() != 4) {
    in.Fail(field(), "expected 4 values, got " + std::to_string(tokens.size()));
  }
  number = FastInt(in, tokens[0], [] { return std::string("node number"); });
  if (number < 1 || number > kMaxCount) in.Fail("node number", "expected a node number >= 1");
  for (int c = 0; c < 3; ++c) {
    p[c] = FastDouble(in, tokens[c + 1],
                      [&] { return "node " + std::to_string(number) + " " + "xyz"[c]; });
  }
}

// The file line of each node, for the duplicate-number message. Nodes usually sit on
// consecutive lines, so a table is only kept from the first blank line on.
class NodeLines {
 public:
  void Add(int line) {
    if (count_ == 0) first_ = line;
    if (lines_.empty() && line == first_ + count_) {
      ++count_;
      return;
    }
    if (lines_.empty()) {
      for (int i = 0; i < count_; ++i) lines_.push_back(first_ + i);
    }
    lines_.push_back(line);
    ++count_;
  }
  int operator[](long long i) const {
    return lines_.empty() ? first_ + static_cast<int>(i) : lines_[i];
  }

 private:
  int first_ = 0;
  int count_ = 0;
  std::vector<int> lines_;  // empty while the lines are consecutive
};

// `node_count` node lines into `mesh`; returns the line of each node.
NodeLines ReadNodes(TextReader& in, long long node_count, Mesh& mesh) {
  std::vector<std::string_view> tokens;
  mesh.nodes.reserve(node_count);
  mesh.node_numbers.reserve(node_count);
  NodeLines node_line;
  for (long long i = 0; i < node_count; ++i) {
    const auto field = [&] {
      return "node line " + std::to_string(i + 1) + " of " + std::to_string(node_count) +
             " (number x y z)";
    };
    if (!in.NextNonBlankLine()) {
      throw Error(ErrorLocation{in.name(), in.line_number() + 1, field()},
                  "unexpected end of file, expected " + field());
    }
    long long number = 0;
    Eigen::Vector3d p;
    LineScanner scan(in.line());
    if (!(scan.Int(number) && number >= 1 && number <= kMaxCount && scan.Double(p[0]) &&
          scan.Double(p[1]) && scan.Double(p[2]) && scan.AtEnd())) {
      ReadNodeTokens(in, field, tokens, number, p);
    }
    node_line.Add(in.line_number());
    mesh.nodes.push_back(p);
    mesh.node_numbers.push_back(static_cast<int>(number));
  }
  return node_line;
}

// Node number -> index: none when the numbers are 1..n in order (the usual file), a dense
// table when they are nearly so, else a hash map. Throws on a repeated number.
class NodeIndex {
 public:
  NodeIndex(const TextReader& in, const Mesh& mesh, const NodeLines& node_line) {
    const long long node_count = static_cast<long long>(mesh.node_numbers.size());
    sequential_ = true;
    for (long long i = 0; i < node_count; ++i) {
      sequential_ = sequential_ && mesh.node_numbers[i] == i + 1;
      max_number_ = std::max<long long>(max_number_, mesh.node_numbers[i]);
    }
    if (sequential_) return;
    dense_ = max_number_ <= 4 * node_count + 1024;
    dense_index_.assign(dense_ ? max_number_ + 1 : 0, -1);
    if (!dense_) sparse_index_.reserve(node_count);
    for (long long i = 0; i < node_count; ++i) {
      const long long number = mesh.node_numbers[i];
      const bool fresh = dense_ ? dense_index_[number] < 0
                                : sparse_index_.emplace(number, static_cast<int>(i)).second;
      if (!fresh) {
        const int first = dense_ ? dense_index_[number] : sparse_index_[number];
        throw Error(ErrorLocation{in.name(), node_line[i], "node " + std::to_string(number)},
                    "duplicate node number (first defined on line " +
                        std::to_string(node_line[first]) + ")");
      }
      if (dense_) dense_index_[number] = static_cast<int>(i);
    }
  }

  // The index of node `number`, or -1.
  int operator()(long long number) const {
    if (sequential_)
      return number >= 1 && number <= max_number_ ? static_cast<int>(number - 1) : -1;
    if (dense_) return number >= 0 && number <= max_number_ ? dense_index_[number] : -1;
    const auto it = sparse_index_.find(number);
    return it == sparse_index_.end() ? -1 : it->second;
  }

 private:
  long long max_number_ = 0;
  bool sequential_ = false;  // numbers 1..n in order: the index is the number - 1
  bool dense_ = true;
  std::vector<int> dense_index_;
  std::unordered_map<long long, int> sparse_index_;
};

// The misc line; returns its element count.
long long ReadMisc(TextReader& in, BodySegment& seg) {
  in.RequireLine("misc line (5 integers, the 3rd the element count)");
  const auto tokens = in.RequireTokens(5, "misc line (5 integers, the 3rd the element count)");
  for (int k = 0; k < 5; ++k) {
    seg.misc[k] = IntField(in, tokens[k], "misc value " + std::to_string(k + 1));
  }
  const long long element_count = seg.misc[2];
  if (element_count <= 0)
    in.Fail("element count", "expected a positive element count (empty mesh)");
  if (element_count > kMaxCount) in.Fail("element count", "element count is implausibly large");
  return element_count;
}

// The polygon of an element whose numbers are read: its node numbers resolved through
// `index`, a triangle when n3 == n4. False when a node is not defined or is repeated
// (MakeElement names which).
bool FillElement(int number, int material, const long long (&numbers)[4], const NodeIndex& index,
                 Polygon& p) {
  p.number = number;
  p.material = material;
  for (int k = 0; k < 4; ++k) {
    p.nodes[k] = index(numbers[k]);
    if (p.nodes[k] < 0) return false;
  }
  // A triangle repeats its third node as the fourth; any other repeat is degenerate.
  p.size = numbers[2] == numbers[3] ? 3 : 4;
  for (int a = 0; a < p.size; ++a) {
    for (int b = a + 1; b < p.size; ++b) {
      if (numbers[a] == numbers[b]) return false;
    }
  }
  return true;
}

// As FillElement, throwing what is wrong.
Polygon MakeElement(const TextReader& in, int number, int material, const long long (&numbers)[4],
                    const NodeIndex& index) {
  Polygon p;
  if (FillElement(number, material, numbers, index, p)) return p;
  const auto element = [&] { return "element " + std::to_string(number); };
  for (int k = 0; k < 4; ++k) {
    if (index(numbers[k]) < 0) {
      in.Fail(element() + " node " + std::to_string(k + 1),
              "refers to node " + std::to_string(numbers[k]) + ", which the file does not define");
    }
  }
  for (int a = 0; a < p.size; ++a) {
    for (int b = a + 1; b < p.size; ++b) {
      if (numbers[a] == numbers[b]) {
        in.Fail(element(), "repeats node " + std::to_string(numbers[a]) +
                               " (only n3 == n4 is allowed, marking a triangle)");
      }
    }
  }
  return p;
}

// One element line token by token (the slow path, which names a bad token).
Polygon ReadElementTokens(const TextReader& in, const std::vector<std::string_view>& tokens,
                          const NodeIndex& index) {
  const int number = static_cast<int>(FastInt(
      in, tokens[0], [] { return std::string("element number"); }, true));
  const auto element = [&] { return "element " + std::to_string(number); };
  const int material = static_cast<int>(FastInt(
      in, tokens[1], [&] { return element() + " material"; }, true));
  long long numbers[4] = {};
  for (int k = 0; k < 4; ++k) {
    numbers[k] =
        FastInt(in, tokens[k + 2], [&] { return element() + " node " + std::to_string(k + 1); });
    // A node the file does not define is named before the next token is read.
    if (index(numbers[k]) < 0) break;
  }
  return MakeElement(in, number, material, numbers, index);
}

// The next element line: scanned in place, or token by token when anything looks unusual.
template <typename Field>
Polygon ReadElement(TextReader& in, const Field& field, std::vector<std::string_view>& tokens,
                    const NodeIndex& index) {
  if (!in.NextNonBlankLine()) {
    throw Error(ErrorLocation{in.name(), in.line_number() + 1, field()},
                "unexpected end of file, expected " + field());
  }
  long long values[6];
  LineScanner scan(in.line());
  bool scanned = true;
  for (int k = 0; k < 6 && scanned; ++k) scanned = scan.Int(values[k]);
  const auto fits_int = [](long long v) {
    return v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max();
  };
  if (scanned && scan.AtEnd() && fits_int(values[0]) && fits_int(values[1])) {
    const long long numbers[4] = {values[2], values[3], values[4], values[5]};
    return MakeElement(in, static_cast<int>(values[0]), static_cast<int>(values[1]), numbers,
                       index);
  }
  in.TokensInto(tokens);
  if (tokens.size() != 6) {
    in.Fail(field(), "expected 6 values, got " + std::to_string(tokens.size()));
  }
  return ReadElementTokens(in, tokens, index);
}

// The records of a segment file (SPEC 4.1) line by line: what ParseSegment falls back to, so
// every message comes from here.
BodySegment ParseSegmentLineByLine(TextReader in) {
  BodySegment seg;
  const long long node_count = ReadHeader(in, seg);
  const NodeLines node_line = ReadNodes(in, node_count, seg.mesh);
  const NodeIndex index(in, seg.mesh, node_line);
  const long long element_count = ReadMisc(in, seg);
  std::vector<std::string_view> tokens;
  seg.mesh.polygons.reserve(element_count);
  for (long long e = 0; e < element_count; ++e) {
    const auto field = [&] {
      return "element line " + std::to_string(e + 1) + " of " + std::to_string(element_count) +
             " (number material n1 n2 n3 n4)";
    };
    seg.mesh.polygons.push_back(ReadElement(in, field, tokens, index));
  }
  if (in.NextNonBlankLine()) {
    in.Fail("end of file", "unexpected content after the " + std::to_string(element_count) +
                               " elements the misc line announced");
  }
  return seg;
}

// The records after the header read in place in the text, in one pass: no line's end is
// searched for before the line is scanned. Blank lines count as TextReader counts them.
class RecordCursor {
 public:
  RecordCursor(const char* begin, const char* end, int line_number)
      : p_(begin), end_(end), line_number_(line_number) {}

  // Skips blank lines to the next record, whose line is then line_number(); false at the end.
  bool Next() {
    for (;;) {
      while (p_ != end_ && IsBlank(*p_)) ++p_;
      if (p_ == end_) return false;
      ++line_number_;
      if (*p_ != '\n') return true;
      ++p_;
    }
  }
  LineScanner Scan() const { return LineScanner(p_, end_); }
  // After a record scanned to its AtEnd(): past its '\n'.
  void Finish(const LineScanner& scan) {
    p_ = scan.position();
    if (p_ != end_) ++p_;
  }
  int line_number() const { return line_number_; }

 private:
  const char* p_;
  const char* end_;
  int line_number_;
};

// A record of `count` plain integers that fit an int, alone on its line.
bool ScanInts(RecordCursor& cursor, int count, long long* values) {
  if (!cursor.Next()) return false;
  LineScanner scan = cursor.Scan();
  for (int k = 0; k < count; ++k) {
    if (!scan.Int(values[k]) || values[k] < std::numeric_limits<int>::min() ||
        values[k] > std::numeric_limits<int>::max()) {
      return false;
    }
  }
  if (!scan.AtEnd()) return false;
  cursor.Finish(scan);
  return true;
}

// The nodes, misc line and elements after the header (`in` is there) in one pass over the
// text. False on anything the line-by-line path might read otherwise or refuse (a '+', an odd
// token, a bad count or reference, content after the elements): the caller then reads the file
// that way. A repeated node number throws here as it does there (same lines, same message).
bool ReadRecordsInOnePass(const TextReader& in, const char* begin, const char* end,
                          long long node_count, BodySegment& seg) {
  RecordCursor cursor(begin, end, in.line_number());
  Mesh& mesh = seg.mesh;
  mesh.nodes.reserve(node_count);
  mesh.node_numbers.reserve(node_count);
  NodeLines node_line;
  for (long long i = 0; i < node_count; ++i) {
    if (!cursor.Next()) return false;
    LineScanner scan = cursor.Scan();
    long long number = 0;
    Eigen::Vector3d p;
    if (!(scan.Int(number) && number >= 1 && number <= kMaxCount && scan.Double(p[0]) &&
          scan.Double(p[1]) && scan.Double(p[2]) && scan.AtEnd())) {
      return false;
    }
    cursor.Finish(scan);
    node_line.Add(cursor.line_number());
    mesh.nodes.push_back(p);
    mesh.node_numbers.push_back(static_cast<int>(number));
  }
  const NodeIndex index(in, mesh, node_line);
  long long misc[5];
  if (!ScanInts(cursor, 5, misc) || misc[2] <= 0 || misc[2] > kMaxCount) return false;
  for (int k = 0; k < 5; ++k) seg.misc[k] = static_cast<int>(misc[k]);
  mesh.polygons.reserve(misc[2]);
  for (long long e = 0; e < misc[2]; ++e) {
    long long values[6];
    if (!cursor.Next()) return false;
    LineScanner scan = cursor.Scan();
    for (int k = 0; k < 6; ++k) {
      if (!scan.Int(values[k])) return false;
    }
    if (!scan.AtEnd()) return false;
    cursor.Finish(scan);
    const auto fits_int = [](long long v) {
      return v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max();
    };
    const long long numbers[4] = {values[2], values[3], values[4], values[5]};
    Polygon polygon;
    if (!fits_int(values[0]) || !fits_int(values[1]) ||
        !FillElement(static_cast<int>(values[0]), static_cast<int>(values[1]), numbers, index,
                     polygon)) {
      return false;
    }
    mesh.polygons.push_back(polygon);
  }
  return !cursor.Next();
}

// The records of a segment file (SPEC 4.1), from a mapped file or a string: the header line by
// line, the rest in one pass, or line by line again from the start when that pass declines.
BodySegment ParseSegment(const std::string& name, const MappedText& text) {
  TextReader in = TextReader::FromMapped(name, text);
  BodySegment seg;
  const long long node_count = ReadHeader(in, seg);
  // The translation line is a view into the text: the records start after its '\n'.
  const char* const end = text.text.data() + text.text.size();
  const char* begin = in.line().data() + in.line().size();
  const void* newline = std::memchr(begin, '\n', static_cast<std::size_t>(end - begin));
  begin = newline == nullptr ? end : static_cast<const char*>(newline) + 1;
  if (ReadRecordsInOnePass(in, begin, end, node_count, seg)) return seg;
  seg = BodySegment();  // its arrays reserved for the counts are released before the re-read
  return ParseSegmentLineByLine(TextReader::FromMapped(name, text));
}

}  // namespace

BodySegment ParseSegmentFile(const std::string& name, std::string text) {
  return ParseSegment(name, OwnedText(std::move(text)));
}

BodySegment ReadSegmentFile(const std::string& path) {
  return ParseSegment(path, MapTextFile(path));
}

std::string FormatSegmentFile(const BodySegment& seg) {
  std::string out;
  const Mesh& mesh = seg.mesh;
  out.reserve(64 * (mesh.nodes.size() + mesh.polygons.size()) + 256);
  out += seg.title + "\n";
  out += std::to_string(mesh.nodes.size()) + Padded(seg.control_points[0], 10) +
         Padded(seg.control_points[1], 10) + Padded(seg.control_points[2], 10) + "\n";
  for (int r = 0; r < 3; ++r) {
    out += ShortestDecimal(seg.world_from_file.linear(r, 0)) + "  " +
           ShortestDecimal(seg.world_from_file.linear(r, 1)) + "  " +
           ShortestDecimal(seg.world_from_file.linear(r, 2)) + "\n";
  }
  out += ShortestDecimal(seg.world_from_file.translation[0]) + "  " +
         ShortestDecimal(seg.world_from_file.translation[1]) + "  " +
         ShortestDecimal(seg.world_from_file.translation[2]) + "\n";
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    out += std::to_string(mesh.NumberOf(static_cast<int>(i)));
    for (int c = 0; c < 3; ++c) out += Fixed(mesh.nodes[i][c], 16, 8);
    out += "\n";
  }
  std::array<int, 5> misc = seg.misc;
  if (misc == std::array<int, 5>{}) misc = {1, 5, 0, 4, 1};
  misc[2] = static_cast<int>(mesh.polygons.size());
  out += std::to_string(misc[0]);
  for (int k = 1; k < 5; ++k) out += Padded(misc[k], 10);
  out += "\n";
  for (std::size_t e = 0; e < mesh.polygons.size(); ++e) {
    const Polygon& p = mesh.polygons[e];
    out +=
        std::to_string(p.number > 0 ? p.number : static_cast<int>(e) + 1) + Padded(p.material, 10);
    for (int k = 0; k < 4; ++k) {
      const int index = k < p.size ? p.nodes[k] : p.nodes[p.size - 1];
      out += Padded(mesh.NumberOf(index), 10);
    }
    out += "\n";
  }
  return out;
}

void WriteSegmentFile(const std::string& path, const BodySegment& segment) {
  WriteStringAtomically(path, FormatSegmentFile(segment));
}

}  // namespace mannequin
