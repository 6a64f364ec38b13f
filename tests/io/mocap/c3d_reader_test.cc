#include "io/mocap/c3d_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <set>

#include "core/error.h"
#include "io/mocap/mocap_file.h"
#include "tests/io/mocap/c3d_writer.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::testing::HasSubstr;
using testing::SyntheticC3d;
using testing::WriteSyntheticC3d;

// Three points over four frames; point B is missing in frame 2.
SyntheticC3d SmallC3d(C3dProcessor processor, bool real) {
  SyntheticC3d c;
  c.processor = processor;
  c.real_storage = real;
  c.scale = 0.5;
  c.labels = {"A", "B", "LONGNAME"};
  c.frames = 4;
  for (int f = 0; f < c.frames; ++f) {
    for (int i = 0; i < 3; ++i) {
      // Multiples of the scale so integer storage is exact too.
      c.positions.push_back(Eigen::Vector3d(100.5 * (i + 1) + f, -20.0 * f - i, 1500.0 + 0.5 * i));
      c.residuals.push_back(f == 2 && i == 1 ? -1.0 : 1.0);
    }
  }
  c.analog_words = 6;
  return c;
}

struct StorageCase {
  C3dProcessor processor;
  bool real;
};

class C3dStorage : public ::testing::TestWithParam<StorageCase> {};

