// Formats numbers and strings for machine-readable output (JSON, CSV) and human-readable tables.
#pragma once

#include <string>
#include <string_view>

namespace cavern {

// "%.17g" of v; non-finite values become "null" (JSON has no Inf or NaN).
std::string formatRoundTrip(double v);

// Fixed-point with the given number of decimals, for human-readable tables.
std::string formatFixed(double v, int decimals);

// s as a JSON string literal, quotes included, with escapes.
std::string jsonQuoted(std::string_view s);

}  // namespace cavern
