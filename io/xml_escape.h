// Text for XML attributes and elements (the JUnit reports of align and batch).
#pragma once

#include <string>
#include <string_view>

namespace mannequin {

// Replaces & < > " ' by their entities; drops control characters XML 1.0 does not allow.
std::string XmlEscape(std::string_view text);

}  // namespace mannequin
