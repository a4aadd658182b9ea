// Which MPI rank renders which wall: the config's explicit nodes, then an even spread by pixel count.
#pragma once

#include <string>
#include <vector>

#include "cavern/display/DisplayConfig.h"

namespace cavern {

struct WallAssignment {
  std::vector<int> rankOfWall;               // per wall (DisplayConfig::walls order); -1: no rank
  std::vector<std::vector<int>> wallsOfRank; // per rank, wall indices in file order
  std::vector<std::string> problems;         // walls left without a rank, and why (empty: all placed)
};

// Deterministic: every rank computes the same assignment from the same inputs.
//  1. {"rank": r} entries give their walls to rank r (a problem if r >= ranks).
//  2. {"host": h} entries give their walls to the ranks whose processor name is h, spread evenly
//     (a problem if no rank runs on h).
//  3. The remaining walls are spread over the ranks no entry names (all ranks if every rank is
//     named), largest pixel count first, each to the least-loaded rank (ties: the lower rank).
// `hostOfRank` holds each rank's processor name (size = ranks).
WallAssignment assignWalls(const DisplayConfig& display, int ranks, const std::vector<std::string>& hostOfRank);

// Parses a --cluster-assign override "0:front,left;1:right,floor" into cluster node entries;
// throws Error (naming the option) on a bad spec or unknown wall.
std::vector<ClusterNodeConfig> parseAssignOption(const std::string& spec, const DisplayConfig& display);

}  // namespace cavern
