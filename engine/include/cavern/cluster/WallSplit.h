// Sort-first tiles: a wall too heavy for one node split into columns x rows of sub-screens, each rendered as a wall of its own and put back together on the wall's owner.
#pragma once

#include <string>
#include <vector>

#include "cavern/display/DisplayConfig.h"

namespace cavern {

// "front=2x1,floor=2x2": wall front in two columns, floor in two by two.
struct WallSplitSpec {
  std::string wall;
  int columns = 1, rows = 1;
};
// Throws Error naming the option on a bad spec, an unknown wall, or more tiles than pixels.
std::vector<WallSplitSpec> parseSplitOption(const std::string& spec, const DisplayConfig& display);

// One wall of the tiled display: which wall of the original it is part of, and where (pixels,
// row 0 at the top). An unsplit wall is one tile covering it all.
struct WallTile {
  int wall = 0;
  int x = 0, y = 0, width = 0, height = 0;
};

struct TiledDisplay {
  // The original's walls in order, each split wall replaced by its tiles ("front#0", "front#1",
  // ... row-major from the top left), each tile's screen the exact sub-rectangle of its pixels:
  // the tiles' views are the wall's off-axis frustum cut at pixel boundaries. The cluster section's
  // entries that name a split wall name its tiles instead; "outputs" is dropped (tiles are never
  // shown themselves: the original display's windows show the put-together walls).
  DisplayConfig tiled;
  std::vector<WallTile> tiles;   // per wall of `tiled`
  bool split = false;            // any wall split
};

// Throws Error when a split wall has a lens (its pre-warp needs the whole eye image).
TiledDisplay splitWalls(const DisplayConfig& display, const std::vector<WallSplitSpec>& splits);

}  // namespace cavern
