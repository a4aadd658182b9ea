// What a frame's stages cost in seconds: as measured (live runs), or modelled (tests, so their timing never depends on this machine).
#pragma once

#include "cavern/frame/FrameRenderer.h"

namespace cavern {

// What one frame's render did (0 views: the last frame was re-presented, nothing rendered).
struct RenderWork {
  int viewsRasterized = 0;
  int viewsCleared = 0;
  int viewsCopied = 0;
  double pixelsRasterized = 0;  // pixels of the rasterized views
  int samples = 1;
  double scale = 1.0;
};

// The scheduler charges each stage what the model says: it advances its clock to the stage's
// start plus the returned seconds (a real clock is already there when the model returns what was
// measured). Cold boundary: two calls per frame.
class FrameCostModel {
public:
  virtual ~FrameCostModel() = default;
  virtual double renderSeconds(const RenderWork& work, double measuredS) = 0;
  // Compose (upscale, overlay) and hand to the presenter.
  virtual double presentSeconds(const RenderWork& work, double measuredS) = 0;
};

// The default: what the stage took on the host clock.
class MeasuredCost final : public FrameCostModel {
public:
  double renderSeconds(const RenderWork&, double measuredS) override { return measuredS; }
  double presentSeconds(const RenderWork&, double measuredS) override { return measuredS; }
};

// A fixed per-frame cost plus a cost per rasterized pixel-sample: a synthetic load for tests and
// for demonstrating the degradation path. Mutable so a test can make the load heavier or lighter.
class LinearCost final : public FrameCostModel {
public:
  double fixedS = 0.0;           // per rendered frame
  double perPixelSampleS = 0.0;  // per rasterized pixel and sample
  double perViewS = 0.0;         // per rasterized view
  double presentS = 0.0;         // per present

  double renderSeconds(const RenderWork& work, double) override {
    if (work.viewsRasterized + work.viewsCleared + work.viewsCopied == 0) return 0.0;
    return fixedS + perViewS * work.viewsRasterized + perPixelSampleS * work.pixelsRasterized * work.samples;
  }
  double presentSeconds(const RenderWork&, double) override { return presentS; }
};

}  // namespace cavern
