// Orchestration of the rasterizer's stages for one view: validate, cull, transform, clip, set up,
// scan-convert, shade.
#include "cavern/raster/Rasterizer.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "Clip.h"
#include "Cull.h"
#include "PipelineTypes.h"
#include "Rasterize.h"
#include "Setup.h"
#include "Shade.h"
#include "Srgb.h"
#include "Transform.h"

namespace cavern::raster {

namespace {

ViewConstants makeViewConstants(const View& view) noexcept {
  ViewConstants c;
  c.clipFromEye = view.clipFromEye;
  c.width = view.width;
  c.height = view.height;
  // |px - W/2| = |x/w| W/2 <= GUARD_BAND_PX.
  c.guardX = 2.0 * GUARD_BAND_PX / view.width;
  c.guardY = 2.0 * GUARD_BAND_PX / view.height;
  c.eyePlanes = frustumPlanesInEye(Mat4d(view.clipFromEye));
  c.mode = view.mode;
  c.writeSurface = view.writeSurface && view.mode == ShadingMode::Lit;
  return c;
}

void clearTarget(const View& view, const ViewConstants& c, Target& target) {
  target.resize(c.width, c.height);
  const size_t n = size_t(c.width) * size_t(c.height);
  std::fill(target.colour.begin(), target.colour.end(), packSrgba8(view.clearColour));
  std::fill(target.depth.begin(), target.depth.end(), 0.0f);
  std::fill(target.id.begin(), target.id.end(), NO_PRIMITIVE);
  if (c.mode == ShadingMode::CoverageCount)
    target.count.assign(n, 0u);
  else
    target.count.clear();
  if (c.writeSurface)
    target.surface.assign(n, SurfaceSample{});
  else
    target.surface.clear();
}

bool finiteMatrix(const Mat3f& m) noexcept {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Everything that can be checked without touching the arrays.
bool drawHeaderValid(const DrawItem& d) noexcept {
  if (d.triangleCount == 0) return true;
  return d.positions != nullptr && d.indices != nullptr && d.vertexCount > 0 &&
         isFinite(d.eyeFromModel) && (!d.clipFromModel || isFinite(*d.clipFromModel)) &&
         (d.normals == nullptr || finiteMatrix(d.eyeNormalFromModel));
}

bool indicesValid(const DrawItem& d) noexcept {
  const size_t n = 3 * size_t(d.triangleCount);
  uint32_t largest = 0;
  for (size_t i = 0; i < n; ++i) largest = std::max(largest, d.indices[i]);
  return largest < d.vertexCount;
}

ClipVertex toClipVertex(const TransformedVertex& v) noexcept {
  ClipVertex c;
  c.x = v.clip.x;
  c.y = v.clip.y;
  c.z = v.clip.z;
  c.w = v.clip.w;
  c.varyings[VARYING_EYE_POSITION + 0] = v.eyePosition.x;
  c.varyings[VARYING_EYE_POSITION + 1] = v.eyePosition.y;
  c.varyings[VARYING_EYE_POSITION + 2] = v.eyePosition.z;
  c.varyings[VARYING_EYE_NORMAL + 0] = v.eyeNormal.x;
  c.varyings[VARYING_EYE_NORMAL + 1] = v.eyeNormal.y;
  c.varyings[VARYING_EYE_NORMAL + 2] = v.eyeNormal.z;
  c.varyings[VARYING_UV + 0] = v.uv.x;
  c.varyings[VARYING_UV + 1] = v.uv.y;
  return c;
}

// Renders the triangles of one valid, unculled draw whose vertices are transformed.
class DrawContext {
public:
  DrawContext(const ViewConstants& view, const DrawItem& draw, const TransformedVertex* vertices,
              const FragmentBuffers& buffers, const ShadeContext& shade, Stats& stats) noexcept
      : mView(view), mDraw(draw), mVertices(vertices), mBuffers(buffers), mShade(shade),
        mStats(stats), mViewport{0, 0, view.width, view.height},
        mCoverage(view.mode == ShadingMode::CoverageCount),
        mSingleSided(!mCoverage && !draw.material.doubleSided),
        mFrontSign(frontScreenSign(draw.mirrored)) {}

  void triangle(uint32_t index) noexcept {
    const uint32_t* idx = mDraw.indices + 3 * size_t(index);
    const TransformedVertex& a = mVertices[idx[0]];
    const TransformedVertex& b = mVertices[idx[1]];
    const TransformedVertex& c = mVertices[idx[2]];
    if (a.outcode & b.outcode & c.outcode & OUT_REJECT_MASK) {
      ++mStats.trianglesOutside;
      return;
    }
    ClipVertex poly[CLIP_CAPACITY];
    poly[0] = toClipVertex(a);
    poly[1] = toClipVertex(b);
    poly[2] = toClipVertex(c);
    if (!mDraw.normals) flatNormal(a, b, c, poly);
    const uint32_t primitiveId = mDraw.firstPrimitiveId + index;
    const uint32_t clipPlanes = (a.outcode | b.outcode | c.outcode) & OUT_CLIP_MASK;

    if (!clipPlanes) {
      // Facing from the snapped area, like the coverage itself.
      const SetupResult r = setupTriangle(poly[0], poly[1], poly[2], mSingleSided ? mFrontSign : 0,
                                          mView, mSetup);
      if (r == SetupResult::WrongFacing) {
        ++mStats.trianglesBackfacing;
        return;
      }
      if (r == SetupResult::Degenerate) {
        ++mStats.trianglesDegenerate;
        return;
      }
      if (r == SetupResult::NoSamples) return;
      mSetup.primitiveId = primitiveId;
      mSetup.backFacing = mSetup.screenSign != mFrontSign;
      rasterize();
      ++mStats.trianglesRasterized;
      return;
    }

    // Part of the triangle is outside the near plane or the guard band: its facing comes from
    // the homogeneous orientation (projected areas mean nothing across w = 0), and every piece
    // of the clipped polygon must keep it (a piece flipped by snapping is a sliver: dropped).
    ++mStats.trianglesClipped;
    const double orientation = homogeneousOrientation(a.clip, b.clip, c.clip);
    if (orientation == 0.0 || !std::isfinite(orientation)) {
      ++mStats.trianglesDegenerate;
      return;
    }
    const int screenSign = orientation > 0.0 ? -1 : 1;  // CCW in NDC is negative in pixels
    if (mSingleSided && screenSign != mFrontSign) {
      ++mStats.trianglesBackfacing;
      return;
    }
    const int count = clipPolygon(poly, 3, clipPlanes, mView);
    if (count < 3) {
      ++mStats.trianglesOutside;
      return;
    }
    bool any = false, anyDegenerate = false;
    for (int i = 1; i + 1 < count; ++i) {
      const SetupResult r = setupTriangle(poly[0], poly[i], poly[i + 1], screenSign, mView, mSetup);
      if (r != SetupResult::Ok) {
        anyDegenerate |= r != SetupResult::NoSamples;
        continue;
      }
      mSetup.primitiveId = primitiveId;
      mSetup.backFacing = screenSign != mFrontSign;
      rasterize();
      any = true;
    }
    if (any)
      ++mStats.trianglesRasterized;
    else if (anyDegenerate)
      ++mStats.trianglesDegenerate;
  }

private:
  // A draw without normals shades each triangle with its geometric normal (front side).
  void flatNormal(const TransformedVertex& a, const TransformedVertex& b, const TransformedVertex& c,
                  ClipVertex* poly) const noexcept {
    Vec3d n = glm::cross(Vec3d(b.eyePosition) - Vec3d(a.eyePosition),
                         Vec3d(c.eyePosition) - Vec3d(a.eyePosition));
    if (mDraw.mirrored) n = -n;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) poly[i].varyings[VARYING_EYE_NORMAL + k] = n[k];
  }

  void rasterize() noexcept {
    if (mCoverage)
      mStats.fragmentsShaded += rasterizeCoverage(mSetup, mViewport, mBuffers);
    else
      mStats.fragmentsShaded += rasterizeLit(mSetup, mViewport, mBuffers, mShade);
  }

  const ViewConstants& mView;
  const DrawItem& mDraw;
  const TransformedVertex* mVertices;
  const FragmentBuffers& mBuffers;
  const ShadeContext& mShade;
  Stats& mStats;
  PixelRect mViewport;
  bool mCoverage;
  bool mSingleSided;
  int mFrontSign;
  SetupTriangle mSetup;
};

void addStats(Stats& to, const Stats& s) noexcept {
  to.drawsIn += s.drawsIn;
  to.drawsCulled += s.drawsCulled;
  to.drawsInvalid += s.drawsInvalid;
  to.trianglesIn += s.trianglesIn;
  to.trianglesBackfacing += s.trianglesBackfacing;
  to.trianglesOutside += s.trianglesOutside;
  to.trianglesClipped += s.trianglesClipped;
  to.trianglesDegenerate += s.trianglesDegenerate;
  to.trianglesRasterized += s.trianglesRasterized;
  to.fragmentsShaded += s.fragmentsShaded;
}

void renderView(const View& view, std::span<const DrawItem> draws, Target& target, Stats& s) {
  const bool viewportValid = view.width >= 1 && view.width <= MAX_VIEWPORT_PX && view.height >= 1 &&
                             view.height <= MAX_VIEWPORT_PX;
  if (!viewportValid) {
    target.resize(0, 0);
    target.count.clear();
    target.surface.clear();
    s.drawsInvalid = draws.size();
    return;
  }
  const ViewConstants constants = makeViewConstants(view);
  clearTarget(view, constants, target);
  if (!isFinite(view.clipFromEye)) {
    s.drawsInvalid = draws.size();
    return;
  }

  FragmentBuffers buffers;
  buffers.width = constants.width;
  buffers.colour = target.colour.data();
  buffers.depth = target.depth.data();
  buffers.id = target.id.data();
  buffers.count = target.count.empty() ? nullptr : target.count.data();
  buffers.surface = target.surface.empty() ? nullptr : target.surface.data();

  // Per-thread scratch for transformed vertices, reused across draws and renders.
  thread_local std::vector<TransformedVertex> vertices;
  for (const DrawItem& draw : draws) {
    if (draw.triangleCount == 0) continue;
    if (!drawHeaderValid(draw)) {
      ++s.drawsInvalid;
      continue;
    }
    if (sphereOutsideFrustum(draw, constants.eyePlanes)) {
      ++s.drawsCulled;
      continue;
    }
    if (!indicesValid(draw)) {
      ++s.drawsInvalid;
      continue;
    }
    if (vertices.size() < draw.vertexCount) vertices.resize(draw.vertexCount);
    if (!transformVertices(draw, constants, vertices.data())) {
      ++s.drawsInvalid;
      continue;
    }
    s.trianglesIn += draw.triangleCount;
    const ShadeContext shade = makeShadeContext(view.lights, draw.material, draw.uvs != nullptr);
    DrawContext context(constants, draw, vertices.data(), buffers, shade, s);
    for (uint32_t i = 0; i < draw.triangleCount; ++i) context.triangle(i);
  }
}

}  // namespace

struct Rasterizer::Pool {};

Rasterizer::Rasterizer() = default;
Rasterizer::Rasterizer(RasterizerOptions options) : mThreads(options.threads > 0 ? options.threads : 0) {}
Rasterizer::~Rasterizer() = default;
int Rasterizer::threads() const noexcept { return mThreads; }

void Rasterizer::render(std::span<const ViewJob> jobs) {
  for (const ViewJob& j : jobs)
    if (j.view && j.target) render(*j.view, j.draws, *j.target, j.stats);
}

void Rasterizer::render(const View& view, std::span<const DrawItem> draws, Target& target, Stats* stats) {
  Stats s;
  s.drawsIn = draws.size();
  try {
    renderView(view, draws, target, s);
  } catch (...) {
    // Only allocation can throw (target or scratch memory): report every draw as not drawn.
    s = Stats{};
    s.drawsIn = draws.size();
    s.drawsInvalid = draws.size();
  }
  if (stats) addStats(*stats, s);
}

}  // namespace cavern::raster
