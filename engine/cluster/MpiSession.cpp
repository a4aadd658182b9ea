// Starts and ends the MPI job, and learns which host each rank runs on.
#include "cavern/cluster/MpiSession.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "cavern/base/Error.h"

namespace cavern {

MpiSession::MpiSession() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw Error("MPI_Init_thread failed: cannot start the cluster job");
  MPI_Comm_rank(MPI_COMM_WORLD, &mRank);
  MPI_Comm_size(MPI_COMM_WORLD, &mSize);
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int len = 0;
  MPI_Get_processor_name(name, &len);
  std::vector<char> all(static_cast<std::size_t>(mSize) * MPI_MAX_PROCESSOR_NAME, '\0');
  MPI_Allgather(name, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, all.data(), MPI_MAX_PROCESSOR_NAME, MPI_CHAR, MPI_COMM_WORLD);
  for (int r = 0; r < mSize; ++r) {
    const char* n = all.data() + static_cast<std::size_t>(r) * MPI_MAX_PROCESSOR_NAME;
    mHosts.emplace_back(n, strnlen(n, MPI_MAX_PROCESSOR_NAME));
  }
}

MpiSession::~MpiSession() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

std::string MpiSession::describeRank(int rank) const {
  return "rank " + std::to_string(rank) + " (host " + (rank >= 0 && rank < mSize ? host(rank) : "?") + ")";
}

void MpiSession::abort(const std::string& message, int code) const {
  std::fprintf(stderr, "cavern cluster, %s: %s\n", describeRank(mRank).c_str(), message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

bool MpiSession::launchedByMpirun() noexcept {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

}  // namespace cavern
