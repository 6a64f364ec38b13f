#include "io/mocap/bvh_reader.h"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <unordered_set>

#include "io/mocap/read_warnings.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

struct Token {
  std::string_view text;
  int line = 0;
  int column = 0;  // characters from the start of the line (a tab counts one)
};

// Splits at any whitespace (blanks, tabs, CR of CRLF files), keeping each token's line.
std::vector<Token> Tokenize(std::string_view text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t line_start = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      line_start = i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      tokens.push_back({text.substr(start, i - start), line, static_cast<int>(start - line_start)});
    }
  }
  return tokens;
}

enum class Channel { kXpos, kYpos, kZpos, kXrot, kYrot, kZrot };

struct Joint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<Channel> channels;
  int first_channel = 0;
};

// A ROOT, JOINT or End Site block being read: where its keyword stands, so that an unbalanced
// brace is reported at the opening of the block that lacks its '}'.
struct OpenBlock {
  int joint;  // index into joints_ (End Sites included)
  int line;   // line of the ROOT / JOINT / End keyword
  int column;
};

class Parser {
 public:
  Parser(const std::string& name, std::string_view text, std::vector<std::string>* warnings)
      : name_(name), tokens_(Tokenize(text)), warnings_(warnings) {}

  MocapRecording Parse(const BvhReadOptions& options) {
    Expect("HIERARCHY", "file start");
    if (!AtWord("ROOT")) Fail("hierarchy", "expected ROOT");
    while (AtWord("ROOT")) ParseJoint(-1);
    if (joints_.empty()) Fail("hierarchy", "no joints");
    Expect("MOTION", "motion section");
    const Token& frames_keyword = tokens_[pos_ < tokens_.size() ? pos_ : tokens_.size() - 1];
    Expect("Frames:", "frame count");
    const Token& count_token = Next("frame count");
    const long long declared = ParseInteger(count_token.text, Where(count_token, "frame count"));
    if (declared < 0) FailAt(count_token, "frame count", "must not be negative");
    if (declared > std::numeric_limits<int>::max()) {
      FailAt(count_token, "frame count",
             "frame count " + std::to_string(declared) + " is too large");
    }
    const double rate_hz = ReadRate(options, frames_keyword);
    const std::vector<std::size_t> frame_lines = FrameLines(declared, count_token);

    MocapRecording rec;
    rec.format = "bvh";
    rec.source = name_;
    rec.rate_hz = rate_hz;
    rec.units = options.units;
    rec.metres_per_unit = options.metres_per_unit;
    rec.labels = labels_;
    for (const Joint& joint : joints_) rec.parents.push_back(joint.parent);
    rec.Allocate(static_cast<int>(frame_lines.size()));
    rec.orientations.assign(rec.positions.size(), Eigen::Quaterniond::Identity());
    ComposeFrames(frame_lines, rec);
    return rec;
  }

 private:
  // 1 / Frame Time, or options.rate_hz when given (it overrides). A Frame Time of 0 or a
  // missing one is an error unless the rate is given.
  double ReadRate(const BvhReadOptions& options, const Token& frames_keyword) {
    double frame_time = 0.0;
    int line = frames_keyword.line;
    if (AtWord("Frame") && pos_ + 1 < tokens_.size() && tokens_[pos_ + 1].text == "Time:") {
      pos_ += 2;
      const Token& time_token = Next("frame time");
      line = time_token.line;
      frame_time = ParseFiniteDouble(time_token.text, Where(time_token, "frame time"));
      if (frame_time < 0.0) FailAt(time_token, "frame time", "must be positive seconds");
    }
    if (options.rate_hz > 0.0) return options.rate_hz;
    if (!(frame_time > 0.0)) {
      throw Error(ErrorLocation{name_, line, "frame time"},
                  frame_time == 0.0 && line != frames_keyword.line
                      ? "Frame Time is 0, so the frame rate is unknown: give it with --fps"
                      : "no 'Frame Time:' line, so the frame rate is unknown: give it with --fps");
    }
    return 1.0 / frame_time;
  }

