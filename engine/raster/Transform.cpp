// Transform stage: model-frame vertices to eye and clip frames (float), normals to the eye frame.
#include "Transform.h"

#include <cmath>

#include "cavern/raster/VertexTransform.h"

namespace cavern::raster {

uint32_t computeOutcode(const Vec4f& clip, const ViewConstants& view) noexcept {
  const double x = clip.x, y = clip.y, z = clip.z, w = clip.w;
  uint32_t code = 0;
  for (int plane = 0; plane < CLIP_PLANE_COUNT; ++plane)
    if (clipPlaneDistance(plane, x, y, z, w, view) < 0.0) code |= 1u << plane;
  if (w + x < 0.0) code |= OUT_LEFT;
  if (w - x < 0.0) code |= OUT_RIGHT;
  if (w + y < 0.0) code |= OUT_BOTTOM;
  if (w - y < 0.0) code |= OUT_TOP;
  return code;
}

namespace {

bool finite(float a) noexcept { return std::isfinite(a); }

}  // namespace

bool transformVertices(const DrawItem& draw, const ViewConstants& view, uint32_t first, uint32_t count,
                       TransformedVertex* out) noexcept {
  const Mat4f& eyeFromModel = draw.eyeFromModel;
  const Mat4f clipFromModel = drawClipFromModel(draw, view.clipFromEye);
  const Mat3f& normalFromModel = draw.eyeNormalFromModel;
  bool ok = true;
  for (uint32_t i = first; i < first + count; ++i) {
    const float* p = draw.positions + 3 * size_t(i);
    // The public per-vertex path (VertexTransform.h), so accuracy tests measure this code.
    const Vec4f eye = eyeFromModelPoint(eyeFromModel, Vec3f(p[0], p[1], p[2]));
    const Vec4f clip = clipFromModelPoint(clipFromModel, Vec3f(p[0], p[1], p[2]));
    TransformedVertex& v = out[i];
    v.clip = clip;
    v.eyePosition = Vec3f(eye);
    if (draw.normals) {
      const float* n = draw.normals + 3 * size_t(i);
      v.eyeNormal = normalFromModel * Vec3f(n[0], n[1], n[2]);
    } else {
      v.eyeNormal = Vec3f(0.0f);
    }
    if (draw.uvs) {
      const float* t = draw.uvs + 2 * size_t(i);
      v.uv = Vec2f(t[0], t[1]);
    } else {
      v.uv = Vec2f(0.0f);
    }
    const bool clipFinite = finite(clip.x) & finite(clip.y) & finite(clip.z) & finite(clip.w);
    ok &= clipFinite & finite(eye.x) & finite(eye.y) & finite(eye.z) & finite(v.eyeNormal.x) &
          finite(v.eyeNormal.y) & finite(v.eyeNormal.z) & finite(v.uv.x) & finite(v.uv.y);
    v.outcode = computeOutcode(clip, view);
    if (clipFinite && !(v.outcode & OUT_CLIP_MASK)) {
      pixelFromClip(clip.x, clip.y, clip.w, view, v.px, v.py);
      v.sx = int32_t(std::nearbyint(v.px * double(SUBPIXEL_ONE)));
      v.sy = int32_t(std::nearbyint(v.py * double(SUBPIXEL_ONE)));
      v.invW = 1.0 / double(clip.w);
      v.depth = double(clip.z) / double(clip.w);
    }
  }
  return ok;
}

}  // namespace cavern::raster
