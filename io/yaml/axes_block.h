// The `axes:` and `units:` blocks of the project's YAML files (DH models, joint maps, and
// landmarks files): which axis of the file is frontal, lateral and vertical (SPEC 2 scan
// axes), and the unit of its lengths. One parser and one printer for every file kind.
//
// Written in one direction, SPEC 5's (file axis -> scan axis):
//   axes: {x: lateral, y: vertical, z: frontal}
// Read in that direction and in two older spellings, still accepted:
//   axes: {frontal: z, lateral: x, up: y}   # scan axis -> file axis (joint maps until now)
//   axes: {front: z, up: y}                 # as --front/--up (align options; lateral follows)
// A value may carry a sign ("-frontal", "-z"). The three scan axes must each be named once
// and form a right-handed frame (a mirror would swap left and right). Errors name the file,
// the line of the offending value and the key ("axes.x").
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>

#include "io/yaml/yaml_reader.h"

namespace mannequin {

// scan_from_file (a signed permutation: row k is scan axis k in the file's axes) of `node`.
Eigen::Matrix3d ParseAxesBlock(const YamlReader& reader, const YAML::Node& node,
                               const std::string& field = "axes");

// "{x: lateral, y: vertical, z: frontal}" for scan_from_file; throws Error unless it is a
// signed permutation.
std::string AxesBlockText(const Eigen::Matrix3d& scan_from_file);

// A `units:` value: a unit name of core/units.h (any case) -> metres per unit.
double ParseUnitsName(const YamlReader& reader, const YAML::Node& node,
                      const std::string& field = "units");

}  // namespace mannequin
