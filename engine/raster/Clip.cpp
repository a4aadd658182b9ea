// Clipping stage: triangles against the near plane and the guard band, in homogeneous space.
#include "Clip.h"

namespace cavern::raster {

namespace {

bool lexLess(const ClipVertex& a, const ClipVertex& b) noexcept {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  if (a.z != b.z) return a.z < b.z;
  return a.w < b.w;
}

// The point of edge (a, b) on the plane, computed from the canonical endpoint.
ClipVertex intersectEdge(const ClipVertex* a, double da, const ClipVertex* b, double db) noexcept {
  if (lexLess(*b, *a)) {
    const ClipVertex* t = a; a = b; b = t;
    const double d = da; da = db; db = d;
  }
  const double t = da / (da - db);
  ClipVertex r;
  r.x = a->x + t * (b->x - a->x);
  r.y = a->y + t * (b->y - a->y);
  r.z = a->z + t * (b->z - a->z);
  r.w = a->w + t * (b->w - a->w);
  for (int k = 0; k < VARYING_COUNT; ++k)
    r.varyings[k] = a->varyings[k] + t * (b->varyings[k] - a->varyings[k]);
  return r;
}

}  // namespace

int clipPolygon(ClipVertex* poly, int count, uint32_t planeMask, const ViewConstants& view) noexcept {
  ClipVertex scratch[CLIP_CAPACITY];
  ClipVertex* in = poly;
  ClipVertex* out = scratch;
  double dist[CLIP_CAPACITY];
  for (int plane = 0; plane < CLIP_PLANE_COUNT && count >= 3; ++plane) {
    if (!(planeMask & (1u << plane))) continue;
    bool anyOutside = false;
    for (int i = 0; i < count; ++i) {
      dist[i] = clipPlaneDistance(plane, in[i].x, in[i].y, in[i].z, in[i].w, view);
      anyOutside |= !(dist[i] >= 0.0);
    }
    if (!anyOutside) continue;
    int n = 0;
    for (int i = 0; i < count; ++i) {
      const int j = i + 1 == count ? 0 : i + 1;
      const bool inI = dist[i] >= 0.0, inJ = dist[j] >= 0.0;
      if (inI) {
        if (n == CLIP_CAPACITY) return 0;
        out[n++] = in[i];
      }
      if (inI != inJ) {
        if (n == CLIP_CAPACITY) return 0;
        out[n++] = intersectEdge(&in[i], dist[i], &in[j], dist[j]);
      }
    }
    count = n;
    ClipVertex* t = in; in = out; out = t;
  }
  if (in != poly)
    for (int i = 0; i < count; ++i) poly[i] = in[i];
  return count;
}

}  // namespace cavern::raster
