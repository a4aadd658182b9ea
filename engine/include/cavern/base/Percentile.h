// The nearest-rank percentile of a sample, as every frame-time report states it.
#pragma once

#include <vector>

namespace cavern {

// The smallest value with at least p percent of the sample at or below it (nearest rank,
// p in [0, 100]); 0 for an empty sample.
double percentile(std::vector<double> values, double p);

}  // namespace cavern
