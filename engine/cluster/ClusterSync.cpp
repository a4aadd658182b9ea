// Per-frame cluster synchronisation on non-blocking MPI collectives with a deadline, so a stalled rank is named, not waited for forever.
#include "cavern/cluster/ClusterSync.h"

#include <mpi.h>

#include <chrono>
#include <string>
#include <thread>
#include <type_traits>

namespace cavern {
namespace {

static_assert(std::is_trivially_copyable_v<ClusterFrameState>);
static_assert(std::is_trivially_copyable_v<RankFrameStats>);

constexpr int TAG_ARRIVE = 7101;

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Polls `requests` until all complete (true) or `deadline` passes (false). Spins (yielding) for
// the first millisecond, then sleeps 50 us between tests: on an oversubscribed node a waiting
// rank must leave the CPU to the ranks still rendering.
bool waitUntil(MPI_Request* requests, int count, Clock::time_point deadline) {
  const auto spinUntil = Clock::now() + std::chrono::milliseconds(1);
  for (;;) {
    int done = 0;
    MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE);
    if (done) return true;
    const auto now = Clock::now();
    if (now >= deadline) return false;
    if (now < spinUntil)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::string secondsText(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g s", s);
  return b;
}

}  // namespace

Pose ClusterFrameState::head() const noexcept {
  Pose p;
  p.position = Vec3d(headPosition[0], headPosition[1], headPosition[2]);
  p.orientation = Quatd(headOrientation[0], headOrientation[1], headOrientation[2], headOrientation[3]);
  return p;
}

void ClusterFrameState::setHead(const Pose& p) noexcept {
  headPosition[0] = p.position.x, headPosition[1] = p.position.y, headPosition[2] = p.position.z;
  headOrientation[0] = p.orientation.w, headOrientation[1] = p.orientation.x;
  headOrientation[2] = p.orientation.y, headOrientation[3] = p.orientation.z;
}

ClusterSync::ClusterSync(const MpiSession& mpi, double timeoutS) : mMpi(&mpi), mTimeoutS(timeoutS) {}

double ClusterSync::broadcast(ClusterFrameState& state, std::vector<uint8_t>* payload) {
  const auto t0 = Clock::now();
  MPI_Request r;
  MPI_Ibcast(&state, sizeof state, MPI_BYTE, 0, MPI_COMM_WORLD, &r);
  if (!waitUntil(&r, 1, after(mTimeoutS)))
    mMpi->abort("no frame state from " + mMpi->describeRank(0) + " within " + secondsText(mTimeoutS) +
                " (rank 0 stalled or died); aborting the job");
  if (state.payloadBytes > 0) {
    std::vector<uint8_t> local;
    std::vector<uint8_t>& buf = payload ? *payload : local;
    buf.resize(state.payloadBytes);
    MPI_Ibcast(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, 0, MPI_COMM_WORLD, &r);
    if (!waitUntil(&r, 1, after(mTimeoutS)))
      mMpi->abort("the frame payload from " + mMpi->describeRank(0) + " did not arrive within " + secondsText(mTimeoutS));
  }
  return msSince(t0);
}

double ClusterSync::exchange(int64_t frame, const std::vector<Transfer>& sends, const std::vector<Transfer>& receives) {
  const auto t0 = Clock::now();
  std::vector<MPI_Request> requests(sends.size() + receives.size(), MPI_REQUEST_NULL);
  for (std::size_t i = 0; i < receives.size(); ++i)
    MPI_Irecv(receives[i].data, static_cast<int>(receives[i].bytes), MPI_BYTE, receives[i].rank, receives[i].tag,
              MPI_COMM_WORLD, &requests[i]);
  for (std::size_t i = 0; i < sends.size(); ++i)
    MPI_Isend(sends[i].data, static_cast<int>(sends[i].bytes), MPI_BYTE, sends[i].rank, sends[i].tag, MPI_COMM_WORLD,
              &requests[receives.size() + i]);
  if (!requests.empty() && !waitUntil(requests.data(), static_cast<int>(requests.size()), after(mTimeoutS))) {
    std::string late;
    for (std::size_t i = 0; i < requests.size(); ++i) {
      int done = 0;
      MPI_Test(&requests[i], &done, MPI_STATUS_IGNORE);
      if (!done) {
        late = i < receives.size() ? "the tile from " + mMpi->describeRank(receives[i].rank)
                                   : "the tile for " + mMpi->describeRank(sends[i - receives.size()].rank);
        break;
      }
    }
    mMpi->abort("sort-first tiles of frame " + std::to_string(frame) + ": " + late + " did not arrive within " +
                secondsText(mTimeoutS) + "; aborting the job");
  }
  return msSince(t0);
}

double ClusterSync::swapBarrier(int64_t frame) {
  const auto t0 = Clock::now();
  const int size = mMpi->size();
  // Each rank first tells rank 0 which frame it is at; rank 0 uses the arrivals to name a late
  // rank (a barrier alone cannot say who is missing), then all enter the non-blocking barrier.
  std::vector<int64_t> arrived(static_cast<std::size_t>(size), -1);
  std::vector<MPI_Request> arrivals;
  MPI_Request sent = MPI_REQUEST_NULL;
  if (mMpi->root()) {
    arrivals.resize(static_cast<std::size_t>(size - 1));
    for (int r = 1; r < size; ++r)
      MPI_Irecv(&arrived[r], 1, MPI_INT64_T, r, TAG_ARRIVE, MPI_COMM_WORLD, &arrivals[r - 1]);
  } else {
    MPI_Isend(&frame, 1, MPI_INT64_T, 0, TAG_ARRIVE, MPI_COMM_WORLD, &sent);
  }
  MPI_Request barrier;
  MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
  if (!waitUntil(&barrier, 1, after(mTimeoutS))) {
    if (mMpi->root()) {
      std::string late;
      for (int r = 1; r < size; ++r) {
        int done = 0;
        MPI_Test(&arrivals[r - 1], &done, MPI_STATUS_IGNORE);
        if (!done) late += (late.empty() ? "" : ", ") + mMpi->describeRank(r);
      }
      mMpi->abort("swap barrier of frame " + std::to_string(frame) + ": " + (late.empty() ? "a rank" : late) +
                  " did not arrive within " + secondsText(mTimeoutS) + " (stalled or dead); aborting the job");
    }
    // Give rank 0 the time to name the late rank, then end the job from here.
    if (!waitUntil(&barrier, 1, after(mTimeoutS)))
      mMpi->abort("swap barrier of frame " + std::to_string(frame) + " incomplete after " + secondsText(2 * mTimeoutS) +
                  "; rank 0 should have named the late rank");
  }
  if (mMpi->root()) {
    if (!arrivals.empty() && !waitUntil(arrivals.data(), static_cast<int>(arrivals.size()), after(mTimeoutS)))
      mMpi->abort("swap barrier of frame " + std::to_string(frame) + ": arrival messages lost");
    for (int r = 1; r < size; ++r)
      if (arrived[r] != frame)
        mMpi->abort("swap barrier: " + mMpi->describeRank(r) + " is at frame " + std::to_string(arrived[r]) +
                    ", rank 0 at frame " + std::to_string(frame) + " (ranks out of step)");
  } else {
    MPI_Wait(&sent, MPI_STATUS_IGNORE);
  }
  return msSince(t0);
}

std::vector<RankFrameStats> ClusterSync::gather(const RankFrameStats& mine) {
  std::vector<RankFrameStats> all(mMpi->root() ? static_cast<std::size_t>(mMpi->size()) : 0);
  MPI_Request r;
  MPI_Igather(&mine, sizeof mine, MPI_BYTE, mMpi->root() ? all.data() : nullptr, sizeof mine, MPI_BYTE, 0,
              MPI_COMM_WORLD, &r);
  if (!waitUntil(&r, 1, after(mTimeoutS)))
    mMpi->abort("frame statistics of frame " + std::to_string(mine.frame) + " not gathered within " +
                secondsText(mTimeoutS));
  return all;
}

}  // namespace cavern
