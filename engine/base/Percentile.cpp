// Nearest-rank percentiles for frame-time reports.
#include "cavern/base/Percentile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace cavern {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  std::size_t rank = static_cast<std::size_t>(std::ceil(p / 100.0 * double(v.size())));
  rank = std::clamp<std::size_t>(rank, 1, v.size());
  return v[rank - 1];
}

}  // namespace cavern
