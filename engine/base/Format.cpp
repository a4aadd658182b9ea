// Fixed-point number formatting for tables and CSV.
#include "cavern/base/Format.h"

#include <cstdio>

namespace cavern {

std::string formatFixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace cavern
