// Keeps every rank's per-frame figures on rank 0 and writes them as CSV columns and a JSON object.
#include "cavern/cluster/ClusterStatsLog.h"

#include "cavern/base/Format.h"
#include "cavern/base/Json.h"
#include "cavern/base/Percentile.h"

namespace cavern {

void ClusterStatsLog::gather(ClusterNode& node, const RankFrameStats& mine) {
  std::vector<RankFrameStats> all = node.sync->gather(mine);
  if (node.root()) mFrames.push_back(std::move(all));
}

void ClusterStatsLog::csvHeader(std::ostream& out, int ranks) {
  for (int r = 0; r < ranks; ++r)
    out << ",rank" << r << "_render_ms,rank" << r << "_barrier_ms,rank" << r << "_views,rank" << r << "_level";
}

void ClusterStatsLog::csvCells(std::ostream& out, std::size_t i) const {
  for (const RankFrameStats& r : mFrames.at(i))
    out << "," << formatFixed(r.renderMs, 4) << "," << formatFixed(r.barrierWaitMs, 4) << "," << r.viewsRendered << ","
        << r.level;
}

void ClusterStatsLog::writeJson(std::ostream& js, const ClusterNode& node) const {
  const DisplayConfig& display = node.tiling.tiled;
  // Per rank: host, walls, and what it did (render, barrier wait, views rasterized): a slow node
  // shows as a high render time and the others' barrier waits.
  js << "\"cluster\": {\"ranks\": " << node.size() << ", \"per_rank\": [";
  for (int r = 0; r < node.size(); ++r) {
    std::vector<double> render, barrier, sync;
    long views = 0, skipped = 0, levelMismatches = 0;
    for (const auto& f : mFrames) {
      const RankFrameStats& s = f[static_cast<std::size_t>(r)];
      render.push_back(s.renderMs);
      barrier.push_back(s.barrierWaitMs);
      sync.push_back(s.syncMs);
      views += s.viewsRendered;
      skipped += s.viewsSkipped;
      levelMismatches += s.level != f[0].level ? 1 : 0;
    }
    js << (r ? ", " : "") << "\n    {\"rank\": " << r << ", \"host\": " << jsonQuote(node.mpi->host(r)) << ", \"walls\": [";
    const std::vector<int>& walls = node.assignment.wallsOfRank[static_cast<std::size_t>(r)];
    for (std::size_t i = 0; i < walls.size(); ++i)
      js << (i ? ", " : "") << jsonQuote(display.walls[static_cast<std::size_t>(walls[i])].name);
    js << "], \"views_rasterized\": " << views << ", \"views_skipped\": " << skipped
       << ", \"render_ms_p50\": " << jsonNumber(percentile(render, 50))
       << ", \"render_ms_p99\": " << jsonNumber(percentile(render, 99))
       << ", \"barrier_wait_ms_p50\": " << jsonNumber(percentile(barrier, 50))
       << ", \"barrier_wait_ms_p99\": " << jsonNumber(percentile(barrier, 99))
       << ", \"sync_ms_p50\": " << jsonNumber(percentile(sync, 50))
       << ", \"frames_off_rank0_level\": " << levelMismatches << "}";
  }
  js << "]}";
}

}  // namespace cavern
