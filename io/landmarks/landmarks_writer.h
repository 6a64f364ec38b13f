// Writes joint landmarks as the landmarks YAML that ReadLandmarksYaml reads (see
// landmarks_file.h), in a stated frame so a person can check and edit them beside the mesh.
#pragma once

#include <string>
#include <vector>

#include "body/segmentation.h"

namespace mannequin {

// The YAML text: `units`, `up`, `front` as given (the frame of the coordinates), the 14 joints
// converted from scan metres into that frame, head_top if set, and `comments` as # lines.
std::string LandmarksYaml(const JointLandmarks& landmarks_in_scan, const std::string& units,
                          const std::string& up, const std::string& front,
                          const std::vector<std::string>& comments = {});

void WriteLandmarksYaml(const std::string& path, const JointLandmarks& landmarks_in_scan,
                        const std::string& units, const std::string& up, const std::string& front,
                        const std::vector<std::string>& comments = {});

}  // namespace mannequin
