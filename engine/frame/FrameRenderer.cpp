// Frame rendering: per-wall, per-eye views from one head sample, spread over a small worker pool.
#include "cavern/frame/FrameRenderer.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "cavern/display/Projection.h"

namespace cavern {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

// A persistent pool: each frame, workers pull view indices from an atomic cursor.
struct FrameRenderer::Workers {
  std::vector<std::thread> threads;
  std::vector<std::vector<raster::DrawItem>> scratch;
  std::mutex mutex;
  std::condition_variable wake, done;
  std::atomic<size_t> cursor{0};
  size_t generation = 0, finished = 0;
  bool stop = false;
  Frame* frame = nullptr;
  FrameRenderer* owner = nullptr;

  void run(size_t self) {
    size_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return stop || generation != seen; });
        if (stop) return;
        seen = generation;
      }
      for (;;) {
        const size_t i = cursor.fetch_add(1);
        if (i >= frame->views.size()) break;
        owner->renderView(frame->views[i], scratch[self]);
      }
      std::lock_guard lock(mutex);
      if (++finished == threads.size()) done.notify_one();
    }
  }
};

FrameRenderer::FrameRenderer(const DisplayConfig& display, const Scene& scene, FrameRendererOptions opts)
    : mDisplay(&display), mDraws(scene), mBackground(scene.background) {
  if (opts.threads > 0) {
    mWorkers = std::make_unique<Workers>();
    mWorkers->owner = this;
    mWorkers->scratch.resize(opts.threads);
    for (int i = 0; i < opts.threads; ++i) mWorkers->threads.emplace_back([this, i] { mWorkers->run(i); });
  }
}

FrameRenderer::~FrameRenderer() {
  if (!mWorkers) return;
  {
    std::lock_guard lock(mWorkers->mutex);
    mWorkers->stop = true;
  }
  mWorkers->wake.notify_all();
  for (auto& t : mWorkers->threads) t.join();
}

void FrameRenderer::renderView(WallEyeView& v, std::vector<raster::DrawItem>& scratch) {
  const auto t0 = std::chrono::steady_clock::now();
  const WallConfig& wall = mDisplay->walls[v.wall];
  v.stats = raster::Stats{};
  raster::Rasterizer rasterizer;
  if (!v.view.visible) {
    // Not visible (eye on or behind the plane): never rendered, never mirrored; cleared image.
    raster::View cleared;
    cleared.width = wall.pixelWidth;
    cleared.height = wall.pixelHeight;
    cleared.clearColour = mBackground;
    rasterizer.render(cleared, {}, v.target, &v.stats);
  } else {
    mDraws.build(v.view, scratch);
    const raster::View rv = rasterView(v.view, wall.pixelWidth, wall.pixelHeight, mDraws.lights(v.view), mBackground);
    rasterizer.render(rv, scratch, v.target, &v.stats);
  }
  v.renderMs = msSince(t0);
}

void FrameRenderer::render(const Pose& roomFromHead, Frame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  const DisplayConfig& d = *mDisplay;
  const Viewer viewer{roomFromHead, d.viewer.eyes};
  const std::vector<Eye> eyes = viewer.eyes.eyes();
  frame.roomFromHead = roomFromHead;
  frame.views.resize(d.walls.size() * eyes.size());
  size_t k = 0;
  for (size_t w = 0; w < d.walls.size(); ++w) {
    const Screen screen = d.screenInRoom(d.walls[w], roomFromHead);
    for (Eye e : eyes) {
      WallEyeView& v = frame.views[k++];
      v.wall = static_cast<int>(w);
      v.eye = e;
      v.view = computeViewSpec(screen, viewer.eyeInRoom(e), e, d.viewer.nearCap);
    }
  }
  if (mWorkers) {
    {
      std::lock_guard lock(mWorkers->mutex);
      mWorkers->frame = &frame;
      mWorkers->cursor = 0;
      mWorkers->finished = 0;
      ++mWorkers->generation;
    }
    mWorkers->wake.notify_all();
    std::unique_lock lock(mWorkers->mutex);
    mWorkers->done.wait(lock, [&] { return mWorkers->finished == mWorkers->threads.size(); });
  } else {
    for (WallEyeView& v : frame.views) renderView(v, mScratch);
  }
  frame.renderMs = msSince(t0);
}

}  // namespace cavern
