// Renders one frame: every wall and every eye of a display, from one head sample, with timings.
#pragma once

#include <cstdint>
#include <vector>

#include "cavern/display/DisplayConfig.h"
#include "cavern/display/ViewSpec.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/raster/Rasterizer.h"

namespace cavern {

// How a view's image was made.
enum class ViewWork : uint8_t {
  Rasterized,    // drawn by the rasterizer
  ClearedEmpty,  // nothing in its frustum (no draws, or not visible): cleared here, no rasterizer
  Copied,        // pixel-identical view to an earlier one of the frame (copiedFrom): its image copied
};

// One wall seen by one eye.
struct WallEyeView {
  int wall = 0;             // index into DisplayConfig::walls
  Eye eye = Eye::Mono;
  ViewSpec view;            // the projection used (visible == false: not rendered, cleared)
  raster::Target target;    // the rendered image (width x height of the wall)
  raster::Stats stats;
  double renderMs = 0.0;    // thread time spent on this view (all stages, all threads), ms
                            // (0 for ClearedEmpty and Copied views)
  ViewWork work = ViewWork::Rasterized;
  int copiedFrom = -1;      // Copied: index into Frame::views of the view rendered (stats are its)
};

struct Frame {
  Pose roomFromHead;        // the one head sample every wall of the frame uses
  std::vector<WallEyeView> views;  // wall-major, then eye (left, right)
  double renderMs = 0.0;    // wall-clock time for the whole frame
  int samples = 1;          // anti-aliasing samples per pixel the frame was rendered with
  double resolutionScale = 1.0;  // each view is round(pixels * scale) of its wall (>= 1 px)
  int viewsRasterized = 0, viewsCleared = 0, viewsCopied = 0;  // counts of views by ViewWork
};

struct FrameRendererOptions {
  int threads = 0;        // rasterizer threads (the calling thread is one of them); 0 or 1: inline
  bool depth = true;      // fill each view's Target::depth (eye-distance AOVs need it)
  bool ids = true;        // fill each view's Target::id
  int samples = 1;        // anti-aliasing samples per pixel: 1, 4 or 16
  // Skip work that cannot change a pixel (images stay bit-identical to rendering every view):
  bool skipEmpty = true;       // a view with no draws is cleared without the rasterizer
  bool shareIdentical = true;  // a view identical to an earlier one of the frame (same ViewSpec and
                               // pixel size: same draws, lights and pixels) is rendered once, copied
};

class FrameRenderer {
public:
  FrameRenderer(const DisplayConfig& display, const Scene& scene, FrameRendererOptions opts = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders every wall and eye for the head pose into `frame` (its targets are reused).
  // Deterministic: the same pose gives bit-identical images whatever the thread count.
  void render(const Pose& roomFromHead, Frame& frame);

  // The scene was edited between frames (never during render): refreshes the draws built from it.
  void sceneChanged(const SceneChange& what) { mDraws.sceneChanged(what); }

  const DisplayConfig& display() const noexcept { return *mDisplay; }

  // Run-time quality (the frame loop's degradation): samples 1, 4 or 16 (others are ignored);
  // scale in (0, 1] renders each wall at round(pixels * scale) (at least 1 px), the views'
  // projections unchanged (the presenter upscales). Take effect at the next render().
  void setSamples(int samples) noexcept;
  void setResolutionScale(double scale) noexcept;
  int samples() const noexcept { return mOptions.samples; }
  double resolutionScale() const noexcept { return mScale; }
  // The pixel size a wall is rendered at under the current resolution scale.
  int scaledPixels(int pixels) const noexcept;

private:
  const DisplayConfig* mDisplay;
  SceneDraws mDraws;
  Vec4f mBackground;
  FrameRendererOptions mOptions;
  double mScale = 1.0;
  uint32_t mClearPacked = 0;      // the background as the rasterizer writes it (sRGB RGBA8)
  raster::Rasterizer mRasterizer;
  std::vector<std::vector<raster::DrawItem>> mDrawLists;  // per view, reused
  std::vector<raster::View> mRasterViews;
  std::vector<raster::ViewJob> mJobs;
};

}  // namespace cavern
