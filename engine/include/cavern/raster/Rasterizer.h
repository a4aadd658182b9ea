// The shared software rasterizer: renders draws into targets, one view (any wall, any eye) or many.
#pragma once

#include <memory>
#include <span>

#include "cavern/raster/RasterTypes.h"

namespace cavern::raster {

struct RasterizerOptions {
  // Worker threads of the rasterizer's persistent pool. 0: everything runs on the calling
  // thread. Output is bit-identical whatever the count.
  int threads = 0;
};

// One view to render in a batch: the view, its draws (alive until render returns), the target
// it is rendered into, and optionally Stats to add its counts to.
struct ViewJob {
  const View* view = nullptr;
  std::span<const DrawItem> draws;
  Target* target = nullptr;
  Stats* stats = nullptr;
};

class Rasterizer {
public:
  Rasterizer();
  explicit Rasterizer(RasterizerOptions options);
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  // Clears target (resizing it to the view) and renders every draw. Never throws; invalid draws
  // (null arrays, out-of-range indices, non-finite matrices) are skipped and counted.
  //
  // Per draw: bounding-sphere culling against the near and side planes of clipFromEye, then
  // eye = eyeFromModel * position and clip = clipFromModel * position in float (clipFromModel
  // composed in double once per draw), back-face culling (Lit mode, single-sided materials;
  // DrawItem::mirrored flips the front winding), homogeneous clipping against the near plane
  // and the guard band, snapping to SUBPIXEL_BITS, top-left fill rule, depth test GREATER on
  // n/w (cleared to 0), shading per Material (flat, Gouraud or per-pixel Blinn-Phong), alpha
  // test and back-to-front blending. In CoverageCount mode there is no depth test and no
  // back-face culling: count[] += 1 per covered sample. A draw that is culled is not inspected
  // for invalid indices or vertices. stats, when given, is added to (not reset).
  void render(const View& view, std::span<const DrawItem> draws, Target& target, Stats* stats = nullptr);

  // Renders every job; the pool shares the work (binning of one view overlaps rasterizing
  // the tiles of another). Each job gives exactly what render() would give it alone.
  void render(std::span<const ViewJob> jobs);

  int threads() const noexcept;

private:
  struct Pool;
  std::unique_ptr<Pool> mPool;
  int mThreads = 0;
};

}  // namespace cavern::raster
