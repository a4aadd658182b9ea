// Shading stage: Blinn-Phong with a directional and a point light, per pixel (eight lanes at a
// time) or per vertex / per triangle for the Gouraud and flat models; textured base colour.
#pragma once

#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

// One draw's material and the view's lights, prepared for the per-pixel loop (eye frame).
struct ShadeContext {
  Vec3f ambient{0.0f};
  Vec3f directionalTowards{0.0f, 0.0f, 1.0f};  // unit
  Vec3f directionalColour{0.0f};
  Vec3f pointPosition{0.0f};                   // metres
  Vec3f pointColour{0.0f};                     // intensity at 1 m
  bool hasDirectional = false, hasPoint = false;
  Vec4f baseColour{1.0f};
  const TextureView* texture = nullptr;        // null: none (or unusable, or no uvs)
  float specular = 0.0f;
  float shininess = 1.0f;
  // shininess when it is a whole number in [1, MAX_WHOLE_SHININESS] (glTF's rough materials give
  // 1, the defaults 32 and 64), else 0: the per-pixel power is then exact multiplies (and one
  // square root for odd exponents) instead of the exp2/log2 polynomials.
  int wholeShininess = 0;
  int halfPowerSquarings = -1;  // m where wholeShininess / 2 (rounded down) is 2^m, else -1
  bool unlit = false;
};

inline constexpr int MAX_WHOLE_SHININESS = 1024;

ShadeContext makeShadeContext(const Lights& lights, const Material& material, bool hasUvs) noexcept;

// Linear RGBA of a surface point (eye frame) with unit normal facing the rendered side and a
// base colour (the material's factor times its texture):
//   unlit: base; else rgb = base.rgb * ambient + sum over lights with N.L > 0 of
//     colour_l * atten_l * (base.rgb * N.L + specular * max(N.H, 0)^shininess),
//   V = -P / |P|, H = (L + V) / |L + V|, atten = 1 (directional) or 1 / |Lp - P|^2 (point);
//   alpha = base alpha.
Vec4f lightSurface(const ShadeContext& context, const Vec4f& base, const Vec3f& eyePosition,
                   const Vec3f& unitNormal) noexcept;

// lightSurface with base = baseColour * bilinear texture(uv) (the scalar reference path).
Vec4f shadeFragment(const ShadeContext& context, const Vec3f& eyePosition, const Vec3f& unitNormal,
                    const Vec2f& uv) noexcept;

// The eight-lane variant, lightSurface8, is in ShadeSimd.h (it needs the SIMD build flags).

}  // namespace cavern::raster
