// Private spelling of the rules of the uncertainty functions (beta_max,
// contact_vertex, contact_edge): unc:: is mr::sharp of the interval module
// gur/fast/midrad.hpp, where each rule's bound is derived beside it (sums
// with their exact two-sum error, eup(e) = e·kUp + kEta, hyp, norm_of, the
// asin enclosure, angle reduction). Not installed; the public bound
// constants are in gur/fast/uncertainty.hpp.
#pragma once

#include "gur/fast/midrad.hpp"

namespace gur::fast {

namespace unc = mr::sharp;

}  // namespace gur::fast
