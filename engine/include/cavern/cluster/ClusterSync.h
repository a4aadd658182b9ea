// Per-frame synchronisation of a cluster: rank 0's frame state to all, a software swap barrier, stats to rank 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cavern/cluster/MpiSession.h"
#include "cavern/math/Pose.h"

namespace cavern {

// Everything rank 0 decides for one frame and every rank needs to render it identically. Sent as
// bytes: every node of a cluster runs a build for the same architecture (byte order, double
// layout); the rasterizer's AVX2 and SSE2 paths give the same bits, so nodes may differ there.
struct ClusterFrameState {
  int64_t frame = 0;
  double displayTime = 0.0;        // seconds on the frame clock (replay: frame / rate)
  double headPosition[3] = {0, 0, 0};          // roomFromHead, metres
  double headOrientation[4] = {1, 0, 0, 0};    // w, x, y, z
  // roomFromScene: translation xyz, rotation about up as w x y (informative), yaw (radians), scale.
  double navigation[8] = {0, 0, 0, 1, 0, 0, 0, 1};
  uint64_t sceneVersion = 0;       // bumped by rank 0 for every scene change (payload follows)
  int32_t level = 0;               // the quality level rank 0's degradation chose (0: full)
  int32_t poseStatus = 0;          // rank 0's PoseStatus for the head (fresh, or held and why)
  double poseAgeMs = 0.0;          // rank 0's pose age at render start
  uint32_t flags = 0;              // STOP: this is the last frame
  uint32_t payloadBytes = 0;       // size of the payload broadcast after the state (scene changes)

  static constexpr uint32_t STOP = 1;

  Pose head() const noexcept;
  void setHead(const Pose& roomFromHead) noexcept;
};

// One rank's figures for one frame, gathered on rank 0 (summary.json, frames.csv).
struct RankFrameStats {
  int64_t frame = 0;
  double renderMs = 0.0;       // wall clock of this rank's render of its walls
  double presentMs = 0.0;      // image write or window present after the barrier
  double barrierWaitMs = 0.0;  // time spent in the swap barrier (a fast rank waits for the slowest)
  double syncMs = 0.0;         // time spent receiving the frame state
  int32_t viewsRendered = 0;   // wall x eye views this rank rasterized (only its own walls)
  int32_t viewsSkipped = 0;    // views it cleared without rasterizing (nothing in the frustum)
  int32_t level = 0;           // the quality level it rendered at (every rank: rank 0's)
  int32_t reused = 0;          // 1: it re-presented the previous frame (nothing changed)
  uint64_t sceneDigest = 0;    // a hash of the scene it rendered (instances, meshes, materials)
};

class ClusterSync {
public:
  // timeoutS: how long any rank may wait for another at a collective before the job is aborted
  // with a message naming the late rank and its host.
  ClusterSync(const MpiSession& mpi, double timeoutS);

  // Rank 0 sends `state` and `payload` (resized on the others to state.payloadBytes); the other
  // ranks receive them. Returns the milliseconds this rank spent.
  double broadcast(ClusterFrameState& state, std::vector<uint8_t>* payload = nullptr);

  // The software swap barrier before every present: returns when every rank has reached it for
  // `frame` (milliseconds waited). A rank that has not arrived within the timeout ends the job:
  // rank 0 names it (and its host); every rank checks that all are at the same frame.
  // (An MPI barrier is not genlock: the presents that follow still drift by the ranks' present
  // latency and vsync phase; see the README for NV swap groups.)
  double swapBarrier(int64_t frame);

  // One block of bytes between this rank and another (a sort-first tile on its way to the rank that
  // shows its wall). Tags below 1000 are free for callers.
  struct Transfer {
    int rank = 0;
    int tag = 0;
    void* data = nullptr;
    std::size_t bytes = 0;
  };
  // Posts every send and receive and returns when all are done (ms spent); one that is not done
  // within the timeout ends the job naming the rank it was waiting for.
  double exchange(int64_t frame, const std::vector<Transfer>& sends, const std::vector<Transfer>& receives);

  // Rank 0 receives every rank's stats (index = rank); other ranks get an empty vector.
  std::vector<RankFrameStats> gather(const RankFrameStats& mine);

  const MpiSession& mpi() const noexcept { return *mMpi; }

private:
  const MpiSession* mMpi;
  double mTimeoutS;
};

}  // namespace cavern
