// Shading stage: per-pixel Blinn-Phong with a directional and a point light, textured base colour.
#include "Shade.h"

#include <bit>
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
  if (material.shininess >= 1.0f && material.shininess <= float(MAX_WHOLE_SHININESS) &&
      material.shininess == std::floor(material.shininess))
    s.wholeShininess = int(material.shininess);
  if (const int half = s.wholeShininess >> 1; s.wholeShininess == 1 || (half > 0 && (half & (half - 1)) == 0))
    s.halfPowerSquarings = half > 0 ? std::countr_zero(unsigned(half)) : 0;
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

}  // namespace cavern::raster
