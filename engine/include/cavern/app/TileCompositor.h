// Puts sort-first tiles back together: every tile of a split wall, rendered here or on another rank, copied into the wall's image on the rank that shows it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "cavern/cluster/ClusterNode.h"
#include "cavern/cluster/WallSplit.h"
#include "cavern/frame/FrameRenderer.h"

namespace cavern {

class TileCompositor {
public:
  // One process: it renders every tile of `tiling` and shows every wall of `display`.
  TileCompositor(const DisplayConfig& display, const TiledDisplay& tiling);
  // A cluster rank: it renders node.ownTiles and shows node.shownWalls (node.tiling splits display).
  TileCompositor(const DisplayConfig& display, ClusterNode& node);

  // `tiles`: this process's frame at the tiles' full pixel size (views wall-major, then eye, in
  // the order of the display it rendered); fills `walls` with the views of the walls it shows:
  // each the wall's whole image and its own ViewSpec (computed from the frame's head, in double,
  // as for an unsplit wall). On a cluster every rank calls it every frame (tiles travel to their
  // wall's owner; a rank that sends nothing within the barrier timeout ends the job, named).
  void compose(uint64_t frame, const Frame& tiles, Frame& walls);

private:
  const DisplayConfig* mDisplay;
  const TiledDisplay* mTiling;
  ClusterNode* mNode = nullptr;
  std::vector<int> mRendered;     // per wall of the rendered display: its index in mTiling->tiled
  std::vector<int> mShown;        // per wall shown: its index in *mDisplay
  std::vector<int> mShownIndex;   // per wall of *mDisplay: its index in mShown, or -1
  std::vector<std::vector<uint32_t>> mInbox;  // receive buffers, reused
};

// What one process renders and what it shows, for cavern run, cavern replay and applications: its
// walls (or sort-first tiles) for the renderer, the walls it shows for presenters and file names,
// and the step between the two.
class WallPlan {
public:
  // `node`: this rank's part of a cluster (its split and walls); null: one process, with the walls
  // named in `split` rendered as tiles (empty: nothing split).
  WallPlan(const DisplayConfig& display, ClusterNode* node, const std::vector<WallSplitSpec>& split);
  WallPlan(const WallPlan&) = delete;
  WallPlan& operator=(const WallPlan&) = delete;

  const DisplayConfig& rendered() const noexcept { return *mRendered; }
  const DisplayConfig& shown() const noexcept { return *mShown; }
  // What to show of rendered frame `frame`: its walls put together from their tiles (on a
  // cluster, every rank must call it every frame), or `rendered` itself when nothing is split.
  const Frame& compose(uint64_t frame, const Frame& rendered);

private:
  TiledDisplay mTiling;  // one process's split (a cluster's is the node's)
  const DisplayConfig* mRendered;
  const DisplayConfig* mShown;
  std::unique_ptr<TileCompositor> mCompositor;  // null: nothing split
  Frame mComposed;
};

}  // namespace cavern
