#include "gur/motion/plan.hpp"

namespace gur::motion {

const char* to_string(SegmentKind k) noexcept {
  switch (k) {
    case SegmentKind::free:
      return "free";
    case SegmentKind::carc:
      return "carc";
  }
  return "unknown";
}

}  // namespace gur::motion
