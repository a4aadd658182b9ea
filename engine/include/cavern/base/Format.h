// Formats numbers for human-readable tables and CSV (JSON numbers and strings: cavern/base/Json.h).
#pragma once

#include <string>

namespace cavern {

// Fixed-point with the given number of decimals.
std::string formatFixed(double v, int decimals);

}  // namespace cavern
