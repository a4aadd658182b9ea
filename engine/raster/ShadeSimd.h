// Shading stage, eight pixels at a time: lightSurface8, the per-pixel loop's Blinn-Phong (Shade.h
// holds the material and light context and the scalar reference).
#pragma once

#include "Shade.h"
#include "Simd.h"

namespace cavern::raster {

// A ShadeContext's per-pixel constants splat to eight lanes, made once per draw (broadcasts
// inside the per-pixel loop would cost an instruction each).
struct LightVectors8 {
  simd::vf8 ambient[3], directionalTowards[3], directionalColour[3], pointPosition[3], pointColour[3];
  simd::vf8 specular;
};

inline void splatLights(const ShadeContext& s, LightVectors8& v) noexcept {
  for (int i = 0; i < 3; ++i) {
    v.ambient[i] = simd::splat(s.ambient[i]);
    v.directionalTowards[i] = simd::splat(s.directionalTowards[i]);
    v.directionalColour[i] = simd::splat(s.directionalColour[i]);
    v.pointPosition[i] = simd::splat(s.pointPosition[i]);
    v.pointColour[i] = simd::splat(s.pointColour[i]);
  }
  v.specular = simd::splat(s.specular);
}

// lightSurface for eight pixels at once (lights: splatLights(context)). The specular power is
// exact multiplies by squaring for a whole shininess (context.wholeShininess; relative error
// about shininess * 6e-8) and simd::powUnit otherwise: exp2 and log2 polynomials (powUnit(x, y)
// relative error about y * 2.2e-7 + 8e-8: 4e-6 at shininess 32, far under one 8-bit step).
// base and out are r, g, b, a.
// (Inline: it runs in the per-pixel loop, whose vectors must stay in registers.)
inline void lightSurface8(const ShadeContext& context, const LightVectors8& lights, const simd::vf8 base[4],
                          const simd::vf8 eyePosition[3], const simd::vf8 unitNormal[3], simd::vf8 out[4]) noexcept;

namespace shade_detail {

using simd::splat;
using simd::vf8;
using simd::vi8;

// x^(e / 2) for x in [0, 1] and a whole e >= 1: sqrt(x) for the odd half, then x^floor(e / 2)
// by squaring. squarings >= 0 when floor(e / 2) is 2^squarings (1, 32 and 64 are): then a plain
// run of squarings (the same products as the general loop).
inline vf8 powHalfWhole(vf8 x, int e, int squarings) noexcept {
  vf8 r = (e & 1) ? simd::sqrt(x) : splat(1.0f);
  if (squarings >= 0) {
    if (e == 1) return r;
    for (int i = 0; i < squarings; ++i) x = x * x;
    return (e & 1) ? r * x : x;
  }
  bool first = !(e & 1);
  for (int k = e >> 1; k; k >>= 1) {
    if (k & 1) {
      r = first ? x : r * x;
      first = false;
    }
    if (k >> 1) x = x * x;
  }
  return r;
}

// One light's diffuse and specular terms. w: the view vector V scaled by |P| (-P, or +z where
// P = 0) and wLen its length, so that H = L + V is parallel to L |P| + W: no division for V.
__attribute__((always_inline)) inline void addLight8(const vf8 n[3], const vf8 w[3], vf8 wLen, const vf8 l[3],
                                                    const vf8 radiance[3], const vf8 base[3], const ShadeContext& s,
                                                    vf8 specular, vf8 rgb[3]) noexcept {
  const vf8 nDotL = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
  const vi8 lit = nDotL > splat(0.0f);
  if (!simd::bits(lit)) return;
  vf8 spec = splat(0.0f);
  if (s.specular != 0.0f) {
    // (N.H / |H|)^shininess = ((N.H)^2 / H.H)^(shininess / 2) where N.H > 0: no square root.
    const vf8 h[3] = {l[0] * wLen + w[0], l[1] * wLen + w[1], l[2] * wLen + w[2]};
    const vf8 hh = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    const vf8 nh = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
    const vi8 ok = (hh > splat(0.0f)) & (nh > splat(0.0f));
    // Lanes not ok (hh = 0 among them: 0 / 0) are zeroed below, whatever their cos2.
    const vf8 cos2 = simd::vmin(nh * nh / hh, splat(1.0f));
    const vf8 power = s.wholeShininess ? powHalfWhole(cos2, s.wholeShininess, s.halfPowerSquarings)
                                       : simd::powUnit(cos2, 0.5f * s.shininess);
    spec = simd::select(ok, specular * power, splat(0.0f));
  }
  for (int c = 0; c < 3; ++c)
    rgb[c] += simd::select(lit, radiance[c] * (base[c] * nDotL + spec), splat(0.0f));
}

}  // namespace shade_detail

__attribute__((always_inline)) inline void lightSurface8(const ShadeContext& s, const LightVectors8& lv,
                                                        const simd::vf8 base[4], const simd::vf8 p[3],
                                                        const simd::vf8 n[3], simd::vf8 out[4]) noexcept {
  using simd::splat;
  using simd::vf8;
  using simd::vi8;
  out[3] = base[3];
  if (s.unlit) {
    for (int c = 0; c < 3; ++c) out[c] = base[c];
    return;
  }
  vf8 rgb[3] = {base[0] * lv.ambient[0], base[1] * lv.ambient[1], base[2] * lv.ambient[2]};
  const vf8 pLen = simd::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const vi8 pOk = pLen > splat(0.0f);
  // The selects only where a lane is at the eye (rare): elsewhere they would pick pLen and -p.
  vf8 wLen = pLen, w[3] = {-p[0], -p[1], -p[2]};
  if (simd::bits(pOk) != 0xFFu) [[unlikely]] {
    wLen = simd::select(pOk, pLen, splat(1.0f));
    w[0] = simd::select(pOk, w[0], splat(0.0f));
    w[1] = simd::select(pOk, w[1], splat(0.0f));
    w[2] = simd::select(pOk, w[2], splat(1.0f));
  }
  if (s.hasDirectional)
    shade_detail::addLight8(n, w, wLen, lv.directionalTowards, lv.directionalColour, base, s, lv.specular, rgb);
  if (s.hasPoint) {
    const vf8 toLight[3] = {lv.pointPosition[0] - p[0], lv.pointPosition[1] - p[1], lv.pointPosition[2] - p[2]};
    const vf8 d2 = toLight[0] * toLight[0] + toLight[1] * toLight[1] + toLight[2] * toLight[2];
    const vi8 ok = d2 > splat(0.0f);
    const bool allOk = simd::bits(ok) == 0xFFu;  // (else a lane is at the light: rare)
    const vf8 safeD2 = allOk ? d2 : simd::select(ok, d2, splat(1.0f));
    const vf8 invD = splat(1.0f) / simd::sqrt(safeD2);
    const vf8 l[3] = {toLight[0] * invD, toLight[1] * invD, toLight[2] * invD};
    const vf8 atten = allOk ? invD * invD : simd::select(ok, invD * invD, splat(0.0f));
    const vf8 radiance[3] = {lv.pointColour[0] * atten, lv.pointColour[1] * atten, lv.pointColour[2] * atten};
    shade_detail::addLight8(n, w, wLen, l, radiance, base, s, lv.specular, rgb);
  }
  for (int c = 0; c < 3; ++c) out[c] = rgb[c];
}


}  // namespace cavern::raster
