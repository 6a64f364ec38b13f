// The frame of an input as the command line and the landmarks files give it (SPEC 7.1
// --units, --up, --front): a unit of core/units.h and the input axes that point up and
// front; the lateral axis follows by right-handedness. The type is core/input_frame.h.
#pragma once

#include <string>

#include "core/error.h"
#include "core/input_frame.h"

namespace mannequin {

// Units as core/units.h reads them (any case); up and front one of x, y, z, -x, -y, -z and
// perpendicular. The lateral axis (scan +y, right to left) is up x front. `where` names the
// source in errors (its field, when empty, becomes "units", "up" or "front").
InputFrame MakeInputFrame(const std::string& units, const std::string& up, const std::string& front,
                          const ErrorLocation& where = {});
// Metres per unit of `units`; an Error at `where` listing the table's names otherwise.
double MetresPerUnit(const std::string& units, const ErrorLocation& where = {});

// The printer, as the flags spell the frame: the signed input axis ("x", "-y") along scan
// axis `scan_axis` (0 frontal, 1 lateral, 2 vertical) of a signed-permutation frame; "" when
// the row is not one signed axis.
std::string InputAxisAlong(const InputFrame& frame, int scan_axis);

}  // namespace mannequin