TEST_P(C3dStorage, ReadsBackWhatWasWrittenExactly) {
  const SyntheticC3d c = SmallC3d(GetParam().processor, GetParam().real);
  C3dDetails details;
  const MocapRecording rec = ParseC3d("synthetic.c3d", WriteSyntheticC3d(c), &details);
  EXPECT_EQ(details.processor, c.processor);
  EXPECT_EQ(details.real_storage, c.real_storage);
  EXPECT_EQ(details.analog_words_per_frame, 6);
  EXPECT_EQ(rec.format, "c3d");
  EXPECT_EQ(rec.frame_count, 4);
  EXPECT_DOUBLE_EQ(rec.rate_hz, 100.0);
  EXPECT_EQ(rec.units, "mm");
  EXPECT_DOUBLE_EQ(rec.metres_per_unit, 0.001);
  EXPECT_EQ(rec.labels, (std::vector<std::string>{"A", "B", "LONGNAME"}));
  for (int f = 0; f < 4; ++f) {
    for (int i = 0; i < 3; ++i) {
      const bool missing = f == 2 && i == 1;
      EXPECT_EQ(rec.IsMissing(f, i), missing) << f << " " << i;
      // Every value is exactly representable in float and in int16 * 0.5.
      if (!missing) {
        EXPECT_EQ(rec.At(f, i), c.positions[f * 3 + i]) << f << " " << i;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllProcessors, C3dStorage,
                         ::testing::Values(StorageCase{C3dProcessor::kIntel, true},
                                           StorageCase{C3dProcessor::kIntel, false},
                                           StorageCase{C3dProcessor::kDec, true},
                                           StorageCase{C3dProcessor::kDec, false},
                                           StorageCase{C3dProcessor::kMips, true},
                                           StorageCase{C3dProcessor::kMips, false}));

TEST(C3dReader, DecFloatKnownBitPattern) {
  // VAX F 1.0 is the word 0x4080 then 0x0000, each little-endian: bytes 80 40 00 00.
  SyntheticC3d c = SmallC3d(C3dProcessor::kDec, true);
  std::string bytes = WriteSyntheticC3d(c);
  // Header frame rate (word 11-12) holds 100.0: VAX 100.0 = 0x43C8 0x0000 -> C8 43 00 00.
  EXPECT_EQ(static_cast<unsigned char>(bytes[20]), 0xC8);
  EXPECT_EQ(static_cast<unsigned char>(bytes[21]), 0x43);
  EXPECT_EQ(static_cast<unsigned char>(bytes[22]), 0x00);
  EXPECT_EQ(static_cast<unsigned char>(bytes[23]), 0x00);
  C3dDetails details;
  ParseC3d("dec.c3d", bytes, &details);
  EXPECT_EQ(details.processor, C3dProcessor::kDec);
}

TEST(C3dReader, MoreThan255LabelsUseLabels2) {
  SyntheticC3d c;
  c.frames = 1;
  for (int i = 0; i < 300; ++i) {
    c.labels.push_back("P" + std::to_string(i));
    c.positions.push_back(Eigen::Vector3d(i, 2 * i, 3 * i));
    c.residuals.push_back(0.0);
  }
  const MocapRecording rec = ParseC3d("many.c3d", WriteSyntheticC3d(c));
  ASSERT_EQ(rec.LabelCount(), 300);
  EXPECT_EQ(rec.labels[254], "P254");
  EXPECT_EQ(rec.labels[255], "P255");
  EXPECT_EQ(rec.labels[299], "P299");
  EXPECT_EQ(rec.At(0, 299), Eigen::Vector3d(299, 598, 897));
}

TEST(C3dReader, HeaderFrameOverflowUsesTrialFields) {
  // Header words are 16 bits: a trial past frame 65535 stores 65535 as the last frame and
  // the true range in TRIAL:ACTUAL_*_FIELD (two words each). Use a first frame near the limit.
  SyntheticC3d c = SmallC3d(C3dProcessor::kIntel, true);
  c.analog_words = 0;
  c.first_frame = 65534;
  c.header_last_frame = 65535;  // true last frame 65537 does not fit
  c.trial_actual_fields = true;
  const MocapRecording rec = ParseC3d("long.c3d", WriteSyntheticC3d(c));
  EXPECT_EQ(rec.frame_count, 4);
  EXPECT_EQ(rec.first_frame_number, 65534);
}

// Header and parameter section disagreeing on the frame count: the parameters (POINT:FRAMES)
// are read, with one warning giving both counts.
TEST(C3dReader, HeaderThatDisagreesWithTheParametersWarns) {
  SyntheticC3d c = SmallC3d(C3dProcessor::kIntel, true);
  c.header_last_frame = c.first_frame + 1;  // the header claims 2 of the 4 frames
  std::vector<std::string> warnings;
  const MocapRecording rec = ParseC3d("stale.c3d", WriteSyntheticC3d(c), nullptr, &warnings);
  EXPECT_EQ(rec.frame_count, 4);
  EXPECT_EQ(rec.At(3, 2), c.positions[3 * 3 + 2]);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("make 2 frames but POINT:FRAMES says 4"), std::string::npos)
      << warnings[0];
  warnings.clear();
  ParseC3d("small.c3d", WriteSyntheticC3d(SmallC3d(C3dProcessor::kIntel, true)), nullptr,
           &warnings);
  EXPECT_TRUE(warnings.empty());
}

TEST(C3dReader, MissingPointScaleFallsBackToHeader) {
  SyntheticC3d c = SmallC3d(C3dProcessor::kIntel, false);
  c.write_point_scale = false;
  const MocapRecording rec = ParseC3d("noscale.c3d", WriteSyntheticC3d(c));
  EXPECT_EQ(rec.At(3, 2), c.positions[3 * 3 + 2]);
}

TEST(C3dReader, RejectsMalformedHeaders) {
  const std::string good = WriteSyntheticC3d(SmallC3d(C3dProcessor::kIntel, true));
  auto expect_error = [](const std::string& bytes, const std::string& what) {
    try {
      ParseC3d("bad.c3d", bytes);
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.c3d"), std::string::npos) << e.what();
    }
  };
  expect_error("", "empty");
  expect_error(good.substr(0, 100), "shorter than a header");
  std::string no_key = good;
  no_key[1] = 0x00;
  expect_error(no_key, "no 0x50 key");
  std::string processor = good;
  processor[512 + 3] = 90;
  expect_error(processor, "processor type");
  std::string far_parameters = good;
  far_parameters[0] = static_cast<char>(200);
  expect_error(far_parameters, "parameter block past the end");
  // A header last frame far beyond the data, against POINT:FRAMES 4: the parameters are
  // read (with a warning); without POINT:FRAMES agreeing with the data it is an error.
  std::string huge_frames = good;
  huge_frames[8] = static_cast<char>(0xff), huge_frames[9] = static_cast<char>(0x7f);
  std::vector<std::string> warnings;
  EXPECT_EQ(ParseC3d("bad.c3d", huge_frames, nullptr, &warnings).frame_count, 4);
  EXPECT_EQ(warnings.size(), 1u);
  expect_error(good.substr(0, good.size() - 512), "truncated point data");
}

TEST(C3dReader, NonFiniteCoordinateWithValidResidualIsAGapWithOneWarning) {
  SyntheticC3d c = SmallC3d(C3dProcessor::kIntel, true);
  const int points = static_cast<int>(c.labels.size());
  c.positions[4].x() = std::nan("");                                     // frame 1, point 1
  c.positions[static_cast<std::size_t>(3) * points + 1].z() = INFINITY;  // frame 3, point 1
  std::vector<std::string> warnings;
  const MocapRecording rec = ParseC3d("nan.c3d", WriteSyntheticC3d(c), nullptr, &warnings);
  EXPECT_TRUE(rec.IsMissing(1, 1));
  EXPECT_TRUE(rec.IsMissing(3, 1));
  EXPECT_FALSE(rec.IsMissing(0, 1));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("'" + c.labels[1] + "'"));
  EXPECT_THAT(warnings[0], HasSubstr("2 frame(s) (1..3"));
  c.residuals[4] = -1.0;  // the same NaN in a point marked missing is no warning
  c.positions[static_cast<std::size_t>(3) * points + 1].z() = 0.0;
  warnings.clear();
  EXPECT_TRUE(ParseC3d("nan.c3d", WriteSyntheticC3d(c), nullptr, &warnings).IsMissing(1, 1));
  EXPECT_TRUE(warnings.empty());
}

TEST(C3dReader, DeclaredSubjectPrefixIsDroppedFromLabels) {
  SyntheticC3d c = SmallC3d(C3dProcessor::kIntel, true);
  const std::vector<std::string> plain = c.labels;
  for (std::string& label : c.labels) label = "Jane:" + label;
  c.label_prefix = "Jane:";
  EXPECT_EQ(ParseC3d("prefixed.c3d", WriteSyntheticC3d(c)).labels, plain);
  // A prefix that would make two labels the same is kept, with a warning.
  c.labels[1] = plain[0];
  std::vector<std::string> warnings;
  const MocapRecording kept = ParseC3d("clash.c3d", WriteSyntheticC3d(c), nullptr, &warnings);
  EXPECT_EQ(kept.labels[0], "Jane:" + plain[0]);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("LABEL_PREFIXES"));
  // No declared prefix: the labels stay as written.
  c.label_prefix.clear();
  EXPECT_EQ(ParseC3d("undeclared.c3d", WriteSyntheticC3d(c)).labels[0], "Jane:" + plain[0]);
}

