// Legacy body segment file (SPEC 4.1): read and write.
#pragma once

#include <string>

#include "body/segment.h"

namespace mannequin {

// Reads a segment file. Node coordinates stay as in the file; the file's R and t are kept
// in the BodySegment (BodySegment::WorldMesh() applies them). Throws Error{file, line, field}.
BodySegment ReadSegmentFile(const std::string& path);
BodySegment ParseSegmentFile(const std::string& name, std::string text);

// The legacy column layout: first integer unpadded, further integers in 10 columns, node
// coordinates as %16.8f, R and t as shortest round-trip decimals.
std::string FormatSegmentFile(const BodySegment& segment);
void WriteSegmentFile(const std::string& path, const BodySegment& segment);

}  // namespace mannequin
