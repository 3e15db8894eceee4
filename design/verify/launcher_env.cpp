#include "design/verify/launcher_env.hpp"

#include <cstdlib>
#include <initializer_list>

namespace rotorforge::verify {

namespace {
int env_int(const char* name, int fallback) noexcept {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  return end && *end == '\0' && x >= 0 && x < 1 << 24 ? static_cast<int>(x) : fallback;
}
}  // namespace

LauncherEnv launcher_env() noexcept {
  LauncherEnv e;
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    const int s = env_int(size, 0);
    if (s > 0) {
      e.size = s;
      break;
    }
  }
  for (const char* rank : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    const int r = env_int(rank, -1);
    if (r >= 0) {
      e.rank = r;
      break;
    }
  }
  return e;
}

}  // namespace rotorforge::verify
