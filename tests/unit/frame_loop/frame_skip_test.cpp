// Tests the frame renderer's skips: empty views cleared without the rasterizer, pixel-identical
// views rendered once; each triggers when it should and not otherwise, and images stay
// bit-identical to rendering every view (whatever the thread count).
#include <gtest/gtest.h>

#include "LoopFixture.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/math/Quaternion.h"

namespace cavern {
namespace {

using loopfixture::quadScene;
using loopfixture::smallCave;

const Pose HEAD{Vec3d(0.0, 0.65, 0.3), Quatd(1, 0, 0, 0)};

FrameRendererOptions noSkips(int threads = 0) {
  FrameRendererOptions o;
  o.threads = threads;
  o.skipEmpty = false;
  o.shareIdentical = false;
  return o;
}

void expectSameImages(const Frame& a, const Frame& b) {
  ASSERT_EQ(a.views.size(), b.views.size());
  for (size_t i = 0; i < a.views.size(); ++i) {
    const raster::Target& x = a.views[i].target;
    const raster::Target& y = b.views[i].target;
    EXPECT_EQ(x.width, y.width) << i;
    EXPECT_EQ(x.height, y.height) << i;
    EXPECT_TRUE(x.colour == y.colour) << "colour of view " << i;
    EXPECT_TRUE(x.depth == y.depth) << "depth of view " << i;
    EXPECT_TRUE(x.id == y.id) << "ids of view " << i;
  }
}

TEST(FrameSkip, ViewsWithNothingInTheirFrustumAreClearedWithoutTheRasterizer) {
  const DisplayConfig d = smallCave();
  const Scene scene = quadScene(Vec3d(0.0, 0.65, -1.0));  // only the front wall sees it
  FrameRenderer skipping(d, scene), full(d, scene, noSkips());
  Frame a, b;
  skipping.render(HEAD, a);
  full.render(HEAD, b);
  ASSERT_EQ(a.views.size(), 8u);
  for (const WallEyeView& v : a.views) {
    const bool front = v.wall == 0;
    EXPECT_EQ(v.work, front ? ViewWork::Rasterized : ViewWork::ClearedEmpty) << d.walls[v.wall].name;
    if (!front) {
      EXPECT_EQ(v.stats.drawsIn, 0u);
    }
  }
  EXPECT_EQ(a.viewsRasterized, 2);
  EXPECT_EQ(a.viewsCleared, 6);
  // The reference renders every view: the quad really is absent from the others (nothing drawn).
  for (const WallEyeView& v : b.views) {
    EXPECT_EQ(v.work, ViewWork::Rasterized);
    if (v.wall != 0) {
      EXPECT_EQ(v.stats.fragmentsShaded, 0u);
    } else {
      EXPECT_GT(v.stats.fragmentsShaded, 0u);
    }
  }
  expectSameImages(a, b);
}

TEST(FrameSkip, ClearedViewsMatchTheRasterizerForEveryBufferChoice) {
  const DisplayConfig d = smallCave(40, 30);
  const Scene scene = quadScene(Vec3d(0.0, 0.65, -1.0));
  for (bool depth : {false, true})
    for (bool ids : {false, true})
      for (int samples : {1, 4}) {
        FrameRendererOptions o;
        o.depth = depth;
        o.ids = ids;
        o.samples = samples;
        FrameRendererOptions r = noSkips();
        r.depth = depth;
        r.ids = ids;
        r.samples = samples;
        FrameRenderer skipping(d, scene, o), full(d, scene, r);
        Frame a, b;
        skipping.render(HEAD, a);
        full.render(HEAD, b);
        EXPECT_EQ(a.viewsCleared, 6);
        expectSameImages(a, b);
      }
}

TEST(FrameSkip, NoViewIsClearedWhenEveryWallSeesSomething) {
  const DisplayConfig d = smallCave();
  const Scene scene = makeDefaultScene();  // objects on and behind every wall and the floor
  FrameRenderer r(d, scene);
  Frame f;
  r.render(HEAD, f);
  EXPECT_EQ(f.viewsCleared, 0);
  EXPECT_EQ(f.viewsCopied, 0);
  EXPECT_EQ(f.viewsRasterized, 8);
}

TEST(FrameSkip, AnEmptySceneClearsEveryViewAndAViewBehindTheEyeIsCleared) {
  const DisplayConfig d = smallCave();
  Scene empty;
  FrameRenderer r(d, empty), full(d, empty, noSkips());
  Frame a, b;
  r.render(HEAD, a);
  full.render(HEAD, b);
  EXPECT_EQ(a.viewsCleared, 8);
  expectSameImages(a, b);
  // A head outside the CAVE behind the front wall: the front wall is not visible (cleared), the
  // default scene's other views still render.
  const Scene scene = makeDefaultScene();
  FrameRenderer r2(d, scene), full2(d, scene, noSkips());
  const Pose outside{Vec3d(0.0, 0.65, -2.0), Quatd(1, 0, 0, 0)};
  r2.render(outside, a);
  full2.render(outside, b);
  for (const WallEyeView& v : a.views)
    if (v.wall == 0) {
      EXPECT_FALSE(v.view.visible);
      EXPECT_EQ(v.work, ViewWork::ClearedEmpty);
    }
  expectSameImages(a, b);
}

TEST(FrameSkip, WallsWithAPixelIdenticalViewRenderOnce) {
  // A second output showing the front wall again (a duplicated projector): same screen, same pixels.
  DisplayConfig d = smallCave();
  WallConfig copy = d.walls[0];
  copy.name = copy.output = "front_clone";
  d.walls.push_back(copy);
  const Scene scene = makeDefaultScene();
  FrameRenderer sharing(d, scene), full(d, scene, noSkips());
  Frame a, b;
  sharing.render(HEAD, a);
  full.render(HEAD, b);
  ASSERT_EQ(a.views.size(), 10u);
  EXPECT_EQ(a.viewsCopied, 2);
  EXPECT_EQ(a.views[8].work, ViewWork::Copied);
  EXPECT_EQ(a.views[8].copiedFrom, 0);  // front, left eye
  EXPECT_EQ(a.views[9].copiedFrom, 1);  // front, right eye
  EXPECT_EQ(a.views[8].renderMs, 0.0);
  expectSameImages(a, b);
}

TEST(FrameSkip, ZeroIpdRendersTheRightEyeFromTheLeft) {
  DisplayConfig d = smallCave();
  d.viewer.eyes = d.viewer.eyes.withIpd(0.0);
  const Scene scene = makeDefaultScene();
  FrameRenderer sharing(d, scene), full(d, scene, noSkips());
  Frame a, b;
  sharing.render(HEAD, a);
  full.render(HEAD, b);
  EXPECT_EQ(a.viewsCopied, 4);
  for (size_t i = 1; i < a.views.size(); i += 2) EXPECT_EQ(a.views[i].copiedFrom, static_cast<int>(i - 1));
  expectSameImages(a, b);
}

TEST(FrameSkip, NoViewIsSharedWhenTheViewsDiffer) {
  // The same screen at another resolution is not pixel-identical; nor are two eyes 63 mm apart.
  DisplayConfig d = smallCave();
  WallConfig copy = d.walls[0];
  copy.name = copy.output = "front_lowres";
  copy.pixelWidth = 32;
  copy.pixelHeight = 24;
  d.walls.push_back(copy);
  const Scene scene = makeDefaultScene();
  FrameRenderer r(d, scene);
  Frame f;
  r.render(HEAD, f);
  EXPECT_EQ(f.viewsCopied, 0);
  EXPECT_EQ(f.viewsRasterized, 10);
}

TEST(FrameSkip, SkipsKeepImagesBitIdenticalWhateverTheThreads) {
  DisplayConfig d = smallCave();
  WallConfig copy = d.walls[1];
  copy.name = copy.output = "left_clone";
  d.walls.push_back(copy);
  const Scene scene = makeDefaultScene();
  FrameRendererOptions o0, o3;
  o3.threads = 3;
  FrameRenderer r0(d, scene, o0), r3(d, scene, o3), full(d, scene, noSkips(2));
  Frame a, b, c;
  const Pose head{Vec3d(0.2, 0.6, 0.1), quatFromWxyz(0.98, 0.05, 0.19, 0.0)};
  Pose unit = head;
  unit.orientation = glm::normalize(unit.orientation);
  r0.render(unit, a);
  r3.render(unit, b);
  full.render(unit, c);
  EXPECT_EQ(a.viewsCopied, 2);
  expectSameImages(a, b);
  expectSameImages(a, c);
}

TEST(FrameSkip, ResolutionScaleRendersFewerPixelsWithTheSameProjection) {
  const DisplayConfig d = smallCave(64, 48);
  const Scene scene = makeDefaultScene();
  FrameRenderer r(d, scene);
  Frame full, half;
  r.render(HEAD, full);
  r.setResolutionScale(0.5);
  r.setSamples(4);
  r.render(HEAD, half);
  EXPECT_EQ(half.samples, 4);
  EXPECT_EQ(half.resolutionScale, 0.5);
  for (size_t i = 0; i < half.views.size(); ++i) {
    EXPECT_EQ(half.views[i].target.width, (full.views[i].target.width + 1) / 2);
    EXPECT_EQ(half.views[i].target.height, (full.views[i].target.height + 1) / 2);
    EXPECT_EQ(half.views[i].view.clipFromEye, full.views[i].view.clipFromEye);
  }
  r.setResolutionScale(0.0);   // ignored
  r.setSamples(3);             // ignored
  EXPECT_EQ(r.resolutionScale(), 0.5);
  EXPECT_EQ(r.samples(), 4);
}

}  // namespace
}  // namespace cavern
