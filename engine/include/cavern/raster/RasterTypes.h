// The rasterizer's whole input contract: views (matrices + viewport), draws (plain arrays), targets.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "cavern/math/Types.h"
#include "cavern/raster/RasterLimits.h"

namespace cavern::raster {

// A CPU texture the rasterizer samples: linear-light RGBA floats, row 0 = glTF's first row (v = 0).
struct TextureView {
  const float* texels = nullptr;  // width * height * 4 floats, linear RGBA
  int width = 0;
  int height = 0;
  bool repeatS = true;  // false: clamp to edge
  bool repeatT = true;
};

struct Material {
  Vec4f baseColour{1.0f};    // linear RGBA factor
  const TextureView* baseColourTexture = nullptr;  // optional, multiplied with the factor
  float specular = 0.25f;    // Blinn-Phong specular weight
  float shininess = 32.0f;   // Blinn-Phong exponent
  bool doubleSided = false;  // false: back faces culled
  bool unlit = false;        // true: base colour only (markers, debug geometry)
};

// One mesh instance to draw in one view. Vertex data are floats in the model frame, small and
// local; eyeFromModel carries the (double-precision, eye-subtracted) placement rounded to float.
struct DrawItem {
  const float* positions = nullptr;  // 3 floats per vertex, model frame, metres
  const float* normals = nullptr;    // 3 floats per vertex, model frame, unit
  const float* uvs = nullptr;        // 2 floats per vertex, or nullptr
  const uint32_t* indices = nullptr; // 3 per triangle, counter-clockwise front faces
  uint32_t vertexCount = 0;
  uint32_t triangleCount = 0;
  uint32_t firstPrimitiveId = 0;     // id-AOV value of triangle 0; triangle i gets first + i
  Mat4f eyeFromModel{1.0f};          // affine
  // clipFromEye * eyeFromModel, multiplied in double by the caller (from its double set-up) and
  // rounded once; empty: the rasterizer multiplies the float matrices in double itself.
  std::optional<Mat4f> clipFromModel;
  Mat3f eyeNormalFromModel{1.0f};    // inverse transpose of eyeFromModel's linear part
  bool mirrored = false;             // det(eyeFromModel) < 0: front faces turn clockwise
  Vec3f boundsCentre{0.0f};          // bounding sphere, model frame
  float boundsRadius = -1.0f;        // < 0: no bounds, never culled as a whole
  Material material;
};

struct DirectionalLight {
  Vec3f towardsLight{0.0f, 0.0f, 1.0f};  // unit, eye frame
  Vec3f colour{0.0f};                     // linear radiance scale
};

struct PointLight {
  Vec3f position{0.0f};  // eye frame, metres
  Vec3f colour{0.0f};    // linear intensity at 1 m (inverse-square falloff)
};

struct Lights {
  Vec3f ambient{0.05f};
  DirectionalLight directional;
  PointLight point;
};

// What the rasterizer writes besides colour.
enum class ShadingMode : uint8_t {
  Lit,            // Blinn-Phong per pixel, depth test, colour + depth + id
  CoverageCount,  // no depth test, no culling of back faces: count[] += 1 per covered pixel
};

struct View {
  Mat4f clipFromEye{1.0f};  // reversed-Z, infinite far; x/w, y/w in [-1,1] across the viewport
  int width = 0;            // viewport, pixels; pixel (0,0) is the top-left, centres at +0.5
  int height = 0;           // (1..MAX_VIEWPORT_PX each, else nothing is drawn)
  Lights lights;
  Vec4f clearColour{0.0f, 0.0f, 0.0f, 1.0f};  // linear
  ShadingMode mode = ShadingMode::Lit;
  bool writeSurface = false;  // Lit mode: also fill Target::surface (visible surface per pixel)
};

// The visible surface at one pixel centre, perspective-correctly interpolated (Target::surface).
// Background pixels are all zero (test Target::id against NO_PRIMITIVE).
struct SurfaceSample {
  Vec3f eyePosition{0.0f};  // eye frame, metres; its length is the Euclidean distance to the eye
  Vec3f eyeNormal{0.0f};    // eye frame, unit, facing the viewer side that was rendered
  Vec2f uv{0.0f};           // texture coordinates (0 when the draw has none)
};

// Render target for one view. Colour is sRGB-encoded RGBA8 (R in the low byte).
struct Target {
  int width = 0;
  int height = 0;
  std::vector<uint32_t> colour;  // width*height, row 0 = top
  std::vector<float> depth;      // reversed-Z (n/w): 0 = background / infinitely far
  std::vector<uint32_t> id;      // primitive id, NO_PRIMITIVE where empty
  std::vector<uint32_t> count;   // CoverageCount mode only (empty otherwise)
  std::vector<SurfaceSample> surface;  // View::writeSurface only (empty otherwise)

  // Sets the size and sizes colour, depth and id to w*h (contents unspecified until rendered).
  void resize(int w, int h);
};

// What one render did; Rasterizer::render adds its counts to the caller's Stats.
struct Stats {
  uint64_t drawsIn = 0;              // draws passed to render
  uint64_t drawsCulled = 0;          // bounding sphere outside a frustum plane: not looked at further
  uint64_t drawsInvalid = 0;         // skipped: null arrays, index >= vertexCount, non-finite data
  uint64_t trianglesIn = 0;          // triangles of the draws that were neither culled nor invalid
  uint64_t trianglesBackfacing = 0;  // culled as back faces (Lit mode, single-sided materials)
  uint64_t trianglesOutside = 0;     // entirely outside one frustum plane (or clipped away)
  uint64_t trianglesClipped = 0;     // needed clipping against the near or guard-band planes
  uint64_t trianglesDegenerate = 0;  // zero area after snapping (or clipped to slivers)
  uint64_t trianglesRasterized = 0;  // reached scan conversion with at least one pixel-sized part
  uint64_t fragmentsShaded = 0;      // Lit: fragments that passed the depth test; else covered samples
};

}  // namespace cavern::raster
