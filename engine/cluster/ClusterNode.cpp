// Starts a cluster run: MPI, the wall assignment, this rank's walls and windows, the faults a test may inject.
#include "cavern/cluster/ClusterNode.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cavern/base/Error.h"
#include "cavern/display/OutputConfig.h"

namespace cavern {

Pose ClusterNode::perturbed(const Pose& head) const noexcept {
  Pose p = head;
  // One ulp of a metre (2^-52 m): the smallest change that survives adding the eye offsets (one
  // ulp of a coordinate near 0 would be a denormal, lost at once).
  if (perturb) p.position.x += std::nextafter(1.0, 2.0) - 1.0;
  return p;
}

int ClusterNode::ownerOfWall(int wall) const {
  for (std::size_t t = 0; t < tiling.tiles.size(); ++t)
    if (tiling.tiles[t].wall == wall) return assignment.rankOfWall[t];
  return -1;
}

double ClusterNode::swapBarrier(int64_t frame) {
  if (frame == stallFrame) {
    std::fprintf(stderr, "cavern: %s stalls before the swap barrier of frame %lld (--cluster-stall)\n",
                 mpi->describeRank(mpi->rank()).c_str(), static_cast<long long>(frame));
    for (;;) pause();  // a hung node: only the job's abort ends it
  }
  return sync->swapBarrier(frame);
}

DisplayConfig displayForWalls(const DisplayConfig& display, const std::vector<int>& walls) {
  DisplayConfig d = display;
  d.walls.clear();
  std::vector<int> newIndex(display.walls.size(), -1);
  for (int w : walls) {
    newIndex[static_cast<std::size_t>(w)] = static_cast<int>(d.walls.size());
    d.walls.push_back(display.walls[static_cast<std::size_t>(w)]);
  }
  const OutputsConfig all = resolvedOutputs(display);
  d.outputs = OutputsConfig{};
  d.outputs.given = display.outputs.given;
  for (const WindowOutput& win : all.windows) {
    std::vector<std::string> inside, outside;
    for (const OutputViewport& v : win.walls) (newIndex[static_cast<std::size_t>(v.wallIndex)] >= 0 ? inside : outside).push_back(v.wall);
    if (inside.empty()) continue;
    if (!outside.empty()) {
      auto list = [](const std::vector<std::string>& names) {
        std::string s;
        for (const std::string& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
        return s;
      };
      throw Error(display.file + ":" + std::to_string(win.line) + ": " + win.path + ": window \"" + win.name +
                  "\" shows walls on different ranks (" + list(inside) + " here, " + list(outside) +
                  " elsewhere); a window is one node's: assign its walls to one rank");
    }
    WindowOutput mine = win;
    for (OutputViewport& v : mine.walls) v.wallIndex = newIndex[static_cast<std::size_t>(v.wallIndex)];
    d.outputs.windows.push_back(std::move(mine));
  }
  d.outputs.resolved = true;  // bound to the new indices above, sizes kept
  return d;
}

std::unique_ptr<ClusterNode> startClusterNode(const DisplayConfig& display, const ClusterNodeOptions& o) {
  auto c = std::make_unique<ClusterNode>();
  c->mpi = std::make_unique<MpiSession>();
  DisplayConfig d = display;
  std::string problem;
  try {
    if (!o.assign.empty()) d.cluster.nodes = parseAssignOption(o.assign, d);
  } catch (const Error& e) {
    problem = e.what();
  }
  double timeout = d.cluster.barrierTimeoutS;
  if (o.barrierTimeoutS) {
    timeout = *o.barrierTimeoutS;
    if (!(timeout > 0) || timeout > 86400) problem = "--barrier-timeout must be in (0, 86400] seconds";
  }
  if (problem.empty()) {
    try {
      c->tiling = splitWalls(d, o.split);
    } catch (const Error& e) {
      problem = e.what();
    }
  }
  if (problem.empty()) {
    c->assignment = assignWalls(c->tiling.tiled, c->mpi->size(), c->mpi->hosts());
    for (const std::string& p : c->assignment.problems) problem += (problem.empty() ? "" : "\n  ") + p;
  }
  if (problem.empty()) {
    // Every rank checks every rank's windows, so all reach the same verdict.
    for (int r = 0; r < c->mpi->size() && problem.empty(); ++r) {
      std::vector<int> shown;
      for (std::size_t w = 0; w < display.walls.size(); ++w)
        if (c->ownerOfWall(static_cast<int>(w)) == r) shown.push_back(static_cast<int>(w));
      try {
        DisplayConfig own = displayForWalls(display, shown);
        if (r == c->mpi->rank()) {
          c->ownShown = std::move(own);
          c->shownWalls = shown;
          c->ownTiles = c->assignment.wallsOfRank[static_cast<std::size_t>(r)];
          c->ownWalls = displayForWalls(c->tiling.tiled, c->ownTiles);
        }
      } catch (const Error& e) {
        problem = e.what();
      }
    }
  }
  if (!problem.empty()) {
    // Every rank reached the same verdict from the same inputs: rank 0 says it, all stop.
    if (c->mpi->root()) std::fprintf(stderr, "%s --cluster: %s\n", o.tool.c_str(), problem.c_str());
    throw Error("cluster start-up failed" + std::string(c->mpi->root() ? "" : " (see rank 0's message)"));
  }
  if (o.stallRank == c->mpi->rank()) c->stallFrame = o.stallFrame;
  c->perturb = o.perturbRank == c->mpi->rank();
  c->sync = std::make_unique<ClusterSync>(*c->mpi, timeout);
  if (c->mpi->root())
    for (int r = 0; r < c->mpi->size(); ++r) {
      std::string walls;
      for (int w : c->assignment.wallsOfRank[static_cast<std::size_t>(r)])
        walls += (walls.empty() ? "" : ", ") + c->tiling.tiled.walls[static_cast<std::size_t>(w)].name;
      std::fprintf(stderr, "cluster: %s renders %s\n", c->mpi->describeRank(r).c_str(),
                   walls.empty() ? "nothing" : walls.c_str());
    }
  return c;
}

}  // namespace cavern