  // The first token of each frame line to read: one frame per line, each with one value per
  // channel. More lines than declared: the declared count is read; fewer: those present are;
  // both warn with the two numbers.
  std::vector<std::size_t> FrameLines(long long declared, const Token& count_token) {
    const std::size_t channels = static_cast<std::size_t>(channel_count_);
    if (channels == 0 && declared > 0 && pos_ < tokens_.size()) {
      Fail("motion data", "the hierarchy has no channels");
    }
    std::vector<std::size_t> lines;
    long long present = 0;
    std::size_t i = pos_;
    while (i < tokens_.size()) {
      const std::size_t start = i;
      const int line = tokens_[i].line;
      while (i < tokens_.size() && tokens_[i].line == line) ++i;
      if (present < declared) {
        if (i - start != channels) {
          throw Error(ErrorLocation{name_, line, "frame " + std::to_string(present)},
                      "expected " + std::to_string(channels) +
                          " values (one per channel of the hierarchy), found " +
                          std::to_string(i - start));
        }
        lines.push_back(start);
      }
      ++present;
    }
    if (present != declared) {
      AddReadWarning(warnings_, Where(count_token, "frame count"),
                     "declares Frames: " + std::to_string(declared) + " but holds " +
                         std::to_string(present) + " frame lines; read " +
                         std::to_string(lines.size()) + " frames");
    }
    return lines;
  }

