// Shading stage: Blinn-Phong with a directional and a point light, per pixel (eight lanes at a
// time) or per vertex / per triangle for the Gouraud and flat models; textured base colour.
#pragma once

#include "Simd.h"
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
  bool unlit = false;
};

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

// lightSurface for eight pixels at once; the specular power uses simd::powUnit (relative error
// below 1e-5, far under one 8-bit step). base and out are r, g, b, a.
void lightSurface8(const ShadeContext& context, const simd::vf8 base[4], const simd::vf8 eyePosition[3],
                   const simd::vf8 unitNormal[3], simd::vf8 out[4]) noexcept;

}  // namespace cavern::raster
