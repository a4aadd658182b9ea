// Measures the per-frame cluster synchronisation cost (frame-state broadcast + payload + swap barrier) under mpirun.
//   mpirun -np N sync_bench [--frames F] [--csv FILE]     (scripts/bench-cluster.sh runs N = 1..4)
// Prints, for payload sizes 0 B to 1 MiB, the median and p99 of broadcast, barrier and their sum
// per frame, in microseconds, as seen by rank 0 (the frame clock's owner).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "cavern/cluster/ClusterSync.h"

using namespace cavern;
using Clock = std::chrono::steady_clock;

namespace {

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0.0;
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * double(v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 500;
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::atoi(argv[i + 1]);
    else if (a == "--csv") csv = argv[i + 1];
  }
  MpiSession mpi;
  ClusterSync sync(mpi, 30.0);
  const std::vector<uint32_t> payloads = {0, 1024, 65536, 1u << 20};
  std::FILE* out = nullptr;
  if (mpi.root() && !csv.empty()) {
    const bool fresh = !std::ifstream(csv).good();
    out = std::fopen(csv.c_str(), "a");
    if (out && fresh) std::fprintf(out, "ranks,payload_bytes,bcast_us_p50,bcast_us_p99,barrier_us_p50,barrier_us_p99,total_us_p50,total_us_p99\n");
  }
  if (mpi.root())
    std::printf("%d rank(s), %d frames per payload; microseconds per frame on rank 0\n"
                "%10s %12s %12s %12s %12s %12s %12s\n",
                mpi.size(), frames, "payload", "bcast p50", "bcast p99", "barrier p50", "barrier p99", "total p50", "total p99");
  for (uint32_t bytes : payloads) {
    std::vector<double> bc, ba, tot;
    std::vector<uint8_t> payload(bytes, 1);
    for (int k = -20; k < frames; ++k) {  // 20 warm-up frames
      ClusterFrameState s;
      s.frame = k;
      s.payloadBytes = bytes;
      const auto t0 = Clock::now();
      const double b = sync.broadcast(s, &payload);
      const double w = sync.swapBarrier(k);
      const double t = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      if (k >= 0) bc.push_back(b * 1000), ba.push_back(w * 1000), tot.push_back(t);
    }
    if (mpi.root()) {
      std::printf("%10u %12.1f %12.1f %12.1f %12.1f %12.1f %12.1f\n", bytes, percentile(bc, 0.5), percentile(bc, 0.99),
                  percentile(ba, 0.5), percentile(ba, 0.99), percentile(tot, 0.5), percentile(tot, 0.99));
      if (out)
        std::fprintf(out, "%d,%u,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n", mpi.size(), bytes, percentile(bc, 0.5), percentile(bc, 0.99),
                     percentile(ba, 0.5), percentile(ba, 0.99), percentile(tot, 0.5), percentile(tot, 0.99));
    }
  }
  if (out) std::fclose(out);
  return 0;
}
