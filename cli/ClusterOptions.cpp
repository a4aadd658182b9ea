// Starts a cluster run from the command line (--cluster ...) and broadcasts replay's per-frame pose and navigation.
#include "ClusterOptions.h"

#include <string>

#include "cavern/app/AppCluster.h"
#include "cavern/base/Error.h"

namespace cavern::cli {

std::shared_ptr<ClusterNode> startCluster(const Args& args, const DisplayConfig& display, const std::string& tool) {
  if (!args.flag("cluster")) {
    for (const std::string& o : CLUSTER_VALUE_OPTIONS)
      if (o != "cluster-split" && args.has(o)) throw Error(tool + ": --" + o + " needs --cluster");
    return nullptr;
  }
  ClusterNodeOptions o;
  o.split = splitFromArgs(args, display);
  o.tool = tool;
  o.assign = args.valueOr("cluster-assign", "");
  if (args.has("barrier-timeout")) o.barrierTimeoutS = args.number("barrier-timeout", 10.0);
  if (auto stall = args.value("cluster-stall")) {
    const auto colon = stall->find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      o.stallRank = std::stoi(stall->substr(0, colon));
      o.stallFrame = std::stoll(stall->substr(colon + 1));
    } catch (const std::exception&) {
      throw Error("--cluster-stall expects RANK:FRAME, got " + *stall);
    }
  }
  if (args.has("cluster-perturb-rank")) o.perturbRank = static_cast<int>(args.integer("cluster-perturb-rank", -1));
  return startClusterNode(display, o);
}

std::vector<WallSplitSpec> splitFromArgs(const Args& args, const DisplayConfig& display) {
  if (auto spec = args.value("cluster-split")) return parseSplitOption(*spec, display);
  return {};
}

ClusterDecision broadcastFrame(ClusterNode& c, int64_t frame, double displayTime, const Pose& rank0Head,
                               const NavigationTransform& nav, double& syncMs) {
  ClusterFrameState s;
  if (c.root()) {
    s.frame = frame;
    s.displayTime = displayTime;
    s.setHead(rank0Head);
    packNavigation(nav, s.navigation);
  }
  syncMs += c.sync->broadcast(s);
  if (s.frame != frame) c.mpi->abort("frame state for frame " + std::to_string(s.frame) + " arrived at frame " + std::to_string(frame));
  ClusterDecision d;
  d.head = c.perturbed(s.head());
  d.navigation = unpackNavigation(s.navigation, nav);  // the up axis is every rank's own (the same display config)
  return d;
}

}  // namespace cavern::cli
