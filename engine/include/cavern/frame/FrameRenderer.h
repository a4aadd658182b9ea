// Renders one frame: every wall and every eye of a display, from one head sample, with timings.
#pragma once

#include <vector>

#include "cavern/display/DisplayConfig.h"
#include "cavern/display/ViewSpec.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/raster/Rasterizer.h"

namespace cavern {

// One wall seen by one eye.
struct WallEyeView {
  int wall = 0;             // index into DisplayConfig::walls
  Eye eye = Eye::Mono;
  ViewSpec view;            // the projection used (visible == false: not rendered, cleared)
  raster::Target target;    // the rendered image (width x height of the wall)
  raster::Stats stats;
  double renderMs = 0.0;    // thread time spent on this view (all stages, all threads), ms
};

struct Frame {
  Pose roomFromHead;        // the one head sample every wall of the frame uses
  std::vector<WallEyeView> views;  // wall-major, then eye (left, right)
  double renderMs = 0.0;    // wall-clock time for the whole frame
};

struct FrameRendererOptions {
  int threads = 0;        // rasterizer threads (the calling thread is one of them); 0 or 1: inline
  bool depth = true;      // fill each view's Target::depth (eye-distance AOVs need it)
  bool ids = true;        // fill each view's Target::id
  int samples = 1;        // anti-aliasing samples per pixel: 1, 4 or 16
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

  const DisplayConfig& display() const noexcept { return *mDisplay; }

private:
  const DisplayConfig* mDisplay;
  SceneDraws mDraws;
  Vec4f mBackground;
  FrameRendererOptions mOptions;
  raster::Rasterizer mRasterizer;
  std::vector<std::vector<raster::DrawItem>> mDrawLists;  // per view, reused
  std::vector<raster::View> mRasterViews;
  std::vector<raster::ViewJob> mJobs;
};

}  // namespace cavern
