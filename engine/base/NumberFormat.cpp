// Number formatting for JSON and tables.
#include "cavern/base/NumberFormat.h"

#include <cmath>
#include <cstdio>

namespace cavern {

std::string formatRoundTrip(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string formatFixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace cavern
