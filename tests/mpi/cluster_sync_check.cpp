// Runs under mpirun: checks the cluster's frame-state broadcast, swap barrier and stats gather, and that a stalled rank is named.
//   cluster_sync_check [--frames N] [--timeout S] [--stall-rank R --stall-frame K]
// Every rank recomputes the state rank 0 should have sent from the frame number alone (an
// independent formula) and compares it bit for bit; rank 0 checks the gathered stats.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "cavern/cluster/ClusterSync.h"

using namespace cavern;

namespace {

ClusterFrameState expected(int64_t k) {
  ClusterFrameState s;
  s.frame = k;
  s.displayTime = double(k) / 90.0;
  const double a = 0.01 * double(k);
  s.headPosition[0] = std::sin(a), s.headPosition[1] = 1.7 + 0.01 * std::cos(3 * a), s.headPosition[2] = 0.5 * a;
  s.headOrientation[0] = std::cos(a / 2), s.headOrientation[2] = std::sin(a / 2);
  s.sceneVersion = uint64_t(k / 7);
  s.level = int32_t(k % 3);
  s.poseStatus = int32_t(k % 4);
  s.poseAgeMs = 0.25 * double(k);
  s.payloadBytes = uint32_t(k % 4 == 0 ? 1000 + k : 0);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int64_t frames = 40, stallRank = -1, stallFrame = -1;
  double timeout = 10.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::atoll(argv[i + 1]);
    else if (a == "--timeout") timeout = std::atof(argv[i + 1]);
    else if (a == "--stall-rank") stallRank = std::atoll(argv[i + 1]);
    else if (a == "--stall-frame") stallFrame = std::atoll(argv[i + 1]);
    else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
  }
  MpiSession mpi;
  ClusterSync sync(mpi, timeout);
  int failures = 0;
  for (int64_t k = 0; k < frames; ++k) {
    ClusterFrameState s;
    std::vector<uint8_t> payload;
    if (mpi.root()) {
      s = expected(k);
      payload.assign(s.payloadBytes, 0);
      for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = uint8_t(i * 31 + k);
    }
    sync.broadcast(s, &payload);
    const ClusterFrameState e = expected(k);
    if (std::memcmp(&s, &e, sizeof s) != 0) {
      std::fprintf(stderr, "rank %d frame %lld: frame state differs from rank 0's\n", mpi.rank(), (long long)k);
      ++failures;
    }
    for (std::size_t i = 0; i < payload.size(); ++i)
      if (payload[i] != uint8_t(i * 31 + k)) { ++failures; break; }
    if (payload.size() != e.payloadBytes) ++failures;
    if (mpi.rank() == stallRank && k == stallFrame) {
      std::fprintf(stderr, "rank %d: stalling at frame %lld (injected)\n", mpi.rank(), (long long)k);
      std::this_thread::sleep_for(std::chrono::seconds(3600));
    }
    const double waited = sync.swapBarrier(k);
    RankFrameStats st;
    st.frame = k;
    st.barrierWaitMs = waited;
    st.viewsRendered = mpi.rank() + 1;
    const auto all = sync.gather(st);
    if (mpi.root()) {
      for (int r = 0; r < mpi.size(); ++r)
        if (all[r].frame != k || all[r].viewsRendered != r + 1) {
          std::fprintf(stderr, "frame %lld: stats of rank %d wrong\n", (long long)k, r);
          ++failures;
        }
    }
  }
  if (mpi.root()) std::printf("cluster_sync_check: %d ranks, %lld frames, %d failures\n", mpi.size(), (long long)frames, failures);
  return failures == 0 ? 0 : 1;
}
