// Number formatting shared by the legacy writers.
#pragma once

#include <string>

namespace mannequin {

// Shortest text that reads back to exactly `value`, always with a decimal point ("1.0").
std::string ShortestDecimal(double value);
// printf-style fixed formatting without locale surprises, e.g. Fixed(x, 16, 8) = "%16.8f".
std::string Fixed(double value, int width, int decimals);
// Right-aligned integer in `width` columns ("%10d").
std::string Padded(long long value, int width);

}  // namespace mannequin
