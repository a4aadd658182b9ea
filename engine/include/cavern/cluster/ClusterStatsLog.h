// Every rank's per-frame figures, kept on rank 0: the per-rank columns of frames.csv and the "cluster" object of summary.json.
#pragma once

#include <ostream>
#include <vector>

#include "cavern/cluster/ClusterNode.h"

namespace cavern {

class ClusterStatsLog {
public:
  // Gathers this rank's figures of one frame on rank 0 (every rank calls it every frame).
  void gather(ClusterNode& node, const RankFrameStats& mine);

  std::size_t frames() const noexcept { return mFrames.size(); }
  const std::vector<RankFrameStats>& frame(std::size_t i) const { return mFrames.at(i); }

  // ",rank0_render_ms,rank0_barrier_ms,rank0_views,rank0_level,..." for `ranks` ranks.
  static void csvHeader(std::ostream& out, int ranks);
  // The same columns for frame i (rank 0 only).
  void csvCells(std::ostream& out, std::size_t i) const;
  // "\"cluster\": {...}" (no leading comma): ranks, and per rank its host, walls, the views it
  // rasterized and skipped, render, barrier-wait and sync percentiles, and whether every frame
  // was rendered at rank 0's quality level.
  // Walls are named as the rank rendered them (a split wall's tiles: "front#0", ...).
  void writeJson(std::ostream& out, const ClusterNode& node) const;

private:
  std::vector<std::vector<RankFrameStats>> mFrames;  // rank 0: per frame, per rank
};

}  // namespace cavern
