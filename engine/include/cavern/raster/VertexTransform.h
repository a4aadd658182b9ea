// The rasterizer's per-vertex float transform, public so accuracy tests and benchmarks measure
// exactly the path the transform stage runs.
#pragma once

#include "cavern/math/Types.h"
#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

// Per draw: clipFromModel = clipFromEye * eyeFromModel multiplied in double and rounded to float
// once. Projecting with it (rather than applying a float clipFromEye to float eye-space points)
// avoids the cancellation in x_c = a x + c z that costs up to ~1.5e-3 px for eyes far beside a
// wall (strongly skewed frusta). Uses the caller's double product when the draw carries one.
inline Mat4f drawClipFromModel(const DrawItem& draw, const Mat4f& clipFromEye) noexcept {
  if (draw.clipFromModel) return *draw.clipFromModel;
  return Mat4f(Mat4d(clipFromEye) * Mat4d(draw.eyeFromModel));
}

// Per vertex, in float: the eye-space position (for shading) and the clip-space position.
inline Vec4f eyeFromModelPoint(const Mat4f& eyeFromModel, const Vec3f& p) noexcept {
  return eyeFromModel * Vec4f(p.x, p.y, p.z, 1.0f);
}
inline Vec4f clipFromModelPoint(const Mat4f& clipFromModel, const Vec3f& p) noexcept {
  return clipFromModel * Vec4f(p.x, p.y, p.z, 1.0f);
}

}  // namespace cavern::raster
