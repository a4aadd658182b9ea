// Counts pixels whose coverage, depth and colour agree between two renderings.
#include "Agreement.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace cavern::bench {

void compareTargets(const raster::Target& cavern, const raster::Target& gl, Agreement& into) {
  const size_t n = size_t(cavern.width) * size_t(cavern.height);
  if (cavern.width != gl.width || cavern.height != gl.height || cavern.depth.size() < n || gl.depth.size() < n) {
    into.pixels += n;  // nothing agrees with a missing or wrongly sized image
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    ++into.pixels;
    const float a = cavern.depth[i], b = gl.depth[i];
    const bool ca = a > 0.0f, cb = b > 0.0f;
    if (ca != cb) {
      ++(ca ? into.onlyCavern : into.onlyGl);
      continue;
    }
    ++into.coverageAgrees;
    if (!ca) {
      ++into.depthAgrees;
      continue;
    }
    ++into.bothCovered;
    const double rel = std::fabs(double(a) - double(b)) / std::max(double(a), double(b));
    if (!(rel <= DEPTH_REL_TOL)) continue;
    ++into.depthAgrees;
    into.maxRelDepthDiff = std::max(into.maxRelDepthDiff, rel);
    const uint32_t pa = cavern.colour[i], pb = gl.colour[i];
    bool close = true;
    for (int shift = 0; shift < 24; shift += 8)
      close &= std::abs(int((pa >> shift) & 0xFF) - int((pb >> shift) & 0xFF)) <= COLOUR_TOL;
    into.colourAgrees += close ? 1 : 0;
  }
}

}  // namespace cavern::bench
