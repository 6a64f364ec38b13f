// DH model files (SPEC 5, YAML). The reader validates everything it can with the file and
// line of the problem (unknown keys, duplicate names, unknown parents, cycles, missing
// fields, non-finite numbers, control points on unknown DOFs, unknown convention or axes)
// and returns a finalized DhModel. The writer emits a file the reader accepts (so a
// calibrated model can be fed to `mannequin fk`), including the `calibration:` section.
// tests/fixtures/dh/README.md documents the format with examples.
#pragma once

#include <string>

#include "kinematics/dh_model.h"

namespace mannequin {

// Throws Error{file, line, field} on anything malformed.
DhModel ReadDhModel(const std::string& path);
// `name` stands in for the path in error messages.
DhModel ParseDhModel(const std::string& name, const std::string& text);

// YAML text of a (finalized or at least valid) model; numbers round-trip exactly.
std::string FormatDhModel(const DhModel& model);
void WriteDhModel(const std::string& path, const DhModel& model);

}  // namespace mannequin
