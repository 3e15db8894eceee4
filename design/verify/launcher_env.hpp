// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun), read from the
// environment the launchers set: Open MPI's OMPI_COMM_WORLD_SIZE / _RANK, PMIx's PMIX_RANK
// with OMPI's size, MPICH/Hydra's and Slurm's PMI_SIZE / PMI_RANK. A build without MPI uses
// it to refuse to run R full copies of a campaign.
#pragma once

namespace rotorforge::verify {

struct LauncherEnv {
  int size = 1;  // processes the launcher started (1: not under a launcher)
  int rank = 0;
  bool launched() const noexcept { return size > 1; }
};

LauncherEnv launcher_env() noexcept;

}  // namespace rotorforge::verify
