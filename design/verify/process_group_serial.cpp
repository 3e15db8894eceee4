// ProcessGroup of a build without MPI: always this process alone.
#include <cstdlib>

#include "design/common/output_dir.hpp"
#include "design/verify/process_group.hpp"

namespace rotorforge::verify {

ProcessGroup::ProcessGroup(bool use_launcher) : env_(use_launcher ? launcher_env() : LauncherEnv{}) {
  launched_without_mpi_ = env_.launched();
}

ProcessGroup& ProcessGroup::world() {
  static ProcessGroup g(true);
  return g;
}

const ProcessGroup& ProcessGroup::single() {
  static const ProcessGroup g(false);
  return g;
}

bool ProcessGroup::built_with_mpi() noexcept { return false; }

std::vector<double> ProcessGroup::gather(const std::vector<double>& local) const { return local; }

std::vector<double> ProcessGroup::all_gather(const std::vector<double>& local) const { return local; }

void ProcessGroup::abort(int code) const {
  abandon_live_output_dirs();  // std::exit runs no destructor of the stack's OutputDirs
  std::exit(code);
}

}  // namespace rotorforge::verify
