// This process's part of a cluster run: MPI, the wall assignment, this rank's display (its walls and windows), the per-frame sync and the test faults.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cavern/cluster/ClusterSync.h"
#include "cavern/cluster/MpiSession.h"
#include "cavern/cluster/WallAssignment.h"
#include "cavern/cluster/WallSplit.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {

// How a cluster run starts (the `--cluster ...` options of cavern run and cavern replay).
struct ClusterNodeOptions {
  std::string tool = "cavern";           // names the program in messages ("cavern replay")
  std::string assign;                    // --cluster-assign "0:front,left;1:right" (empty: the config's)
  std::optional<double> barrierTimeoutS; // overrides the config's barrier_timeout_s
  int stallRank = -1;                    // test: this rank stalls before the swap barrier of
  int64_t stallFrame = -1;               //       this frame (a hung node)
  int perturbRank = -1;                  // test: this rank moves the head by one ulp of a metre
  std::vector<WallSplitSpec> split;      // walls rendered as sort-first tiles over several ranks
};

struct ClusterNode {
  std::unique_ptr<MpiSession> mpi;
  std::unique_ptr<ClusterSync> sync;
  TiledDisplay tiling;           // the display with split walls as tiles (none split: the walls)
  WallAssignment assignment;     // over tiling.tiled's walls (tiles)
  DisplayConfig ownWalls;        // what this rank renders: its tiles (file order)
  std::vector<int> ownTiles;     // their indices in tiling.tiled
  DisplayConfig ownShown;        // what this rank shows: the walls it owns and their windows (a split
                                 // wall's owner is the rank of its first tile; nothing split: ownWalls)
  std::vector<int> shownWalls;   // their indices in the original display
  int64_t stallFrame = -1;       // this rank stalls before the barrier of this frame (test)
  bool perturb = false;          // this rank perturbs the head by one ulp (test)

  bool root() const noexcept { return mpi->root(); }
  int ownerOfWall(int wall) const;  // the rank that shows wall `wall` (original index)
  int rank() const noexcept { return mpi->rank(); }
  int size() const noexcept { return mpi->size(); }
  // The head as this rank uses it: rank 0's, moved by 2^-52 m in x on the perturbed rank.
  Pose perturbed(const Pose& rank0Head) const noexcept;
  // The software swap barrier of `frame` (ms waited); the stall test hangs here first.
  double swapBarrier(int64_t frame);
};

// Starts MPI, splits the walls asked for into tiles, assigns the tiles and builds this rank's
// displays. Every rank returns the same verdict: on a problem (a wall without a rank, a window
// showing walls of two ranks, a bad option) rank 0 prints it and every rank throws Error.
std::unique_ptr<ClusterNode> startClusterNode(const DisplayConfig& display, const ClusterNodeOptions& options);

// The display restricted to `walls` (indices into display.walls, ascending): those walls, and the
// windows of its "outputs" that show them, re-bound to the new wall indices. A window that shows
// walls both inside and outside the set is an error (one window is one node's): throws Error
// naming the window and the walls.
DisplayConfig displayForWalls(const DisplayConfig& display, const std::vector<int>& walls);

}  // namespace cavern
