// The picture of one execution (gur execute --svg): the trajectories with
// and without estimation over the actual C-slice, with the nominal C-slice
// and the plan; the force error and the distance to the actual C-arc
// against time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gur/fast/task.hpp"
#include "gur/motion/execution.hpp"
#include "gur/motion/plan.hpp"

namespace gur::cli {

struct ExecutionPicture {
  const fast::Task& nominal;
  const fast::Task& actual;
  const motion::Plan& plan;
  const std::vector<motion::TracePoint>& with;
  const std::vector<motion::TracePoint>& without;
  std::uint64_t seed = 0;
  double force = 1.0;  ///< f_d, for the force axis
};

/// A standalone SVG document.
std::string execution_svg(const ExecutionPicture& p);

}  // namespace gur::cli
