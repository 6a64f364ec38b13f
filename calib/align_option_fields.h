// The scalar fields of AlignOptions (calib/alignment.h), registered once
// (core/option_registry.h): the align YAML reads its keys through this registration
// (io/config/align_options_file.cc) and `align` declares --loss and --loss-scale from it
// (app/align.cc). The structured keys (weights, offset_priors, axes) have their own readers.
#pragma once

#include "calib/alignment.h"
#include "core/option_registry.h"

namespace mannequin {

const OptionRegistry<AlignOptions>& AlignOptionFields();

}  // namespace mannequin
