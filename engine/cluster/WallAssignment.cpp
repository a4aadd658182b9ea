// Assigns walls to MPI ranks: explicit rank and host entries first, then an even spread by pixels.
#include "cavern/cluster/WallAssignment.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <set>
#include <sstream>

#include "cavern/base/Error.h"

namespace cavern {
namespace {

int64_t pixels(const WallConfig& w) { return int64_t(w.pixelWidth) * w.pixelHeight; }

int wallIndex(const DisplayConfig& d, const std::string& name) {
  for (std::size_t i = 0; i < d.walls.size(); ++i)
    if (d.walls[i].name == name) return static_cast<int>(i);
  return -1;
}

// Largest wall first to the least-loaded candidate rank (ties: lower rank; equal walls: file order).
void spread(const DisplayConfig& d, std::vector<int> walls, const std::vector<int>& ranks, std::vector<int64_t>& load,
            std::vector<int>& rankOfWall) {
  std::stable_sort(walls.begin(), walls.end(), [&](int a, int b) { return pixels(d.walls[a]) > pixels(d.walls[b]); });
  for (int w : walls) {
    int best = ranks.front();
    for (int r : ranks)
      if (load[r] < load[best]) best = r;
    rankOfWall[w] = best;
    load[best] += pixels(d.walls[w]);
  }
}

}  // namespace

WallAssignment assignWalls(const DisplayConfig& d, int ranks, const std::vector<std::string>& hostOfRank) {
  WallAssignment a;
  a.rankOfWall.assign(d.walls.size(), -1);
  a.wallsOfRank.assign(static_cast<std::size_t>(std::max(ranks, 0)), {});
  if (ranks <= 0) {
    a.problems.push_back("no ranks to render on");
    return a;
  }
  std::vector<int64_t> load(static_cast<std::size_t>(ranks), 0);
  std::vector<bool> named(static_cast<std::size_t>(ranks), false);
  std::vector<bool> placed(d.walls.size(), false);
  for (const ClusterNodeConfig& n : d.cluster.nodes) {
    std::vector<int> walls;
    for (const std::string& name : n.walls) {
      const int w = wallIndex(d, name);
      if (w >= 0) walls.push_back(w), placed[w] = true;
    }
    if (n.rank >= 0) {
      if (n.rank >= ranks) {
        for (int w : walls)
          a.problems.push_back("wall \"" + d.walls[w].name + "\" is assigned to rank " + std::to_string(n.rank) +
                               " (" + d.file + ":" + std::to_string(n.line) + "), but only " + std::to_string(ranks) +
                               " rank(s) run (mpirun -np " + std::to_string(ranks) + "): it has no rank to render it");
        continue;
      }
      named[n.rank] = true;
      for (int w : walls) a.rankOfWall[w] = n.rank, load[n.rank] += pixels(d.walls[w]);
    } else {
      std::vector<int> onHost;
      for (int r = 0; r < ranks; ++r)
        if (r < static_cast<int>(hostOfRank.size()) && hostOfRank[r] == n.host) onHost.push_back(r), named[r] = true;
      if (onHost.empty()) {
        std::set<std::string> hosts(hostOfRank.begin(), hostOfRank.end());
        std::string list;
        for (const auto& h : hosts) list += (list.empty() ? "" : ", ") + h;
        for (int w : walls)
          a.problems.push_back("wall \"" + d.walls[w].name + "\" is assigned to host \"" + n.host + "\" (" + d.file +
                               ":" + std::to_string(n.line) + "), but no rank runs there (ranks run on: " + list + ")");
        continue;
      }
      spread(d, walls, onHost, load, a.rankOfWall);
    }
  }
  std::vector<int> rest;
  for (std::size_t w = 0; w < d.walls.size(); ++w)
    if (!placed[w]) rest.push_back(static_cast<int>(w));
  if (!rest.empty()) {
    std::vector<int> free;
    for (int r = 0; r < ranks; ++r)
      if (!named[r]) free.push_back(r);
    if (free.empty()) {
      free.resize(static_cast<std::size_t>(ranks));
      std::iota(free.begin(), free.end(), 0);
    }
    spread(d, rest, free, load, a.rankOfWall);
  }
  for (std::size_t w = 0; w < d.walls.size(); ++w)
    if (a.rankOfWall[w] >= 0) a.wallsOfRank[a.rankOfWall[w]].push_back(static_cast<int>(w));
  return a;
}

std::vector<ClusterNodeConfig> parseAssignOption(const std::string& spec, const DisplayConfig& d) {
  std::vector<ClusterNodeConfig> nodes;
  std::set<std::string> seen;
  std::stringstream groups(spec);
  std::string group;
  auto bad = [&](const std::string& why) {
    throw Error("--cluster-assign \"" + spec + "\": " + why +
                     " (expected RANK:WALL[,WALL...][;RANK:WALL...], e.g. \"0:front,left;1:right,floor\")");
  };
  while (std::getline(groups, group, ';')) {
    if (group.empty()) continue;
    const auto colon = group.find(':');
    if (colon == std::string::npos || colon == 0) bad("\"" + group + "\" has no RANK: before its walls");
    const std::string rankText = group.substr(0, colon);
    if (rankText.find_first_not_of("0123456789") != std::string::npos || rankText.size() > 6)
      bad("\"" + rankText + "\" is not a rank number");
    ClusterNodeConfig n;
    n.rank = std::stoi(rankText);
    std::stringstream walls(group.substr(colon + 1));
    std::string w;
    while (std::getline(walls, w, ',')) {
      if (wallIndex(d, w) < 0) bad("no wall is named \"" + w + "\" in " + d.file);
      if (!seen.insert(w).second) bad("wall \"" + w + "\" is given twice");
      n.walls.push_back(w);
    }
    if (n.walls.empty()) bad("rank " + rankText + " has no walls");
    nodes.push_back(std::move(n));
  }
  if (nodes.empty()) bad("no assignment given");
  return nodes;
}

}  // namespace cavern
