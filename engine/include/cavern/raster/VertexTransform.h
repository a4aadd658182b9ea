// The rasterizer's per-vertex float transform, public so accuracy tests and benchmarks measure
// exactly the path the transform stage runs.
#pragma once

#include "cavern/math/Types.h"

namespace cavern::raster {

// eye = eyeFromModel * p, then clip = clipFromEye * eye, applied separately in float (never
// composed): the "double set-up, eye-relative float" path. eyeFromModel is affine.
inline Vec4f eyeFromModelPoint(const Mat4f& eyeFromModel, const Vec3f& p) noexcept {
  return eyeFromModel * Vec4f(p.x, p.y, p.z, 1.0f);
}
inline Vec4f clipFromEyePoint(const Mat4f& clipFromEye, const Vec4f& eye) noexcept {
  return clipFromEye * Vec4f(eye.x, eye.y, eye.z, 1.0f);
}
inline Vec4f clipFromModelPoint(const Mat4f& eyeFromModel, const Mat4f& clipFromEye, const Vec3f& p) noexcept {
  return clipFromEyePoint(clipFromEye, eyeFromModelPoint(eyeFromModel, p));
}

}  // namespace cavern::raster