  void ComposeFrames(const std::vector<std::size_t>& frame_lines, MocapRecording& rec) const {
    const std::size_t channels = static_cast<std::size_t>(channel_count_);
    std::vector<double> values(channels);
    std::vector<Eigen::Vector3d> joint_position(joints_.size());
    std::vector<Eigen::Matrix3d> joint_rotation(joints_.size());
    for (std::size_t f = 0; f < frame_lines.size(); ++f) {
      for (std::size_t c = 0; c < channels; ++c) {
        const Token& t = tokens_[frame_lines[f] + c];
        if (!TryParseFiniteDouble(t.text, &values[c])) {
          ParseFiniteDouble(
              t.text, Where(t, "frame " + std::to_string(f) + " channel " + std::to_string(c + 1)));
        }
      }
      for (std::size_t j = 0; j < joints_.size(); ++j) {
        const Joint& joint = joints_[j];
        Eigen::Vector3d translation = joint.offset;
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        for (std::size_t k = 0; k < joint.channels.size(); ++k) {
          const double v = values[joint.first_channel + k];
          const double radians = v * std::numbers::pi / 180.0;
          switch (joint.channels[k]) {
            // A position channel is the joint's translation from its parent in place of
            // that OFFSET component (Blender's and Assimp's importers): files repeat the
            // OFFSET in the channels, or set a root OFFSET beside absolute positions.
            case Channel::kXpos:
              translation.x() = v;
              break;
            case Channel::kYpos:
              translation.y() = v;
              break;
            case Channel::kZpos:
              translation.z() = v;
              break;
            case Channel::kXrot:
              rotation = rotation * Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitX());
              break;
            case Channel::kYrot:
              rotation = rotation * Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitY());
              break;
            case Channel::kZrot:
              rotation = rotation * Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitZ());
              break;
          }
        }
        if (joint.parent < 0) {
          joint_position[j] = translation;
          joint_rotation[j] = rotation;
        } else {
          joint_position[j] =
              joint_position[joint.parent] + joint_rotation[joint.parent] * translation;
          joint_rotation[j] = joint_rotation[joint.parent] * rotation;
        }
        const std::size_t i = rec.Index(static_cast<int>(f), static_cast<int>(j));
        rec.positions[i] = joint_position[j];
        rec.orientations[i] = Eigen::Quaterniond(joint_rotation[j]);
      }
    }
  }

  int LastLine() const { return tokens_.empty() ? 1 : tokens_.back().line; }

  ErrorLocation Where(const Token& t, const std::string& field) const {
    return ErrorLocation{name_, t.line, field};
  }
  [[noreturn]] void FailAt(const Token& t, const std::string& field,
                           const std::string& what) const {
    throw Error(Where(t, field), what);
  }
  std::string Found() const {
    return pos_ < tokens_.size() ? "found '" + std::string(tokens_[pos_].text.substr(0, 40)) + "'"
                                 : "found the end of the file";
  }
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    const int line = pos_ < tokens_.size() ? tokens_[pos_].line : LastLine();
    throw Error(ErrorLocation{name_, line, field}, what + ", " + Found());
  }
  bool AtWord(std::string_view word) const {
    return pos_ < tokens_.size() && tokens_[pos_].text == word;
  }
  const Token& Next(const std::string& field) {
    if (pos_ >= tokens_.size()) Fail(field, "unexpected end of file");
    return tokens_[pos_++];
  }
  void Expect(std::string_view word, const std::string& field) {
    if (!AtWord(word)) Fail(field, "expected '" + std::string(word) + "'");
    ++pos_;
  }
  Eigen::Vector3d ParseOffset(const std::string& field) {
    Expect("OFFSET", field);
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      const Token& t = Next(field);
      v[k] = ParseFiniteDouble(t.text, Where(t, field));
    }
    return v;
  }
  std::string BlockName(const OpenBlock& block) const {
    const Joint& joint = joints_[block.joint];
    return joint.first_channel < 0 ? "End Site of joint '" + joints_[joint.parent].name + "'"
                                   : "joint '" + joint.name + "'";
  }

  // The '{' after a keyword; its absence is reported at the keyword's line (the opening).
  void ExpectOpeningBrace(const Token& keyword, const std::string& what) {
    if (AtWord("{")) {
      ++pos_;
      return;
    }
    throw Error(Where(keyword, what), "expected '{' to open its block, " + Found());
  }

  // A joint's name: the rest of its keyword's line up to '{' (names may hold spaces).
  std::string JointName(const Token& keyword) {
    std::string name;
    while (pos_ < tokens_.size() && tokens_[pos_].line == keyword.line && !AtWord("{")) {
      if (!name.empty()) name += ' ';
      name += tokens_[pos_++].text;
    }
    if (name.empty()) FailAt(keyword, "joint name", "missing joint name");
    return name;
  }

  // A hierarchy that ends (MOTION, the end of the file, a stray word) with blocks still open
  // lacks a '}': named at the opening of the block that lacks it. When the file is indented,
  // that is the first block closed by a '}' aligned with an enclosing block's keyword instead
  // of its own; otherwise the innermost block left open.
  [[noreturn]] void FailUnclosed(const std::vector<OpenBlock>& stack) const {
    const OpenBlock& culprit = misaligned_close_ ? *misaligned_close_ : stack.back();
    throw Error(ErrorLocation{name_, culprit.line, BlockName(culprit)},
                "the block opened here is not closed: " + std::to_string(stack.size()) +
                    " '}' missing when the hierarchy ends at line " +
                    std::to_string(pos_ < tokens_.size() ? tokens_[pos_].line : LastLine()) + " (" +
                    Found() + ")");
  }

  // ROOT/JOINT name { OFFSET CHANNELS children } with an explicit stack: a deeply nested
  // (e.g. fuzzed) file cannot overflow the call stack.
  void ParseJoint(int parent) {
    std::vector<OpenBlock> stack;
    auto open_joint = [&](int parent_joint) {
      const Token& keyword = tokens_[pos_++];  // ROOT or JOINT
      Joint joint;
      joint.name = JointName(keyword);
      joint.parent = parent_joint;
      if (!names_.insert(joint.name).second) {
        FailAt(keyword, "joint name", "duplicate name '" + joint.name + "'");
      }
      ExpectOpeningBrace(keyword, "joint " + joint.name);
      joint.offset = ParseOffset("joint " + joint.name + " OFFSET");
      Expect("CHANNELS", "joint " + joint.name + " CHANNELS");
      const Token& n_token = Next("channel count");
      const long long n =
          ParseInteger(n_token.text, Where(n_token, "joint " + joint.name + " channel count"));
      if (n < 0 || n > 6)
        FailAt(n_token, "joint " + joint.name + " channel count", "must be 0 to 6");
      for (long long k = 0; k < n; ++k) {
        const Token& c = Next("channel name");
        static constexpr std::array<std::string_view, 6> kNames = {
            "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
        int found = -1;
        for (int m = 0; m < 6; ++m) {
          if (c.text == kNames[m]) found = m;
        }
        if (found < 0) {
          FailAt(c, "joint " + joint.name + " channel",
                 "expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation, "
                 "found '" +
                     std::string(c.text.substr(0, 40)) + "'");
        }
        joint.channels.push_back(static_cast<Channel>(found));
      }
      joint.first_channel = channel_count_;
      channel_count_ += static_cast<int>(n);
      joints_.push_back(joint);
      labels_.push_back(joint.name);
      stack.push_back({static_cast<int>(joints_.size()) - 1, keyword.line, keyword.column});
    };
    open_joint(parent);
    while (!stack.empty()) {
      const OpenBlock current = stack.back();
      const bool in_joint = joints_[current.joint].first_channel >= 0;
      if (AtWord("}")) {
        NoteClosingBrace(stack);
        ++pos_;
        stack.pop_back();
      } else if (AtWord("JOINT") && in_joint) {
        open_joint(current.joint);
      } else if (AtWord("End") && in_joint) {
        const Token& keyword = tokens_[pos_++];
        Expect("Site", "End Site");
        ExpectOpeningBrace(keyword, "End Site of " + joints_[current.joint].name);
        Joint end;
        end.name = joints_[current.joint].name + "_end";
        end.parent = current.joint;
        end.offset = ParseOffset("End Site of " + joints_[current.joint].name);
        end.first_channel = -1;  // marks an End Site (no channels)
        if (!names_.insert(end.name).second) {
          FailAt(keyword, "End Site", "duplicate name '" + end.name + "'");
        }
        joints_.push_back(end);
        labels_.push_back(end.name);
        stack.push_back({static_cast<int>(joints_.size()) - 1, keyword.line, keyword.column});
      } else if (AtWord("MOTION") || AtWord("ROOT") || pos_ >= tokens_.size()) {
        FailUnclosed(stack);
      } else {
        Fail(BlockName(current), in_joint ? "expected JOINT, End Site or '}'" : "expected '}'");
      }
    }
    // End Sites carry no channels: their first channel marks them only while reading.
    for (Joint& joint : joints_) joint.first_channel = std::max(joint.first_channel, 0);
  }

  // Remembers the first block whose '}' stands in an enclosing block's keyword column rather
  // than its own: in an indented file that block is the one missing its '}'.
  void NoteClosingBrace(const std::vector<OpenBlock>& stack) {
    if (misaligned_close_) return;
    const int column = tokens_[pos_].column;
    const OpenBlock& top = stack.back();
    if (column == top.column) return;
    for (std::size_t k = stack.size() - 1; k-- > 0;) {
      if (stack[k].column == column) {
        misaligned_close_ = top;
        return;
      }
    }
  }

  std::string name_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<std::string>* warnings_;
  std::vector<Joint> joints_;
  std::vector<std::string> labels_;
  std::unordered_set<std::string> names_;
  std::optional<OpenBlock> misaligned_close_;
  int channel_count_ = 0;
};

}  // namespace

MocapRecording ParseBvh(const std::string& name, std::string_view text,
                        const BvhReadOptions& options, std::vector<std::string>* warnings) {
  return Parser(name, text, warnings).Parse(options);
}

MocapRecording ReadBvhFile(const std::string& path, const BvhReadOptions& options,
                           std::vector<std::string>* warnings) {
  return ParseBvh(path, ReadTextFile(path), options, warnings);
}

}  // namespace mannequin
