// Shading stage: per-pixel Blinn-Phong with a directional and a point light, textured base colour.
#include "Shade.h"

#include <cmath>

#include "TextureSampler.h"

namespace cavern::raster {

namespace {

bool nonZero(const Vec3f& c) noexcept { return c.x != 0.0f || c.y != 0.0f || c.z != 0.0f; }

}  // namespace

ShadeContext makeShadeContext(const Lights& lights, const Material& material, bool hasUvs) noexcept {
  ShadeContext s;
  s.ambient = lights.ambient;
  const Vec3d towards(lights.directional.towardsLight);
  const double len = glm::length(towards);
  s.hasDirectional = nonZero(lights.directional.colour) && len > 0.0 && std::isfinite(len);
  if (s.hasDirectional) s.directionalTowards = Vec3f(towards / len);
  s.directionalColour = lights.directional.colour;
  s.pointPosition = lights.point.position;
  s.pointColour = lights.point.colour;
  s.hasPoint = nonZero(lights.point.colour);
  s.baseColour = material.baseColour;
  s.texture = hasUvs && material.baseColourTexture && isUsable(*material.baseColourTexture)
                  ? material.baseColourTexture
                  : nullptr;
  s.specular = material.specular;
  s.shininess = material.shininess;
  s.unlit = material.unlit;
  return s;
}

namespace {

// Adds one light's diffuse and specular terms.
void addLight(const Vec3f& n, const Vec3f& v, const Vec3f& l, const Vec3f& radiance,
              const Vec3f& base, const ShadeContext& s, Vec3f& rgb) noexcept {
  const float nDotL = glm::dot(n, l);
  if (!(nDotL > 0.0f)) return;
  float spec = 0.0f;
  if (s.specular != 0.0f) {
    const Vec3f h = l + v;
    const float hLen = glm::length(h);
    if (hLen > 0.0f) {
      const float nDotH = glm::dot(n, h) / hLen;
      spec = s.specular * std::pow(nDotH > 0.0f ? nDotH : 0.0f, s.shininess);
    }
  }
  rgb += radiance * (base * nDotL + Vec3f(spec));
}

}  // namespace

Vec4f lightSurface(const ShadeContext& s, const Vec4f& base, const Vec3f& p, const Vec3f& n) noexcept {
  if (s.unlit) return base;
  const Vec3f baseRgb(base);
  Vec3f rgb = baseRgb * s.ambient;
  const float pLen = glm::length(p);
  const Vec3f v = pLen > 0.0f ? -p / pLen : Vec3f(0.0f, 0.0f, 1.0f);
  if (s.hasDirectional) addLight(n, v, s.directionalTowards, s.directionalColour, baseRgb, s, rgb);
  if (s.hasPoint) {
    const Vec3f toLight = s.pointPosition - p;
    const float d2 = glm::dot(toLight, toLight);
    if (d2 > 0.0f) {
      const Vec3f l = toLight / std::sqrt(d2);
      addLight(n, v, l, s.pointColour / d2, baseRgb, s, rgb);
    }
  }
  return Vec4f(rgb, base.a);
}

Vec4f shadeFragment(const ShadeContext& s, const Vec3f& p, const Vec3f& n, const Vec2f& uv) noexcept {
  Vec4f base = s.baseColour;
  if (s.texture) base *= sampleBilinear(*s.texture, uv.x, uv.y);
  return lightSurface(s, base, p, n);
}

namespace {

using simd::splat;
using simd::vf8;
using simd::vi8;

void addLight8(const vf8 n[3], const vf8 v[3], const vf8 l[3], const vf8 radiance[3], const vf8 base[3],
               const ShadeContext& s, vf8 rgb[3]) noexcept {
  const vf8 nDotL = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
  const vi8 lit = nDotL > splat(0.0f);
  if (!simd::bits(lit)) return;
  vf8 spec = splat(0.0f);
  if (s.specular != 0.0f) {
    const vf8 h[3] = {l[0] + v[0], l[1] + v[1], l[2] + v[2]};
    const vf8 hLen = simd::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const vi8 hOk = hLen > splat(0.0f);
    const vf8 nDotH = (n[0] * h[0] + n[1] * h[1] + n[2] * h[2]) / simd::select(hOk, hLen, splat(1.0f));
    spec = simd::select(hOk, splat(s.specular) * simd::powUnit(simd::vmin(nDotH, splat(1.0f)), s.shininess),
                        splat(0.0f));
  }
  for (int c = 0; c < 3; ++c)
    rgb[c] += simd::select(lit, radiance[c] * (base[c] * nDotL + spec), splat(0.0f));
}

}  // namespace

void lightSurface8(const ShadeContext& s, const vf8 base[4], const vf8 p[3], const vf8 n[3],
                   vf8 out[4]) noexcept {
  out[3] = base[3];
  if (s.unlit) {
    for (int c = 0; c < 3; ++c) out[c] = base[c];
    return;
  }
  vf8 rgb[3] = {base[0] * splat(s.ambient.x), base[1] * splat(s.ambient.y), base[2] * splat(s.ambient.z)};
  const vf8 pLen = simd::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const vi8 pOk = pLen > splat(0.0f);
  const vf8 invP = splat(-1.0f) / simd::select(pOk, pLen, splat(1.0f));
  const vf8 v[3] = {simd::select(pOk, p[0] * invP, splat(0.0f)), simd::select(pOk, p[1] * invP, splat(0.0f)),
                    simd::select(pOk, p[2] * invP, splat(1.0f))};
  if (s.hasDirectional) {
    const vf8 l[3] = {splat(s.directionalTowards.x), splat(s.directionalTowards.y), splat(s.directionalTowards.z)};
    const vf8 radiance[3] = {splat(s.directionalColour.x), splat(s.directionalColour.y),
                             splat(s.directionalColour.z)};
    addLight8(n, v, l, radiance, base, s, rgb);
  }
  if (s.hasPoint) {
    const vf8 toLight[3] = {splat(s.pointPosition.x) - p[0], splat(s.pointPosition.y) - p[1],
                            splat(s.pointPosition.z) - p[2]};
    const vf8 d2 = toLight[0] * toLight[0] + toLight[1] * toLight[1] + toLight[2] * toLight[2];
    const vi8 ok = d2 > splat(0.0f);
    const vf8 safeD2 = simd::select(ok, d2, splat(1.0f));
    const vf8 invD = splat(1.0f) / simd::sqrt(safeD2);
    const vf8 l[3] = {toLight[0] * invD, toLight[1] * invD, toLight[2] * invD};
    const vf8 atten = simd::select(ok, splat(1.0f) / safeD2, splat(0.0f));
    const vf8 radiance[3] = {splat(s.pointColour.x) * atten, splat(s.pointColour.y) * atten,
                             splat(s.pointColour.z) * atten};
    addLight8(n, v, l, radiance, base, s, rgb);
  }
  for (int c = 0; c < 3; ++c) out[c] = rgb[c];
}

}  // namespace cavern::raster
