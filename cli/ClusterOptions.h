// `--cluster` for cavern run and cavern replay: the options, this rank's walls, and replay's per-frame pose broadcast.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Args.h"
#include "cavern/cluster/ClusterNode.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/nav/NavigationTransform.h"

namespace cavern::cli {

inline constexpr const char* CLUSTER_OPTIONS_HELP =
    "  --cluster        spread the walls over the ranks of `mpirun -np N cavern run|replay --cluster ...`\n"
    "                   (the config's \"cluster\" section, else an even spread by pixels): rank 0 reads\n"
    "                   the tracker or track, input and navigation and decides each frame's display\n"
    "                   time, pose and quality level; every rank renders and presents (or writes)\n"
    "                   only its walls; a swap barrier precedes every present; rank 0 writes\n"
    "                   frames.csv and summary.json with every rank's render, barrier wait, views\n"
    "                   and level\n"
    "  --cluster-assign SPEC   override: RANK:WALL[,WALL...][;...], e.g. \"0:front,left;1:right,floor\"\n"
    "  --cluster-split SPEC    sort-first: WALL=COLUMNSxROWS[,...], e.g. \"front=2x1\": the wall's tiles\n"
    "                          (sub-screens \"front#0\", \"front#1\", ...) are spread over the ranks like walls\n"
    "                          and put back together on the rank of its first tile, which shows it (also\n"
    "                          without --cluster: the same images from one process)\n"
    "  --barrier-timeout S     seconds a rank may be late before the job is aborted, naming it\n"
    "                          (default: the config's barrier_timeout_s, 10)\n"
    "  --cluster-stall R:K     test: rank R stalls before the barrier of frame K (a hung node)\n"
    "  --cluster-perturb-rank R  test: rank R moves the head by one ulp of a metre (2^-52 m; the\n"
    "                          determinism control: its view manifests must differ)\n"
    "  --view-manifests write a .view file beside each image (replay: frame_NNNNN_<wall>_<eye>.view;\n"
    "                   run --headless --save-frames: frames/<wall>_<eye>_NNNNNN.view): the eye position\n"
    "                   and clip-from-room matrix in hexadecimal floating point (bit-exact comparisons)\n";

// The option names run and replay accept for the cluster (values, then flags).
inline const std::vector<std::string> CLUSTER_VALUE_OPTIONS = {"cluster-assign", "barrier-timeout", "cluster-stall",
                                                               "cluster-perturb-rank", "cluster-split"};
inline const std::vector<std::string> CLUSTER_FLAG_OPTIONS = {"cluster", "view-manifests"};

// Without --cluster: null (and the cluster-only options are refused). With it: starts MPI,
// assigns the walls and checks the options; every rank returns the same verdict (on a problem
// rank 0 prints it and all throw Error). `tool` names the command in messages ("cavern replay").
std::shared_ptr<ClusterNode> startCluster(const Args& args, const DisplayConfig& display, const std::string& tool);

// --cluster-split's walls (empty without it).
std::vector<WallSplitSpec> splitFromArgs(const Args& args, const DisplayConfig& display);

// What rank 0 decided for frame k (head pose, navigation), on every rank (rank 0 passes its own).
struct ClusterDecision {
  Pose head;
  NavigationTransform navigation;
};
ClusterDecision broadcastFrame(ClusterNode& c, int64_t frame, double displayTime, const Pose& rank0Head,
                               const NavigationTransform& rank0Navigation, double& syncMs);

}  // namespace cavern::cli
