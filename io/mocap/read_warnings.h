// Warnings of the mocap readers: a file that other tools open but that is inconsistent (a
// frame count that disagrees with the data, header and parameter section that disagree) is
// read, and each inconsistency is told once, located like an Error ("file:line: field: what").
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.h"

namespace mannequin {

// Appends the located warning to `warnings` (when not null) unless it is already there.
inline void AddReadWarning(std::vector<std::string>* warnings, const ErrorLocation& where,
                           const std::string& what) {
  if (warnings == nullptr) return;
  std::string text = Error(where, what).what();
  if (std::find(warnings->begin(), warnings->end(), text) == warnings->end()) {
    warnings->push_back(std::move(text));
  }
}

}  // namespace mannequin
