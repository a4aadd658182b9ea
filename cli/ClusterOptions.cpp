// Starts a cluster replay: MPI, wall assignment, the per-frame head broadcast and the view manifests.
#include "ClusterOptions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cavern/base/Error.h"

namespace cavern::cli {

std::optional<ClusterRun> startCluster(const Args& args, const DisplayConfig& display) {
  if (!args.flag("cluster")) {
    for (const std::string& o : CLUSTER_VALUE_OPTIONS)
      if (args.has(o)) throw Error("cavern replay: --" + o + " needs --cluster");
    return std::nullopt;
  }
  if (args.flag("degrade"))
    throw Error("cavern replay: --degrade with --cluster is not supported: each rank would lower its own quality "
                "and the walls would no longer match");
  ClusterRun c;
  c.mpi = std::make_unique<MpiSession>();
  DisplayConfig d = display;
  std::string problem;
  try {
    if (auto spec = args.value("cluster-assign")) d.cluster.nodes = parseAssignOption(*spec, d);
  } catch (const Error& e) {
    problem = e.what();
  }
  double timeout = d.cluster.barrierTimeoutS;
  if (args.has("barrier-timeout")) {
    timeout = args.number("barrier-timeout", timeout);
    if (!(timeout > 0) || timeout > 86400) problem = "--barrier-timeout must be in (0, 86400] seconds";
  }
  if (problem.empty()) {
    c.assignment = assignWalls(d, c.mpi->size(), c.mpi->hosts());
    for (const std::string& p : c.assignment.problems) problem += (problem.empty() ? "" : "\n  ") + p;
  }
  if (!problem.empty()) {
    // Every rank reached the same verdict from the same inputs: rank 0 says it, all stop.
    if (c.mpi->root()) std::fprintf(stderr, "cavern replay --cluster: %s\n", problem.c_str());
    throw Error("cluster start-up failed" + std::string(c.mpi->root() ? "" : " (see rank 0's message)"));
  }
  if (auto stall = args.value("cluster-stall")) {
    const auto colon = stall->find(':');
    if (colon == std::string::npos) throw Error("--cluster-stall expects RANK:FRAME, got " + *stall);
    if (std::stoi(stall->substr(0, colon)) == c.mpi->rank()) c.stallFrame = std::stoi(stall->substr(colon + 1));
  }
  if (args.has("cluster-perturb-rank")) c.perturb = args.integer("cluster-perturb-rank", -1) == c.mpi->rank();
  c.sync = std::make_unique<ClusterSync>(*c.mpi, timeout);
  c.ownWalls = display;
  c.ownWalls.walls.clear();
  for (int w : c.assignment.wallsOfRank[c.mpi->rank()]) c.ownWalls.walls.push_back(display.walls[w]);
  if (c.mpi->root())
    for (int r = 0; r < c.mpi->size(); ++r) {
      std::string walls;
      for (int w : c.assignment.wallsOfRank[r]) walls += (walls.empty() ? "" : ", ") + display.walls[w].name;
      std::fprintf(stderr, "cluster: %s renders %s\n", c.mpi->describeRank(r).c_str(), walls.empty() ? "nothing" : walls.c_str());
    }
  return c;
}

ClusterDecision broadcastFrame(ClusterRun& c, int64_t frame, double displayTime, const Pose& rank0Head,
                               const NavigationTransform& nav, double& syncMs) {
  ClusterFrameState s;
  if (c.mpi->root()) {
    s.frame = frame;
    s.displayTime = displayTime;
    s.setHead(rank0Head);
    const Quatd r = nav.rotation();
    const double n[8] = {nav.translation.x, nav.translation.y, nav.translation.z, r.w, r.x, r.y, nav.yaw, nav.scale};
    std::copy(n, n + 8, s.navigation);
  }
  syncMs += c.sync->broadcast(s);
  if (s.frame != frame) c.mpi->abort("frame state for frame " + std::to_string(s.frame) + " arrived at frame " + std::to_string(frame));
  Pose head = s.head();
  // One ulp of a metre (2^-52 m): the smallest change that survives adding the eye offsets (one
  // ulp of a coordinate near 0 would be a denormal, lost at once).
  if (c.perturb) head.position.x += std::nextafter(1.0, 2.0) - 1.0;
  ClusterDecision d;
  d.head = head;
  d.navigation = nav;  // the up axis is every rank's own (the same display config)
  d.navigation.translation = Vec3d(s.navigation[0], s.navigation[1], s.navigation[2]);
  d.navigation.yaw = s.navigation[6];
  d.navigation.scale = s.navigation[7];
  return d;
}

std::string viewManifest(const ViewSpec& v) {
  std::string s;
  char b[64];
  auto add = [&](const char* name, const double* values, int n) {
    s += name;
    for (int i = 0; i < n; ++i) {
      std::snprintf(b, sizeof b, " %a", values[i]);
      s += b;
    }
    s += "\n";
  };
  const double eye[3] = {v.eyeInRoom.x, v.eyeInRoom.y, v.eyeInRoom.z};
  add("eye_in_room", eye, 3);
  const Mat4d m = v.clipFromRoom();
  double cells[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) cells[4 * c + r] = m[c][r];
  add("clip_from_room_column_major", cells, 16);
  return s;
}

}  // namespace cavern::cli
