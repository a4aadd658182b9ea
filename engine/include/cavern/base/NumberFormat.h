// Formats numbers for machine-readable output: round-trip precision, 17 significant digits.
#pragma once

#include <string>

namespace cavern {

// "%.17g" of v; non-finite values become "null" (JSON has no Inf or NaN).
std::string formatRoundTrip(double v);

// Fixed-point with the given number of decimals, for human-readable tables.
std::string formatFixed(double v, int decimals);

}  // namespace cavern
