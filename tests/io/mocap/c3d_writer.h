// A small C3D writer for the tests: Intel, DEC or MIPS byte order, integer or real storage,
// analog words, and header/parameter fields that can be set to odd values on purpose.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "io/mocap/c3d_reader.h"

namespace mannequin::testing {

struct SyntheticC3d {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool real_storage = true;
  double scale = 0.1;  // |POINT:SCALE|; integer coordinates are value / scale
  double rate = 100.0;
  std::string units = "mm";
  std::vector<std::string> labels;
  // frame-major positions and residuals (negative = missing)
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> residuals;
  int frames = 0;
  int analog_words = 0;  // per frame, filled with a recognisable pattern
  int first_frame = 1;
  int header_last_frame = -1;        // -1: first_frame + frames - 1
  int point_frames_parameter = -1;   // -1: frames (stored as int16 bits)
  bool trial_actual_fields = false;  // write TRIAL:ACTUAL_START/END_FIELD
  bool write_point_scale = true;
  std::string label_prefix;  // written as SUBJECTS:LABEL_PREFIXES when not empty
};

class C3dBytes {
 public:
  explicit C3dBytes(C3dProcessor p) : p_(p) {}
  void U8(int v) { out.push_back(static_cast<char>(v & 0xff)); }
  void U16(int v) {
    const auto u = static_cast<std::uint16_t>(v);
    if (p_ == C3dProcessor::kMips) {
      U8(u >> 8);
      U8(u);
    } else {
      U8(u);
      U8(u >> 8);
    }
  }
  void F32(double value) {
    float f = static_cast<float>(value);
    if (p_ == C3dProcessor::kDec) f *= 4.0f;  // VAX F = IEEE / 4 after the word swap
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    if (p_ == C3dProcessor::kMips) {
      U8(bits >> 24), U8(bits >> 16), U8(bits >> 8), U8(bits);
    } else if (p_ == C3dProcessor::kDec) {
      if (value == 0.0) bits = 0;
      U8(bits >> 16), U8(bits >> 24), U8(bits), U8(bits >> 8);
    } else {
      U8(bits), U8(bits >> 8), U8(bits >> 16), U8(bits >> 24);
    }
  }
  void Text(const std::string& s) { out += s; }
  void PadTo(std::size_t size) { out.resize(size, '\0'); }
  std::string out;

 private:
  C3dProcessor p_;
};

inline std::string WriteSyntheticC3d(const SyntheticC3d& c) {
  const C3dProcessor p = c.processor;
  // Parameter section.
  C3dBytes params(p);
  auto group = [&](const std::string& name, int id) {
    params.U8(static_cast<int>(name.size()));
    params.U8(-id);
    params.Text(name);
    params.U16(3);  // offset word + description length byte
    params.U8(0);
  };
  auto parameter = [&](const std::string& name, int id, int type, std::vector<int> dims,
                       const std::function<void(C3dBytes&)>& data) {
    C3dBytes body(p);
    body.U8(type);
    body.U8(static_cast<int>(dims.size()));
    for (int d : dims) body.U8(d);
    data(body);
    body.U8(0);  // description length
    params.U8(static_cast<int>(name.size()));
    params.U8(id);
    params.Text(name);
    params.U16(static_cast<int>(body.out.size()) + 2);
    params.Text(body.out);
  };
  const int points = static_cast<int>(c.labels.size());
  group("POINT", 1);
  parameter("USED", 1, 2, {}, [&](C3dBytes& b) { b.U16(points); });
  parameter("FRAMES", 1, 2, {}, [&](C3dBytes& b) {
    b.U16(c.point_frames_parameter >= 0 ? c.point_frames_parameter : c.frames);
  });
  const double signed_scale = c.real_storage ? -c.scale : c.scale;
  if (c.write_point_scale) parameter("SCALE", 1, 4, {}, [&](C3dBytes& b) { b.F32(signed_scale); });
  parameter("RATE", 1, 4, {}, [&](C3dBytes& b) { b.F32(c.rate); });
  parameter("UNITS", 1, -1, {static_cast<int>(c.units.size())},
            [&](C3dBytes& b) { b.Text(c.units); });
  for (int start = 0, k = 1; start < points; start += 255, ++k) {
    const int count = std::min(255, points - start);
    const std::string name = k == 1 ? "LABELS" : "LABELS" + std::to_string(k);
    std::size_t width = 8;
    for (const std::string& label : c.labels) width = std::max(width, label.size());
    parameter(name, 1, -1, {static_cast<int>(width), count}, [&](C3dBytes& b) {
      for (int i = start; i < start + count; ++i) {
        std::string label = c.labels[i];
        label.resize(width, ' ');
        b.Text(label);
      }
    });
  }
  if (!c.label_prefix.empty()) {
    group("SUBJECTS", 3);
    parameter("LABEL_PREFIXES", 3, -1, {static_cast<int>(c.label_prefix.size()), 1},
              [&](C3dBytes& b) { b.Text(c.label_prefix); });
  }
  if (c.trial_actual_fields) {
    group("TRIAL", 2);
    const int last = c.first_frame + c.frames - 1;
    parameter("ACTUAL_START_FIELD", 2, 2, {2},
              [&](C3dBytes& b) { b.U16(c.first_frame & 0xffff), b.U16(c.first_frame >> 16); });
    parameter("ACTUAL_END_FIELD", 2, 2, {2},
              [&](C3dBytes& b) { b.U16(last & 0xffff), b.U16(last >> 16); });
  }
  params.U8(0), params.U8(0);
  const int param_blocks = static_cast<int>((params.out.size() + 4 + 511) / 512);
  const int data_start = 2 + param_blocks;

  C3dBytes file(p);
  file.U8(2), file.U8(0x50);
  file.U16(points);
  file.U16(c.analog_words);
  file.U16(c.first_frame);
  file.U16(c.header_last_frame >= 0 ? c.header_last_frame : c.first_frame + c.frames - 1);
  file.U16(0);  // max interpolation gap
  file.F32(signed_scale);
  file.U16(data_start);
  file.U16(c.analog_words > 0 ? 1 : 0);
  file.F32(c.rate);
  file.PadTo(512);
  file.U8(1), file.U8(0x50), file.U8(param_blocks), file.U8(83 + static_cast<int>(p));
  file.Text(params.out);
  file.PadTo(static_cast<std::size_t>(data_start - 1) * 512);
  for (int f = 0; f < c.frames; ++f) {
    for (int i = 0; i < points; ++i) {
      const Eigen::Vector3d& x = c.positions[static_cast<std::size_t>(f) * points + i];
      const double r = c.residuals[static_cast<std::size_t>(f) * points + i];
      if (c.real_storage) {
        for (int k = 0; k < 3; ++k) file.F32(x[k]);
        file.F32(r);
      } else {
        for (int k = 0; k < 3; ++k) file.U16(static_cast<int>(std::lround(x[k] / c.scale)));
        file.U16(r < 0 ? -1 : static_cast<int>(r));
      }
    }
    for (int a = 0; a < c.analog_words; ++a) {
      if (c.real_storage) {
        file.F32(12345.0);
      } else {
        file.U16(0x7abc);
      }
    }
  }
  file.PadTo((file.out.size() + 511) / 512 * 512);
  return file.out;
}

}  // namespace mannequin::testing
