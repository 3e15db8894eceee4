// The processes a campaign is split over: under an MPI launcher (mpirun -np R, srun) the R
// ranks of MPI_COMM_WORLD, otherwise this process alone. Each rank flies a contiguous block
// of draws and the first rank gathers the blocks in rank order, so the merged results are in
// draw order whatever R is. Built with MPI when CMake finds it (ROTORFORGE_MPI); a build
// without MPI still recognises a launcher (launcher_env.hpp) and says so rather than run R
// full copies of the campaign.
#pragma once

#include <vector>

#include "design/verify/launcher_env.hpp"

namespace rotorforge::verify {

class ProcessGroup {
 public:
  // The world group; initialises MPI on first use when started under a launcher (MPI_Finalize
  // runs at exit). Without a launcher no MPI call is made.
  static ProcessGroup& world();
  // This process alone, whatever launched it (`design --verify-draws`, which is not split).
  static const ProcessGroup& single();

  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  bool root() const noexcept { return rank_ == 0; }
  // Started by a launcher with several processes, but this build has no MPI.
  bool launched_without_mpi() const noexcept { return launched_without_mpi_; }
  const LauncherEnv& launcher() const noexcept { return env_; }
  static bool built_with_mpi() noexcept;

  // The block [first, first + count) of `total` items that this rank takes.
  void block(long total, long& first, long& count) const noexcept;
  // The block of rank `rank` out of `size`: contiguous, in rank order, sizes differing by at
  // most one; empty for some ranks when size > total.
  static void block_of(long total, int rank, int size, long& first, long& count) noexcept;
  // Concatenates every rank's values on the root in rank order (empty on the others).
  std::vector<double> gather(const std::vector<double>& local) const;
  // Concatenates every rank's values in rank order on every rank; the ranks' sizes may
  // differ (and be 0). A collective: every rank of the group must call it.
  std::vector<double> all_gather(const std::vector<double>& local) const;
  // Stops every rank after a failure on one (MPI_Abort); a no-op alone.
  [[noreturn]] void abort(int code) const;

 private:
  explicit ProcessGroup(bool use_launcher);
  int rank_ = 0, size_ = 1;
  bool launched_without_mpi_ = false;
  LauncherEnv env_;
};

}  // namespace rotorforge::verify
