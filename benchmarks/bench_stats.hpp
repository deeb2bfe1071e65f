// Repetitions with aggregates, the same for every gur benchmark program:
// GUR_BENCH_REPEATED(fn, n) registers fn to run n times and to report only
// the aggregates: mean, median, stddev, cv, and the max ("worst") and min
// over the repetitions (benchmarks/report.py reads median and max).
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

namespace gur_bench {

inline double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
inline double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace gur_bench

#define GUR_BENCH_REPEATED(fn, n)                   \
  BENCHMARK(fn)                                     \
      ->Repetitions(n)                              \
      ->ReportAggregatesOnly(true)                  \
      ->ComputeStatistics("max", gur_bench::max_of) \
      ->ComputeStatistics("min", gur_bench::min_of)
