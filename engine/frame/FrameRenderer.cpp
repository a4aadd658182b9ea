// Frame rendering: per-wall, per-eye views from one head sample, rendered as one rasterizer batch.
#include "cavern/frame/FrameRenderer.h"

#include <chrono>

#include "cavern/display/Projection.h"

namespace cavern {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

FrameRenderer::FrameRenderer(const DisplayConfig& display, const Scene& scene, FrameRendererOptions opts)
    : mDisplay(&display), mDraws(scene), mBackground(scene.background), mOptions(opts),
      mRasterizer(raster::RasterizerOptions{opts.threads}) {}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::render(const Pose& roomFromHead, Frame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  const DisplayConfig& d = *mDisplay;
  const Viewer viewer{roomFromHead, d.viewer.eyes};
  const std::vector<Eye> eyes = viewer.eyes.eyes();
  frame.roomFromHead = roomFromHead;
  frame.views.resize(d.walls.size() * eyes.size());
  mDrawLists.resize(frame.views.size());
  mRasterViews.resize(frame.views.size());
  mJobs.resize(frame.views.size());
  size_t k = 0;
  for (size_t w = 0; w < d.walls.size(); ++w) {
    const WallConfig& wall = d.walls[w];
    const Screen screen = d.screenInRoom(wall, roomFromHead);
    for (Eye e : eyes) {
      WallEyeView& v = frame.views[k];
      v.wall = static_cast<int>(w);
      v.eye = e;
      v.view = computeViewSpec(screen, viewer.eyeInRoom(e), e, d.viewer.nearCap);
      v.stats = raster::Stats{};
      raster::View& rv = mRasterViews[k];
      std::vector<raster::DrawItem>& draws = mDrawLists[k];
      draws.clear();
      if (v.view.visible) {
        // Visible: the scene's draws for this eye. Not visible (eye on or behind the plane):
        // never rendered, never mirrored; a cleared image.
        mDraws.build(v.view, draws);
        rv = rasterView(v.view, wall.pixelWidth, wall.pixelHeight, mDraws.lights(v.view), mBackground);
      } else {
        rv = raster::View{};
        rv.width = wall.pixelWidth;
        rv.height = wall.pixelHeight;
        rv.clearColour = mBackground;
      }
      rv.samples = mOptions.samples;
      rv.writeDepth = mOptions.depth;
      rv.writeIds = mOptions.ids;
      mJobs[k] = raster::ViewJob{&rv, draws, &v.target, &v.stats};
      ++k;
    }
  }
  mRasterizer.render(mJobs);
  for (WallEyeView& v : frame.views)
    v.renderMs = double(v.stats.nsFrontEnd + v.stats.nsRaster + v.stats.nsResolve) * 1e-6;
  frame.renderMs = msSince(t0);
}

}  // namespace cavern
