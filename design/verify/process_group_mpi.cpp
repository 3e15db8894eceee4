// ProcessGroup over MPI_COMM_WORLD (Open MPI). MPI is initialised only under a launcher, so a
// plain `rotorforge verify` makes no MPI call (a singleton MPI_Init can be slow or need a
// network). The threads of a rank make no MPI calls: MPI_THREAD_FUNNELED is enough.
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

#include "design/common/output_dir.hpp"
#include "design/verify/process_group.hpp"

namespace rotorforge::verify {

namespace {
void finalize_mpi() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized) MPI_Finalize();
}
}  // namespace

ProcessGroup::ProcessGroup(bool use_launcher) : env_(use_launcher ? launcher_env() : LauncherEnv{}) {
  if (!env_.launched()) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  std::atexit(finalize_mpi);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

ProcessGroup& ProcessGroup::world() {
  static ProcessGroup g(true);
  return g;
}

const ProcessGroup& ProcessGroup::single() {
  static const ProcessGroup g(false);
  return g;
}

bool ProcessGroup::built_with_mpi() noexcept { return true; }

std::vector<double> ProcessGroup::gather(const std::vector<double>& local) const {
  if (size_ == 1) return local;
  const int n = static_cast<int>(local.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  if (rank_ == 0) {
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += counts[static_cast<std::size_t>(r)];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

std::vector<double> ProcessGroup::all_gather(const std::vector<double>& local) const {
  if (size_ == 1) return local;
  // The sizes first (one int per rank), then the values at their offsets in rank order.
  const int n = static_cast<int>(local.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[static_cast<std::size_t>(r)] = total;
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<double> all(static_cast<std::size_t>(total));
  // MPI wants a valid address even for an empty block.
  double none = 0;
  MPI_Allgatherv(n > 0 ? local.data() : &none, n, MPI_DOUBLE, total > 0 ? all.data() : &none, counts.data(),
                 offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

void ProcessGroup::abort(int code) const {
  // MPI_Abort ends this process without unwinding: no staging folder of this rank's output
  // may stay behind (the other ranks get SIGTERM, which their signal thread handles).
  abandon_live_output_dirs();
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace rotorforge::verify
