// CLI test input shared by the animate and render tests: the low-resolution synthetic
// mannequin written as a mannequin directory, and a data file of it turning about the vertical.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "body/synth_mannequin.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "tests/support/test_support.h"

namespace mannequin::testing {

struct TurningMannequin {
  std::string root;       // a fresh temporary folder holding both
  std::string mannequin;  // <root>/mannequin
  std::string data;       // <root>/walk.dat: `steps` steps, step s turned by s * radians_per_step
  std::array<Eigen::Vector3d, kControlPointCount> neutral;  // the control points of step 0
};

inline TurningMannequin WriteTurningMannequin(const std::string& tag, int steps,
                                              double radians_per_step) {
  TurningMannequin in;
  in.root = TempDir(tag);
  in.mannequin = in.root + "/mannequin";
  in.data = in.root + "/walk.dat";
  SynthOptions synth;
  synth.loop_nodes = 8;  // coarse: the tests check files and exit codes, not shapes
  synth.ring_spacing = 0.1;
  const SyntheticMannequin m = GenerateSyntheticMannequin(synth);
  WriteMannequinDirectory(in.mannequin, m.segments);
  in.neutral = m.joints.neutral_control_points;
  ControlPointSeries data;
  data.point_count = kControlPointCount;
  for (int s = 0; s < steps; ++s) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(radians_per_step * s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::vector<Eigen::Vector3d> points;
    for (const auto& p : in.neutral) points.push_back(r * p);
    data.AppendStep(points);
  }
  WriteDataFile(in.data, data);
  return in;
}

}  // namespace mannequin::testing
