// The registration (core/option_registry.h) of MocapReadOptions (io/mocap/mocap_file.h): the
// --units and --fps of every command that reads mocap (app/file_options.h AddMocapReadFlags).
// The unit's name is checked by MocapReadOptions::Check (the one units table).
#pragma once

#include "core/option_registry.h"
#include "io/mocap/mocap_file.h"

namespace mannequin {

// units (text), rate_hz (Hz; the flag --fps).
const OptionRegistry<MocapReadOptions>& MocapReadOptionFields();

}  // namespace mannequin
