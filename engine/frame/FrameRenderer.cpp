// Frame rendering: per-wall, per-eye views from one head sample, rendered as one rasterizer batch.
#include "cavern/frame/FrameRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cavern/display/Projection.h"

namespace cavern {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool samePlane(const Plane& a, const Plane& b) noexcept { return a.normal == b.normal && a.offset == b.offset; }

// Two views give the same pixels when everything SceneDraws and the rasterizer read from them is
// equal (the eye label aside): the same draws, lights, matrices and viewport.
bool sameView(const ViewSpec& a, const ViewSpec& b) noexcept {
  if (a.visible != b.visible || a.eyeInRoom != b.eyeInRoom || a.eyeFromRoom != b.eyeFromRoom ||
      a.clipFromEye != b.clipFromEye || a.left != b.left || a.right != b.right || a.bottom != b.bottom ||
      a.top != b.top || a.nearPlane != b.nearPlane || a.distance != b.distance)
    return false;
  for (size_t i = 0; i < a.roomPlanes.size(); ++i)
    if (!samePlane(a.roomPlanes[i], b.roomPlanes[i])) return false;
  return true;
}
}  // namespace

FrameRenderer::FrameRenderer(const DisplayConfig& display, const Scene& scene, FrameRendererOptions opts)
    : mDisplay(&display), mDraws(scene), mBackground(scene.background), mOptions(opts),
      mRasterizer(raster::RasterizerOptions{opts.threads}) {
  // The background exactly as the rasterizer encodes a clear (one empty 1x1 view).
  raster::View probe;
  probe.width = probe.height = 1;
  probe.clearColour = mBackground;
  probe.writeDepth = probe.writeIds = false;
  raster::Target t;
  mRasterizer.render(probe, {}, t);
  mClearPacked = t.colour.empty() ? 0u : t.colour[0];
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::setSamples(int samples) noexcept {
  if (samples == 1 || samples == 4 || samples == 16) mOptions.samples = samples;
}

void FrameRenderer::setResolutionScale(double scale) noexcept {
  if (scale > 0.0 && scale <= 1.0) mScale = scale;
}

int FrameRenderer::scaledPixels(int pixels) const noexcept {
  if (mScale == 1.0) return pixels;
  return std::max(1, static_cast<int>(std::lround(pixels * mScale)));
}

void FrameRenderer::render(const Pose& roomFromHead, Frame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  const DisplayConfig& d = *mDisplay;
  const Viewer viewer{roomFromHead, d.viewer.eyes};
  const std::vector<Eye> eyes = viewer.eyes.eyes();
  frame.roomFromHead = roomFromHead;
  frame.samples = mOptions.samples;
  frame.resolutionScale = mScale;
  frame.viewsRasterized = frame.viewsCleared = frame.viewsCopied = 0;
  frame.views.resize(d.walls.size() * eyes.size());
  mDrawLists.resize(frame.views.size());
  mRasterViews.resize(frame.views.size());
  mJobs.clear();
  size_t k = 0;
  for (size_t w = 0; w < d.walls.size(); ++w) {
    const WallConfig& wall = d.walls[w];
    const int width = scaledPixels(wall.pixelWidth), height = scaledPixels(wall.pixelHeight);
    const Screen screen = d.screenInRoom(wall, roomFromHead);
    for (Eye e : eyes) {
      WallEyeView& v = frame.views[k];
      v.wall = static_cast<int>(w);
      v.eye = e;
      v.view = computeViewSpec(screen, viewer.eyeInRoom(e), e, d.viewer.nearCap);
      v.stats = raster::Stats{};
      v.renderMs = 0.0;
      v.work = ViewWork::Rasterized;
      v.copiedFrom = -1;
      if (mOptions.shareIdentical) {
        for (size_t j = 0; j < k; ++j) {
          const WallEyeView& u = frame.views[j];
          const WallConfig& uw = d.walls[u.wall];
          if (u.work != ViewWork::Copied && scaledPixels(uw.pixelWidth) == width &&
              scaledPixels(uw.pixelHeight) == height && sameView(u.view, v.view)) {
            v.work = ViewWork::Copied;
            v.copiedFrom = static_cast<int>(j);
            break;
          }
        }
        if (v.work == ViewWork::Copied) {
          ++k;
          continue;
        }
      }
      raster::View& rv = mRasterViews[k];
      std::vector<raster::DrawItem>& draws = mDrawLists[k];
      draws.clear();
      if (v.view.visible) {
        // Visible: the scene's draws for this eye. Not visible (eye on or behind the plane):
        // never rendered, never mirrored; a cleared image.
        mDraws.build(v.view, draws);
        rv = rasterView(v.view, width, height, mDraws.lights(v.view), mBackground);
      } else {
        rv = raster::View{};
        rv.width = width;
        rv.height = height;
        rv.clearColour = mBackground;
      }
      rv.samples = mOptions.samples;
      rv.writeDepth = mOptions.depth;
      rv.writeIds = mOptions.ids;
      if (mOptions.skipEmpty && draws.empty()) {
        // What the rasterizer writes for a view without draws: the clear colour, depth 0 (far),
        // NO_PRIMITIVE ids, buffers not asked for left empty.
        const size_t n = size_t(width) * size_t(height);
        raster::Target& t = v.target;
        t.width = width;
        t.height = height;
        t.colour.assign(n, mClearPacked);
        if (rv.writeDepth) t.depth.assign(n, 0.0f); else t.depth.clear();
        if (rv.writeIds) t.id.assign(n, raster::NO_PRIMITIVE); else t.id.clear();
        t.count.clear();
        t.surface.clear();
        v.work = ViewWork::ClearedEmpty;
      } else {
        mJobs.push_back(raster::ViewJob{&rv, draws, &v.target, &v.stats});
      }
      ++k;
    }
  }
  if (!mJobs.empty()) mRasterizer.render(mJobs);
  for (WallEyeView& v : frame.views) {
    if (v.work == ViewWork::Rasterized) {
      v.renderMs = double(v.stats.nsFrontEnd + v.stats.nsRaster + v.stats.nsResolve) * 1e-6;
      ++frame.viewsRasterized;
    } else if (v.work == ViewWork::ClearedEmpty) {
      ++frame.viewsCleared;
    } else {
      const WallEyeView& src = frame.views[size_t(v.copiedFrom)];
      v.target = src.target;
      v.stats = src.stats;
      ++frame.viewsCopied;
    }
  }
  frame.renderMs = msSince(t0);
}

}  // namespace cavern
