// Copies sort-first tiles into their walls' images, exchanging the ones rendered on other ranks.
#include "cavern/app/TileCompositor.h"

#include <cstring>

#include "cavern/display/Projection.h"
#include "cavern/display/Viewer.h"

namespace cavern {
namespace {

void copyTile(const raster::Target& tile, const WallTile& where, raster::Target& wall) {
  for (int y = 0; y < where.height; ++y)
    std::memcpy(&wall.colour[static_cast<std::size_t>(where.y + y) * static_cast<std::size_t>(wall.width) + static_cast<std::size_t>(where.x)],
                &tile.colour[static_cast<std::size_t>(y) * static_cast<std::size_t>(where.width)],
                sizeof(uint32_t) * static_cast<std::size_t>(where.width));
}

}  // namespace

TileCompositor::TileCompositor(const DisplayConfig& display, const TiledDisplay& tiling)
    : mDisplay(&display), mTiling(&tiling) {
  for (std::size_t t = 0; t < tiling.tiles.size(); ++t) mRendered.push_back(static_cast<int>(t));
  for (std::size_t w = 0; w < display.walls.size(); ++w) mShown.push_back(static_cast<int>(w));
  mShownIndex = mShown;
}

TileCompositor::TileCompositor(const DisplayConfig& display, ClusterNode& node)
    : mDisplay(&display), mTiling(&node.tiling), mNode(&node), mRendered(node.ownTiles), mShown(node.shownWalls) {
  mShownIndex.assign(display.walls.size(), -1);
  for (std::size_t s = 0; s < mShown.size(); ++s) mShownIndex[static_cast<std::size_t>(mShown[s])] = static_cast<int>(s);
}

void TileCompositor::compose(uint64_t frame, const Frame& tiles, Frame& walls) {
  const DisplayConfig& d = *mDisplay;
  const Viewer viewer{tiles.roomFromHead, d.viewer.eyes};
  const std::vector<Eye> eyes = viewer.eyes.eyes();
  const std::size_t E = eyes.size();
  walls.roomFromHead = tiles.roomFromHead;
  walls.renderMs = tiles.renderMs;
  walls.samples = tiles.samples;
  walls.resolutionScale = 1.0;  // the tiles come at full size
  walls.viewsRasterized = tiles.viewsRasterized;
  walls.viewsCleared = tiles.viewsCleared;
  walls.viewsCopied = tiles.viewsCopied;
  walls.views.resize(mShown.size() * E);
  for (std::size_t s = 0; s < mShown.size(); ++s) {
    const WallConfig& wall = d.walls[static_cast<std::size_t>(mShown[s])];
    const Screen screen = d.screenInRoom(wall, tiles.roomFromHead);
    for (std::size_t e = 0; e < E; ++e) {
      WallEyeView& v = walls.views[s * E + e];
      v.wall = static_cast<int>(s);
      v.eye = eyes[e];
      v.view = computeViewSpec(screen, viewer.eyeInRoom(eyes[e]), eyes[e], d.viewer.nearCap);
      v.work = ViewWork::Rasterized;
      v.copiedFrom = -1;
      v.renderMs = 0.0;
      v.stats = raster::Stats{};
      if (v.target.width != wall.pixelWidth || v.target.height != wall.pixelHeight)
        v.target.resize(wall.pixelWidth, wall.pixelHeight);
    }
  }
  const int me = mNode ? mNode->rank() : 0;
  auto rankOf = [&](int tile) { return mNode ? mNode->assignment.rankOfWall[static_cast<std::size_t>(tile)] : 0; };
  // Tiles rendered here: into our own walls, or sent to their owner.
  std::vector<ClusterSync::Transfer> sends, receives;
  for (std::size_t i = 0; i < mRendered.size(); ++i) {
    const int t = mRendered[i];
    const WallTile& where = mTiling->tiles[static_cast<std::size_t>(t)];
    const int owner = mNode ? mNode->ownerOfWall(where.wall) : 0;
    for (std::size_t e = 0; e < E; ++e) {
      const WallEyeView& src = tiles.views[i * E + e];
      if (owner == me) {
        WallEyeView& dst = walls.views[static_cast<std::size_t>(mShownIndex[static_cast<std::size_t>(where.wall)]) * E + e];
        copyTile(src.target, where, dst.target);
        dst.renderMs += src.renderMs;
      } else {
        sends.push_back({owner, t * 4 + static_cast<int>(e), const_cast<uint32_t*>(src.target.colour.data()),
                         src.target.colour.size() * sizeof(uint32_t)});
      }
    }
  }
  if (!mNode) return;
  // Tiles of our walls rendered elsewhere.
  std::vector<std::pair<int, std::size_t>> arriving;  // (tile, eye) per receive
  std::size_t n = 0;
  for (std::size_t t = 0; t < mTiling->tiles.size(); ++t) {
    const WallTile& where = mTiling->tiles[t];
    if (mShownIndex[static_cast<std::size_t>(where.wall)] < 0 || rankOf(static_cast<int>(t)) == me) continue;
    for (std::size_t e = 0; e < E; ++e) {
      if (mInbox.size() <= n) mInbox.emplace_back();
      mInbox[n].resize(static_cast<std::size_t>(where.width) * static_cast<std::size_t>(where.height));
      receives.push_back({rankOf(static_cast<int>(t)), static_cast<int>(t) * 4 + static_cast<int>(e), mInbox[n].data(),
                          mInbox[n].size() * sizeof(uint32_t)});
      arriving.emplace_back(static_cast<int>(t), e);
      ++n;
    }
  }
  mNode->sync->exchange(static_cast<int64_t>(frame), sends, receives);
  raster::Target in;
  for (std::size_t i = 0; i < arriving.size(); ++i) {
    const WallTile& where = mTiling->tiles[static_cast<std::size_t>(arriving[i].first)];
    in.width = where.width;
    in.height = where.height;
    in.colour.swap(mInbox[i]);
    WallEyeView& dst = walls.views[static_cast<std::size_t>(mShownIndex[static_cast<std::size_t>(where.wall)]) * E + arriving[i].second];
    copyTile(in, where, dst.target);
    in.colour.swap(mInbox[i]);
  }
}

WallPlan::WallPlan(const DisplayConfig& display, ClusterNode* node, const std::vector<WallSplitSpec>& split) {
  if (!node && !split.empty()) mTiling = splitWalls(display, split);
  mRendered = node ? &node->ownWalls : mTiling.split ? &mTiling.tiled : &display;
  mShown = node ? &node->ownShown : &display;
  if (node && node->tiling.split) mCompositor = std::make_unique<TileCompositor>(display, *node);
  else if (mTiling.split) mCompositor = std::make_unique<TileCompositor>(display, mTiling);
}

const Frame& WallPlan::compose(uint64_t frame, const Frame& rendered) {
  if (!mCompositor) return rendered;
  mCompositor->compose(frame, rendered, mComposed);
  return mComposed;
}

}  // namespace cavern