TEST(C3dReader, EveryTruncationAndRandomCorruptionFailsCleanly) {
  // Truncation at every length and random byte changes must give an Error or a recording,
  // never a crash or an out-of-range read (run under ASan in the fuzz build).
  const std::string good = WriteSyntheticC3d(SmallC3d(C3dProcessor::kMips, false));
  for (std::size_t n = 0; n < good.size(); n += 7) {
    try {
      ParseC3d("cut.c3d", good.substr(0, n));
    } catch (const Error&) {
    }
  }
  std::mt19937 random(6);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string bytes = good;
    for (int k = 0; k < 4; ++k) {
      bytes[random() % 1100] = static_cast<char>(random() & 0xff);
    }
    try {
      const MocapRecording rec = ParseC3d("flip.c3d", bytes);
      EXPECT_EQ(rec.positions.size(),
                static_cast<std::size_t>(rec.frame_count) * rec.labels.size());
    } catch (const Error&) {
    }
  }
}

// Real data: Vicon Plug-in Gait files from BTKData (../shared/data/btk, BSD-3). The expected
// header values and coordinates were decoded independently (a separate Python script reading
// the bytes by the C3D specification); the anatomical checks do not depend on any decoder.
TEST(C3dReader, PlugInGaitCalibrationTrial) {
  const std::string path = testing::SharedDataPath("btk/PiG_Calibration-FlatFoot-One.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  C3dDetails details;
  const MocapRecording rec = ReadC3dFile(path, &details);
  EXPECT_EQ(rec.frame_count, 1);
  EXPECT_EQ(rec.first_frame_number, 140);
  EXPECT_EQ(rec.LabelCount(), 138);
  EXPECT_EQ(rec.labels.front(), "LFHD");
  EXPECT_EQ(rec.labels.back(), "RFootProgressAngles");
  EXPECT_EQ(rec.units, "mm");
  EXPECT_DOUBLE_EQ(rec.metres_per_unit, 0.001);
  EXPECT_DOUBLE_EQ(rec.rate_hz, 100.0);
  EXPECT_EQ(details.processor, C3dProcessor::kIntel);
  EXPECT_TRUE(details.real_storage);
  EXPECT_NEAR(details.scale, 0.01, 1e-8);
  EXPECT_EQ(details.analog_words_per_frame, 380);  // skipped: 3728-byte frames end the file
  int missing = 0;
  for (int l = 0; l < rec.LabelCount(); ++l) missing += rec.MissingFrameCount(l);
  EXPECT_EQ(missing, 0);
  auto at = [&](const char* label) {
    const auto index = rec.LabelIndex(label);
    EXPECT_TRUE(index) << label;
    return index ? rec.At(0, *index) : Eigen::Vector3d::Zero();
  };
  // Float storage: the decoded floats exactly, within float rounding (1e-4 mm).
  EXPECT_TRUE(at("RFEP").isApprox(Eigen::Vector3d(-107.712471, 236.274918, 926.117432), 1e-6));
  EXPECT_TRUE(at("LHUP").isApprox(Eigen::Vector3d(127.828613, 267.965820, 1465.675293), 1e-6));
  // Anatomical plausibility (mm), from the Plug-in Gait joint centres: thigh (hip-knee) and
  // shank (knee-ankle) of an adult lie in 300-500 mm (here 415-443), left and right agree
  // within 2 cm; the hip centres are 12-20 cm apart (Plug-in Gait's regression: 139.7 here);
  // the hips stand 0.7-1.1 m above the floor and the ankles below 15 cm (+Z up).
  const double right_thigh = (at("RFEP") - at("RFEO")).norm();
  const double left_thigh = (at("LFEP") - at("LFEO")).norm();
  const double right_shank = (at("RFEO") - at("RTIO")).norm();
  const double left_shank = (at("LFEO") - at("LTIO")).norm();
  for (double length : {right_thigh, left_thigh, right_shank, left_shank}) {
    EXPECT_GT(length, 300.0);
    EXPECT_LT(length, 500.0);
  }
  EXPECT_NEAR(right_thigh, 421.868, 0.01);
  EXPECT_NEAR(right_shank, 437.904, 0.01);
  EXPECT_NEAR(right_thigh, left_thigh, 20.0);
  EXPECT_NEAR(right_shank, left_shank, 20.0);
  const double hip_width = (at("RFEP") - at("LFEP")).norm();
  EXPECT_GT(hip_width, 120.0);
  EXPECT_LT(hip_width, 200.0);
  EXPECT_GT(at("RFEP").z(), 700.0);
  EXPECT_LT(at("RFEP").z(), 1100.0);
  EXPECT_LT(at("RTIO").z(), 150.0);
  // Axes of this trial (the joint map must declare them): up +Z (head over hips over ankles),
  // the subject's left towards +X (left markers at larger x), facing -Y (ASIS in front of the
  // PSIS at smaller y, toes in front of the heels).
  EXPECT_GT(at("LFHD").z(), at("RFEP").z() + 600.0);
  EXPECT_GT(at("LASI").x(), at("RASI").x() + 150.0);
  EXPECT_LT(at("LASI").y(), at("LPSI").y() - 100.0);
  EXPECT_LT(at("LTOE").y(), at("LHEE").y() - 100.0);
}

TEST(C3dReader, PlugInGaitWalkingTrialHasRealGapsAndRigidSegments) {
  const std::string path = testing::SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  C3dDetails details;
  const MocapRecording rec = ReadC3dFile(path, &details);
  EXPECT_EQ(rec.frame_count, 315);
  EXPECT_EQ(rec.first_frame_number, 148);
  EXPECT_EQ(rec.LabelCount(), 193);
  EXPECT_DOUBLE_EQ(rec.rate_hz, 100.0);
  EXPECT_EQ(rec.units, "mm");
  EXPECT_TRUE(details.real_storage);
  EXPECT_NEAR(details.scale, 0.1, 1e-7);
  EXPECT_EQ(details.analog_words_per_frame, 380);
  // Gaps (residual < 0), counted independently: 6048 missing samples, all in model outputs
  // (kinetics, head); the head marker LFHD is missing in 30 frames, joint centres never.
  int missing = 0;
  for (int l = 0; l < rec.LabelCount(); ++l) missing += rec.MissingFrameCount(l);
  EXPECT_EQ(missing, 6048);
  EXPECT_EQ(rec.MissingFrameCount(*rec.LabelIndex("LFHD")), 30);
  EXPECT_EQ(rec.MissingFrameCount(*rec.LabelIndex("RGroundReactionForce")), 261);
  auto index = [&](const char* label) {
    const auto i = rec.LabelIndex(label);
    EXPECT_TRUE(i) << label;
    return i.value_or(0);
  };
  for (const char* label : {"RFEP", "LFEP", "RFEO", "LFEO", "RTIO", "LTIO", "RHUP", "RHUO", "RRAO",
                            "LHUP", "LHUO", "LRAO"}) {
    EXPECT_EQ(rec.MissingFrameCount(index(label)), 0) << label;
  }
  // Distance ranges over the 315 frames (mm). The pelvis is one rigid Plug-in Gait segment:
  // the hip centres stay 126.36 mm apart to float precision. Plug-in Gait re-estimates the knee
  // centre every frame from the thigh marker, so the thigh is not rigid in its output: it
  // spans 387.4-405.6 mm (an 18 mm range; soft-tissue motion). The forearm (elbow-wrist
  // centre) stays within 239.1-241.5 mm.
  auto range = [&](const char* a, const char* b) {
    double lo = 1e9, hi = 0;
    for (int f = 0; f < rec.frame_count; ++f) {
      const double d = (rec.At(f, index(a)) - rec.At(f, index(b))).norm();
      lo = std::min(lo, d), hi = std::max(hi, d);
    }
    return std::pair{lo, hi};
  };
  const auto [hip_lo, hip_hi] = range("RFEP", "LFEP");
  EXPECT_NEAR(hip_lo, 126.36, 0.05);
  EXPECT_LT(hip_hi - hip_lo, 0.05);
  const auto [thigh_lo, thigh_hi] = range("RFEP", "RFEO");
  EXPECT_NEAR(thigh_lo, 387.4, 0.5);
  EXPECT_NEAR(thigh_hi, 405.6, 0.5);
  const auto [arm_lo, arm_hi] = range("RHUO", "RRAO");
  EXPECT_GT(arm_lo, 238.0);
  EXPECT_LT(arm_hi, 242.0);
  // Walking towards +X over 3.6 m: the hips move from x = -1959 mm to x = 1677 mm, at a
  // steady height (0.7-0.9 m), left hip at larger y (this trial faces +X, left +Y).
  const int hip = index("RFEP");
  EXPECT_NEAR(rec.At(0, hip).x(), -1959.17, 0.01);
  EXPECT_NEAR(rec.At(rec.frame_count - 1, hip).x(), 1677.36, 0.01);
  for (int f = 0; f < rec.frame_count; ++f) {
    EXPECT_GT(rec.At(f, hip).z(), 700.0);
    EXPECT_LT(rec.At(f, hip).z(), 900.0);
    EXPECT_GT(rec.At(f, index("LFEP")).y(), rec.At(f, hip).y() + 100.0);
  }
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// Found by fuzz_c3d (a timeout): thousands of points with repeated labels made the suffixing
// of duplicate labels cubic. It must now finish at once (ctest's timeout would catch a hang)
// with unique labels or a clean Error.
TEST(C3dReader, FuzzRegressionRepeatedLabelsStayLinear) {
  const std::string path = testing::FixturePath("regression/c3d_repeated_labels_timeout.c3d");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(bytes.empty());
  try {
    const MocapRecording rec = ParseC3d(path, bytes);
    std::set<std::string> unique(rec.labels.begin(), rec.labels.end());
    EXPECT_EQ(unique.size(), rec.labels.size());
  } catch (const Error&) {
  }
}

}  // namespace
}  // namespace mannequin
