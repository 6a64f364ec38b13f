// Data shipped with mannequin (joint maps in data/maps/, installed to share/mannequin/maps):
// found beside the running binary first (an installed package), then in the source tree the
// binary was built from.
#pragma once

#include <string>
#include <vector>

namespace mannequin {

// Where `--map NAME` looks: share/mannequin/maps beside the binary, then data/maps of the
// source tree.
std::vector<std::string> MapSearchDirs();

// The joint map file `--map` names (a path or a shipped map's name); "" and "auto" stay
// (io/mocap/map_lookup.h JointMapFor builds auto's from the recording).
std::string ResolveMap(const std::string& name_or_path);

}  // namespace mannequin
