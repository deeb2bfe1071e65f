#include "cores.hpp"

#include <sched.h>

#include <algorithm>
#include <thread>

namespace gur::cli {

unsigned available_cores() noexcept {
  // A mask of up to 1024 CPUs (glibc's cpu_set_t); on a larger machine
  // sched_getaffinity fails with EINVAL and the count of all cores is used.
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return static_cast<unsigned>(n);
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace gur::cli
