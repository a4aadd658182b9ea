// The MPI job a cavern process is part of: start-up, rank, size, each rank's host, abort.
#pragma once

#include <string>
#include <vector>

namespace cavern {

class MpiSession {
public:
  // Initialises MPI (thread level FUNNELED: only the main thread calls MPI; the rasterizer's
  // workers never do) and gathers every rank's processor name. Throws Error if MPI fails.
  MpiSession();
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const noexcept { return mRank; }
  int size() const noexcept { return mSize; }
  bool root() const noexcept { return mRank == 0; }
  const std::string& host(int rank) const { return mHosts.at(static_cast<std::size_t>(rank)); }
  const std::vector<std::string>& hosts() const noexcept { return mHosts; }
  // "rank 2 (host node3)"
  std::string describeRank(int rank) const;

  // Prints `message` on stderr prefixed with this rank, then ends the whole job (MPI_Abort):
  // Open MPI 4.1 has no fault tolerance, so a stalled or failed rank ends every rank.
  [[noreturn]] void abort(const std::string& message, int code = 3) const;

  // True when this process was started by mpirun/mpiexec (Open MPI or MPICH environment).
  static bool launchedByMpirun() noexcept;

private:
  int mRank = 0;
  int mSize = 1;
  std::vector<std::string> mHosts;
};

}  // namespace cavern
