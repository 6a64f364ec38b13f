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
#pragma once

#include <span>
#include <string>
#include <vector>

#include "body/segment.h"
#include "retarget/contact_loads.h"

namespace mannequin {

// `segments`: the 15 segments of the mannequin in kSegmentNames order (their node numbers
// resolve the file's). `frame_count`: frames of the motion (valid frames are 0..count-1).
std::vector<NodalForce> ParseNodalForces(const std::string& name, std::string text,
                                         std::span<const BodySegment> segments, int frame_count);
std::vector<NodalForce> ReadNodalForcesFile(const std::string& path,
                                            std::span<const BodySegment> segments, int frame_count);

// The text of a forces file (node numbers from the segments), e.g. for tests and tools.
std::string FormatNodalForces(const std::vector<NodalForce>& forces,
                              std::span<const BodySegment> segments);

}  // namespace mannequin
