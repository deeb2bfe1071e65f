// How many threads a command's --jobs default is (gur certify, gur execute,
// and the Python module's execute(jobs=0)).
#pragma once

namespace gur::cli {

/// The cores this process may run on: those of its CPU affinity mask
/// (taskset, a batch system's allocation, a container's cpuset), else
/// std::thread::hardware_concurrency(); at least 1. The default of --jobs.
unsigned available_cores() noexcept;

}  // namespace gur::cli
