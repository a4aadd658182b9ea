// Which cluster node renders which wall: the display config's "cluster" section, read at the edge.
#pragma once

#include <string>
#include <vector>

#include "cavern/display/ConfigSection.h"

namespace cavern {

// The root "cluster" section (optional; used only when cavern runs under mpirun with --cluster):
//   "cluster": {
//     "nodes": [                             optional: explicit assignment, in order
//       {"rank": 1, "walls": ["left", "right"]},   walls for one MPI rank
//       {"host": "node3", "walls": ["floor"]}      walls for the ranks on a host (MPI processor
//     ],                                           name), spread evenly over those ranks
//     "barrier_timeout_s": 10                optional, > 0, default 10: how long a rank may be
//   }                                        late at the swap barrier before the job is aborted
// Walls named by no entry are spread evenly (by pixel count) over the ranks that no entry names.
// Every wall name must exist; a wall may be named once.
struct ClusterNodeConfig {
  int rank = -1;             // >= 0: this entry is for one rank
  std::string host;          // non-empty: this entry is for every rank on the host
  std::vector<std::string> walls;
  int line = 0;              // where the entry is, for messages
};

struct ClusterConfig {
  bool given = false;
  std::vector<ClusterNodeConfig> nodes;
  double barrierTimeoutS = 10.0;
};

// Reads the "cluster" section; throws InputError naming file, line and field on any error. Wall
// names are checked against `wallNames` (the config's walls, in order).
ClusterConfig readClusterSection(const JsonValue& section, const ConfigSectionContext& where,
                                 const std::vector<std::string>& wallNames);

}  // namespace cavern
