// Eye-distance AOV from reversed-Z depth, in double.
#include "cavern/present/Aov.h"

#include <cmath>
#include <limits>

namespace cavern {

std::vector<float> eyeDistanceAov(const ViewSpec& view, const raster::Target& target) {
  const int W = target.width, H = target.height;
  std::vector<float> out(static_cast<size_t>(W) * H, std::numeric_limits<float>::infinity());
  if (!view.visible || target.depth.size() != out.size()) return out;
  // clipFromEye: x_c = a x + c z, y_c = b y + e z, z_c = n, w_c = -z. With w = n / depth:
  // x = w (x_ndc + c) / a, y = w (y_ndc + e) / b, z = -w.
  const Mat4d& p = view.clipFromEye;
  const double a = p[0][0], c = p[2][0], b = p[1][1], e = p[2][1], n = p[3][2];
  for (int y = 0; y < H; ++y) {
    const double yn = 1.0 - 2.0 * (y + 0.5) / H;
    const double ry = (yn + e) / b;
    for (int x = 0; x < W; ++x) {
      const size_t i = static_cast<size_t>(y) * W + x;
      const float d = target.depth[i];
      if (!(d > 0.0f)) continue;
      const double xn = 2.0 * (x + 0.5) / W - 1.0;
      const double rx = (xn + c) / a;
      const double w = n / d;
      out[i] = static_cast<float>(w * std::sqrt(rx * rx + ry * ry + 1.0));
    }
  }
  return out;
}

}  // namespace cavern
