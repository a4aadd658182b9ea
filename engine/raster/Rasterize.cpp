// Scan conversion: block traversal of set-up triangles, depth test, per-fragment writes.
#include "Rasterize.h"

#include <cmath>

#include "Srgb.h"

namespace cavern::raster {

namespace {

// Visits every covered pixel centre of t inside rect in BLOCK_SIZE blocks: a block outside one
// edge (at all four corner samples) is skipped, a block inside all three needs no per-pixel
// edge test; otherwise edge values are stepped incrementally per pixel. fragment(x, y) is
// inlined (a template, no indirect call per pixel).
template <class Fragment>
void traverse(const SetupTriangle& t, const PixelRect& clipRect, Fragment&& fragment) noexcept {
  const PixelRect r = intersect(clipRect, t.bounds);
  if (r.empty()) return;
  const int blockX0 = r.x0 - r.x0 % BLOCK_SIZE;
  const int blockY0 = r.y0 - r.y0 % BLOCK_SIZE;
  const EdgeFunction& e0 = t.edges[0];
  const EdgeFunction& e1 = t.edges[1];
  const EdgeFunction& e2 = t.edges[2];
  for (int by = blockY0; by < r.y1; by += BLOCK_SIZE) {
    const int y0 = by > r.y0 ? by : r.y0;
    const int y1 = by + BLOCK_SIZE < r.y1 ? by + BLOCK_SIZE : r.y1;
    for (int bx = blockX0; bx < r.x1; bx += BLOCK_SIZE) {
      const int x0 = bx > r.x0 ? bx : r.x0;
      const int x1 = bx + BLOCK_SIZE < r.x1 ? bx + BLOCK_SIZE : r.x1;
      const int64_t spanX = x1 - 1 - x0, spanY = y1 - 1 - y0;
      const int64_t v[3] = {edgeAt(e0, t, x0, y0), edgeAt(e1, t, x0, y0), edgeAt(e2, t, x0, y0)};
      bool reject = false, accept = true;
      for (int k = 0; k < 3; ++k) {
        const int64_t dx = t.edges[k].stepX * spanX, dy = t.edges[k].stepY * spanY;
        const int64_t lo = v[k] + (dx < 0 ? dx : 0) + (dy < 0 ? dy : 0);
        const int64_t hi = v[k] + (dx > 0 ? dx : 0) + (dy > 0 ? dy : 0);
        reject |= hi < 0;
        accept &= lo >= 0;
      }
      if (reject) continue;
      if (accept) {
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) fragment(x, y);
        continue;
      }
      int64_t row0 = v[0], row1 = v[1], row2 = v[2];
      for (int y = y0; y < y1; ++y) {
        int64_t a = row0, b = row1, c = row2;
        for (int x = x0; x < x1; ++x) {
          if ((a | b | c) >= 0) fragment(x, y);
          a += e0.stepX;
          b += e1.stepX;
          c += e2.stepX;
        }
        row0 += e0.stepY;
        row1 += e1.stepY;
        row2 += e2.stepY;
      }
    }
  }
}

}  // namespace

uint64_t rasterizeCoverage(const SetupTriangle& t, const PixelRect& rect,
                           const FragmentBuffers& buffers) noexcept {
  uint64_t covered = 0;
  uint32_t* count = buffers.count;
  const size_t width = size_t(buffers.width);
  traverse(t, rect, [&](int x, int y) {
    count[size_t(y) * width + size_t(x)] += 1;
    ++covered;
  });
  return covered;
}

uint64_t rasterizeLit(const SetupTriangle& t, const PixelRect& rect, const FragmentBuffers& buffers,
                      const ShadeContext& shade) noexcept {
  uint64_t shaded = 0;
  const size_t width = size_t(buffers.width);
  float* depthBuffer = buffers.depth;
  const float flip = t.backFacing ? -1.0f : 1.0f;
  traverse(t, rect, [&](int x, int y) {
    const size_t index = size_t(y) * width + size_t(x);
    float depth = float(planeAt(t.depth, t, x, y));
    depth = depth < t.depthMin ? t.depthMin : (depth > t.depthMax ? t.depthMax : depth);
    if (!(depth > depthBuffer[index])) return;

    // Perspective-correct barycentrics b_i = q_i / sum(q); q_i >= 0 inside the true triangle
    // (clamped at centres a snapped edge took in from just outside it).
    double q0 = planeAt(t.q[0], t, x, y), q1 = planeAt(t.q[1], t, x, y), q2 = planeAt(t.q[2], t, x, y);
    q0 = q0 > 0.0 ? q0 : 0.0;
    q1 = q1 > 0.0 ? q1 : 0.0;
    q2 = q2 > 0.0 ? q2 : 0.0;
    double sum = q0 + q1 + q2;
    if (!(sum > 0.0)) {
      q0 = q1 = q2 = 1.0;
      sum = 3.0;
    }
    const double w = 1.0 / sum;
    const double b0 = q0 * w, b1 = q1 * w, b2 = q2 * w;
    float varying[VARYING_COUNT];
    for (int m = 0; m < VARYING_COUNT; ++m)
      varying[m] = float(b0 * t.varyings[0][m] + b1 * t.varyings[1][m] + b2 * t.varyings[2][m]);
    const Vec3f position(varying[VARYING_EYE_POSITION], varying[VARYING_EYE_POSITION + 1],
                         varying[VARYING_EYE_POSITION + 2]);
    Vec3f normal(varying[VARYING_EYE_NORMAL], varying[VARYING_EYE_NORMAL + 1],
                 varying[VARYING_EYE_NORMAL + 2]);
    const float normalLength = glm::length(normal);
    if (normalLength > 0.0f && std::isfinite(normalLength)) {
      normal *= flip / normalLength;
    } else {
      const float pLength = glm::length(position);
      normal = pLength > 0.0f ? -position / pLength : Vec3f(0.0f, 0.0f, 1.0f);
    }
    const Vec2f uv(varying[VARYING_UV], varying[VARYING_UV + 1]);

    depthBuffer[index] = depth;
    buffers.colour[index] = packSrgba8(shadeFragment(shade, position, normal, uv));
    buffers.id[index] = t.primitiveId;
    if (buffers.surface) buffers.surface[index] = SurfaceSample{position, normal, uv};
    ++shaded;
  });
  return shaded;
}

}  // namespace cavern::raster
