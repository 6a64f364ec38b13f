// The nodal forces file (docs/contact.md): the forces a contact model (cloth simulation)
// exerts on the mannequin's nodes, per frame, for `mannequin torques`.
//
//   # comment lines start with '#'; blank lines are skipped
//   # frame segment node fx fy fz
//   0 right_hand 17 0.0 0.0 -10.0
//   0 torso 1203 0.5 -0.2 0.1
//
// One line per loaded node and frame: the frame (0-based, SPEC 7.1), a canonical segment name
// (SPEC 3), the node number as in that segment file (1-based, SPEC 4.1), the force in newtons
// in scan axes. Nodes not listed carry no force. Every error (wrong token count, unknown
// segment or node, a frame outside the motion, a non-finite number, a node listed twice for
// one frame) names the file, line and field.
//
// The binary forces file (docs/contact.md 3.1), for runs too large for text (118 M forces are
// ~5 GB of text, 2.4 GB as float32): little-endian, a 40-byte header
//   char magic[16] = "mannequin-forces", uint32 version = 1, uint32 scalar = 4 | 8 (float32 or
//   float64), char units[8] = "N" (NUL-padded), uint64 record count,
// then the records: uint32 frame, uint32 node (0-based over the 15 segments' nodes, SPEC 3
// order, each segment's in its file's order: docs/contact.md 1), fx, fy, fz as the scalar.
// Records come in non-decreasing frame order (a node at most once per frame).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "body/segment.h"
#include "retarget/contact_loads.h"

namespace mannequin {

// `segments`: the 15 segments of the mannequin in kSegmentNames order (their node numbers
// resolve the file's). `frame_count`: frames of the motion (valid frames are 0..count-1).
std::vector<NodalForce> ParseNodalForces(const std::string& name, std::string text,
                                         std::span<const BodySegment> segments, int frame_count);
// Reads either form: a file that starts with the binary magic is binary, any other is text.
std::vector<NodalForce> ReadNodalForcesFile(const std::string& path,
                                            std::span<const BodySegment> segments, int frame_count);

// The binary form. Every error (short or foreign header, an unknown version, scalar size or
// unit, a size that is not the header plus the records, a frame outside the motion or going
// back, a node beyond the mannequin's, a non-finite force, a node twice in one frame) names
// the file, the record and the field.
constexpr std::string_view kBinaryForcesMagic = "mannequin-forces";
std::vector<NodalForce> ParseNodalForcesBinary(const std::string& name, std::string_view bytes,
                                               std::span<const BodySegment> segments,
                                               int frame_count);
// `scalar_bytes` 4 (float32) or 8 (float64); forces sorted by frame (SortForcesByFrame).
std::string FormatNodalForcesBinary(const std::vector<NodalForce>& forces,
                                    std::span<const BodySegment> segments, int scalar_bytes = 4);

// The text of a forces file (node numbers from the segments), e.g. for tests and tools.
std::string FormatNodalForces(const std::vector<NodalForce>& forces,
                              std::span<const BodySegment> segments);

}  // namespace mannequin
