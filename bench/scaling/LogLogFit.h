// Least-squares slope of log(y) against log(x): the exponent p of y ~ c x^p.
#pragma once

#include <cmath>
#include <vector>

namespace cavern::bench {

// Slope of the least-squares line through (log x, log y); 0 with fewer than two usable points
// (x, y > 0).
inline double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  const double d = n * sxx - sx * sx;
  return n < 2 || d == 0 ? 0.0 : (n * sxy - sx * sy) / d;
}

}  // namespace cavern::bench
