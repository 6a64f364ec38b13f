// A mannequin directory: the 15 segment files of SPEC 3, named `<segment>.seg`, in one folder.
// The align, calibrate, animate and patches commands read it (align and segment write it).
#pragma once

#include <array>
#include <string>

#include "body/body_model.h"
#include "body/segment.h"

namespace mannequin {

// By kSegmentNames order.
using MannequinSegments = std::array<BodySegment, kSegmentCount>;

// The path of one segment file in a mannequin directory.
std::string MannequinSegmentPath(const std::string& directory, int segment_index);

// Reads all 15 `<segment>.seg` files. A missing file is an Error naming the directory and
// every missing segment; a bad file throws the segment reader's Error (file, line, field).
MannequinSegments ReadMannequinDirectory(const std::string& directory);

// Writes the 15 segment files atomically each (creating the directory if needed).
void WriteMannequinDirectory(const std::string& directory, const MannequinSegments& segments);

}  // namespace mannequin
