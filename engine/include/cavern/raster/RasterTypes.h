// The rasterizer's whole input contract: views (matrices + viewport), draws (plain arrays), targets.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "cavern/math/Types.h"
#include "cavern/raster/RasterLimits.h"

namespace cavern::raster {

// How texture coordinates outside [0, 1] wrap (glTF / OpenGL sampler wrap modes).
enum class WrapMode : uint8_t { Repeat, ClampToEdge, MirroredRepeat };

// Minification filter. Magnification is Nearest for Nearest, else bilinear.
//   Nearest:   the texel containing the sample, level 0
//   Bilinear:  bilinear in level 0 (no mipmaps: aliases when minified)
//   Trilinear: bilinear in the two mip levels around the level of detail, blended linearly
enum class TextureFilter : uint8_t { Nearest, Bilinear, Trilinear };

// One level of a mip chain: linear-light RGBA floats, row 0 = glTF's first row (v = 0).
struct TextureLevel {
  const float* texels = nullptr;  // width * height * 4 floats
  int width = 0;
  int height = 0;
};

// A CPU texture the rasterizer samples. Texels are linear light (sRGB images are decoded at load,
// so filtering happens in linear light: sRGB-correct sampling). Level 0 is texels/width/height;
// levels[0..levelCount) is the full chain including level 0 (levelCount 0: level 0 only).
struct TextureView {
  const float* texels = nullptr;  // width * height * 4 floats, linear RGBA (level 0)
  int width = 0;
  int height = 0;
  bool repeatS = true;  // legacy: used only when wrapS/wrapT are left at their default
  bool repeatT = true;  //   and set false (clamp to edge)
  WrapMode wrapS = WrapMode::Repeat;
  WrapMode wrapT = WrapMode::Repeat;
  TextureFilter filter = TextureFilter::Trilinear;
  const TextureLevel* levels = nullptr;
  int levelCount = 0;
};

// Classic-pipeline shading models (OpenGL's flat / smooth shading, and per-pixel Phong).
//   Flat:    one colour per triangle: lighting at the centroid with the face normal
//   Gouraud: lighting at the three vertices, colour interpolated perspective-correctly
//   Phong:   per-pixel Blinn-Phong with the interpolated, renormalized normal
// Textures: Flat and Gouraud multiply the lit colour by the texel per pixel (OpenGL's
// GL_MODULATE, specular included); Phong multiplies the base colour before lighting (the
// specular highlight stays untextured).
enum class ShadingModel : uint8_t { Flat, Gouraud, Phong };

// glTF alphaMode: Opaque ignores alpha; Mask discards fragments with alpha < alphaCutoff; Blend
// draws after every opaque draw, draws sorted back to front, "over" in linear light; blended
// fragments write neither depth nor id (Target::id keeps the opaque surface behind them).
enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

struct Material {
  Vec4f baseColour{1.0f};    // linear RGBA factor
  const TextureView* baseColourTexture = nullptr;  // optional, multiplied with the factor
  float specular = 0.25f;    // Blinn-Phong specular weight
  float shininess = 32.0f;   // Blinn-Phong exponent
  bool doubleSided = false;  // false: back faces culled
  bool unlit = false;        // true: base colour only (markers, debug geometry)
  ShadingModel shading = ShadingModel::Phong;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;  // AlphaMode::Mask only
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
  // Samples per pixel: 1, 4 or 16 (positions in SamplePattern.h); other values draw nothing.
  // Colour is resolved per pixel (box filter in linear light); depth, id and surface are those
  // of sample 0. CoverageCount mode counts per sample (Target::count has width*height*samples).
  int samples = 1;
  bool writeDepth = true;  // false: Target::depth is left empty (colour-only frames are faster)
  bool writeIds = true;    // false: Target::id is left empty
  // Global overrides of every material's shading model and every texture's filter (benchmarks,
  // debugging); empty: per material / per texture.
  std::optional<ShadingModel> shadingOverride;
  std::optional<TextureFilter> filterOverride;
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
  std::vector<uint32_t> count;   // CoverageCount mode only: per sample, index pixel*samples+s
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
  uint64_t tilesCovered = 0;         // tiles at least one triangle was binned to
  uint64_t tilesEmpty = 0;           // tiles nothing covers: cleared only (no raster, no resolve)
  uint64_t blocksOccluded = 0;       // 8x8 blocks skipped by the hierarchical (min/max) depth test
  // Time per stage, nanoseconds: wall-clock intervals around each job, summed over threads (so
  // cheap to take; under load they include time a thread was preempted and can exceed process
  // CPU time): transform + cull + clip + set-up + binning; rasterize + depth + shade; resolve
  // (sample resolve, sRGB output, clears of empty tiles).
  uint64_t nsFrontEnd = 0;
  uint64_t nsRaster = 0;
  uint64_t nsResolve = 0;
};

}  // namespace cavern::raster
