// The `gur eval` queries that need the exact reference ("slice",
// "partition"). In a build without gur::exact (GUR_BUILD_EXACT=OFF) they get
// an error answer that says so.
#pragma once

#include "gur/io/query.hpp"

namespace gur::cli {

/// Answers a slice or partition query; sets `exit_code` (0, or 2 for a bad
/// query or a build without the exact reference).
gur::io::OrderedJson answer_exact_query(const gur::io::QueryEnvelope& env, int& exit_code);

}  // namespace gur::cli
