#include "io/mocap/bvh_reader.h"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>

#include "io/text_reader.h"

namespace mannequin {
namespace {

struct Token {
  std::string_view text;
  int line = 0;
};

std::vector<Token> Tokenize(std::string_view text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      tokens.push_back({text.substr(start, i - start), line});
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

class Parser {
 public:
  Parser(const std::string& name, std::string_view text) : name_(name), tokens_(Tokenize(text)) {}

  MocapRecording Parse(const BvhReadOptions& options) {
    Expect("HIERARCHY", "file start");
    if (!AtWord("ROOT")) Fail("hierarchy", "expected ROOT");
    while (AtWord("ROOT")) ParseJoint(-1);
    if (joints_.empty()) Fail("hierarchy", "no joints");
    Expect("MOTION", "motion section");
    Expect("Frames:", "frame count");
    const Token& count_token = Next("frame count");
    const long long frames = ParseInteger(count_token.text, Where(count_token, "frame count"));
    if (frames < 0) FailAt(count_token, "frame count", "must not be negative");
    Expect("Frame", "frame time");
    Expect("Time:", "frame time");
    const Token& time_token = Next("frame time");
    const double frame_time = ParseFiniteDouble(time_token.text, Where(time_token, "frame time"));
    if (!(frame_time > 0.0)) FailAt(time_token, "frame time", "must be positive seconds");

    const std::size_t available = tokens_.size() - pos_;
    const auto channels = static_cast<std::size_t>(channel_count_);
    // Checked before allocating, so a huge declared count cannot exhaust memory.
    if (channels == 0 && frames > 0) Fail("motion data", "the hierarchy has no channels");
    if (static_cast<unsigned long long>(frames) > available ||
        static_cast<unsigned long long>(frames) * channels != available) {
      const int line = pos_ < tokens_.size() ? tokens_[pos_].line : LastLine();
      throw Error(ErrorLocation{name_, line, "motion data"},
                  "expected " + std::to_string(frames) + " frames x " +
                      std::to_string(channel_count_) +
                      " channels = " + std::to_string(frames * static_cast<long long>(channels)) +
                      " values, found " + std::to_string(available));
    }

    MocapRecording rec;
    rec.format = "bvh";
    rec.source = name_;
    rec.rate_hz = 1.0 / frame_time;
    rec.units = options.units;
    rec.metres_per_unit = options.metres_per_unit;
    rec.labels = labels_;
    rec.Allocate(static_cast<int>(frames));
    rec.orientations.assign(rec.positions.size(), Eigen::Quaterniond::Identity());

    std::vector<double> values(channels);
    std::vector<Eigen::Vector3d> joint_position(joints_.size());
    std::vector<Eigen::Matrix3d> joint_rotation(joints_.size());
    for (long long f = 0; f < frames; ++f) {
      for (std::size_t c = 0; c < channels; ++c) {
        const Token& t = tokens_[pos_++];
        values[c] = ParseFiniteDouble(
            t.text, Where(t, "frame " + std::to_string(f) + " channel " + std::to_string(c + 1)));
      }
      for (std::size_t j = 0; j < joints_.size(); ++j) {
        const Joint& joint = joints_[j];
        Eigen::Vector3d translation = joint.offset;
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        for (std::size_t k = 0; k < joint.channels.size(); ++k) {
          const double v = values[joint.first_channel + k];
          const double radians = v * M_PI / 180.0;
          switch (joint.channels[k]) {
            case Channel::kXpos:
              translation.x() += v;
              break;
            case Channel::kYpos:
              translation.y() += v;
              break;
            case Channel::kZpos:
              translation.z() += v;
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
    return rec;
  }

 private:
  int LastLine() const { return tokens_.empty() ? 1 : tokens_.back().line; }

  ErrorLocation Where(const Token& t, const std::string& field) const {
    return ErrorLocation{name_, t.line, field};
  }
  [[noreturn]] void FailAt(const Token& t, const std::string& field,
                           const std::string& what) const {
    throw Error(Where(t, field), what);
  }
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    const int line = pos_ < tokens_.size() ? tokens_[pos_].line : LastLine();
    const std::string found =
        pos_ < tokens_.size() ? ", found '" + std::string(tokens_[pos_].text.substr(0, 40)) + "'"
                              : ", found the end of the file";
    throw Error(ErrorLocation{name_, line, field}, what + found);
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

  // ROOT/JOINT name { OFFSET CHANNELS children } with an explicit stack: a deeply nested
  // (e.g. fuzzed) file cannot overflow the call stack.
  void ParseJoint(int parent) {
    struct Open {
      int joint;  // -1 for an End Site
    };
    std::vector<Open> stack;
    auto open_joint = [&](int parent_joint) {
      ++pos_;  // ROOT or JOINT
      const Token& name = Next("joint name");
      if (name.text == "{") FailAt(name, "joint name", "missing joint name");
      Joint joint;
      joint.name = std::string(name.text);
      joint.parent = parent_joint;
      for (const auto& existing : labels_) {
        if (existing == joint.name)
          FailAt(name, "joint name", "duplicate name '" + joint.name + "'");
      }
      Expect("{", "joint " + joint.name);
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
      stack.push_back({static_cast<int>(joints_.size()) - 1});
    };
    open_joint(parent);
    while (!stack.empty()) {
      const int current = stack.back().joint;
      if (AtWord("}")) {
        ++pos_;
        stack.pop_back();
      } else if (AtWord("JOINT") && current >= 0) {
        open_joint(current);
      } else if (AtWord("End") && current >= 0) {
        ++pos_;
        Expect("Site", "End Site");
        Expect("{", "End Site");
        Joint end;
        end.name = joints_[current].name + "_end";
        end.parent = current;
        end.offset = ParseOffset("End Site of " + joints_[current].name);
        end.first_channel = channel_count_;
        for (const auto& existing : labels_) {
          if (existing == end.name) Fail("End Site", "duplicate name '" + end.name + "'");
        }
        joints_.push_back(end);
        labels_.push_back(end.name);
        stack.push_back({-1});
      } else {
        Fail(current >= 0 ? "joint " + joints_[current].name : "End Site",
             current >= 0 ? "expected JOINT, End Site or '}'" : "expected '}'");
      }
    }
  }

  std::string name_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<Joint> joints_;
  std::vector<std::string> labels_;
  int channel_count_ = 0;
};

}  // namespace

MocapRecording ParseBvh(const std::string& name, const std::string& text,
                        const BvhReadOptions& options) {
  return Parser(name, text).Parse(options);
}

MocapRecording ReadBvhFile(const std::string& path, const BvhReadOptions& options) {
  return ParseBvh(path, ReadTextFile(path), options);
}

}  // namespace mannequin
