// `--cluster` for cavern replay: this rank's walls, rank 0's pose to all, the swap barrier, stats gathered on rank 0.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Args.h"
#include "cavern/cluster/ClusterSync.h"
#include "cavern/cluster/WallAssignment.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/ViewSpec.h"
#include "cavern/nav/NavigationTransform.h"

namespace cavern::cli {

inline constexpr const char* CLUSTER_OPTIONS_HELP =
    "  --cluster        spread the walls over the ranks of `mpirun -np N cavern replay --cluster ...`\n"
    "                   (the config's \"cluster\" section, else an even spread by pixels): rank 0 reads\n"
    "                   the track and broadcasts each frame's pose; every rank renders and writes only\n"
    "                   its walls; a swap barrier precedes every write; rank 0 writes frames.csv and\n"
    "                   summary.json with every rank's render, barrier wait and views\n"
    "  --cluster-assign SPEC   override: RANK:WALL[,WALL...][;...], e.g. \"0:front,left;1:right,floor\"\n"
    "  --barrier-timeout S     seconds a rank may be late before the job is aborted, naming it\n"
    "                          (default: the config's barrier_timeout_s, 10)\n"
    "  --cluster-stall R:K     test: rank R stalls before the barrier of frame K (a hung node)\n"
    "  --cluster-perturb-rank R  test: rank R moves the head by one ulp of a metre (2^-52 m; the\n"
    "                          determinism control: its view manifests must differ)\n"
    "  --view-manifests write frame_NNNNN_<wall>_<eye>.view beside each image: the eye position and\n"
    "                   clip-from-room matrix in hexadecimal floating point (bit-exact comparisons)\n";

// The option names replay accepts for the cluster (values, then flags).
inline const std::vector<std::string> CLUSTER_VALUE_OPTIONS = {"cluster-assign", "barrier-timeout", "cluster-stall",
                                                               "cluster-perturb-rank"};
inline const std::vector<std::string> CLUSTER_FLAG_OPTIONS = {"cluster", "view-manifests"};

// This process's part of a cluster replay (absent without --cluster).
struct ClusterRun {
  std::unique_ptr<MpiSession> mpi;
  std::unique_ptr<ClusterSync> sync;
  WallAssignment assignment;
  DisplayConfig ownWalls;      // the display with this rank's walls only (in file order)
  int stallFrame = -1;         // this rank stalls before the barrier of this frame (test)
  bool perturb = false;        // this rank perturbs the head by one ulp (test)
};

// Starts MPI, assigns the walls and checks the options. Every rank returns the same verdict: on
// a problem (a wall without a rank, a bad option) rank 0 prints it and all throw Error.
std::optional<ClusterRun> startCluster(const Args& args, const DisplayConfig& display);

// What rank 0 decided for frame k (head pose, navigation), on every rank (rank 0 passes its own).
struct ClusterDecision {
  Pose head;
  NavigationTransform navigation;
};
ClusterDecision broadcastFrame(ClusterRun& c, int64_t frame, double displayTime, const Pose& rank0Head,
                               const NavigationTransform& rank0Navigation, double& syncMs);

// Hexadecimal floats of a view's eye and clip-from-room matrix: equal text means equal bits.
std::string viewManifest(const ViewSpec& view);

}  // namespace cavern::cli
