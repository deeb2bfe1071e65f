// The C-slice three ways on the same inputs: the float slice (gur::fast,
// C_contact with certified decisions and the vertical decomposition of
// C_free), the exact slice (gur::exact, CGAL arrangement and exact
// classification), and CGAL's own minkowski_sum_2 of B and −R(φ)A (the
// boundary only) by each strategy; and the C-item partition, float and
// exact. Inputs are prepared outside the timed loops.
//
// The orientation is the rational t = tan(φ/2) nearest φ (HalfAngle::near,
// tolerance 1e-12), so that the float slice is computed at exactly the
// rotation the exact slice and CGAL use (its rounded cosine and sine).
// The target (docs/cell-partition.md §8.3): BM_FloatSlice_* at least 100
// times faster than BM_CgalMinkowski_ReducedConvolution_* (CGAL's default
// minkowski_sum_2).
// minkowski_sum_2 computes the boundary only; BM_FloatSliceBoundary_* is the
// like-for-like figure: the float slice's C_contact (candidates, crossings,
// pieces with their contacts, G_contact) without the vertical decomposition
// of C_free (SliceOptions::decompose_free = false).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "bench_stats.hpp"
#include "gur/compare/slice_check.hpp"
#include "gur/exact/slice.hpp"
#include "gur/exact/slice_minkowski.hpp"
#include "gur/exact/slice_partition.hpp"
#include "gur/fast/slice.hpp"
#include "gur/fast/slice_partition.hpp"
#include "gur/fast/task.hpp"

namespace {

// Repetitions of every benchmark (median and worst over them).
constexpr int kRepetitions = 5;
#define GUR_BENCH(fn) GUR_BENCH_REPEATED(fn, kRepetitions)

using namespace gur;

fast::Polygon polygon(std::vector<fast::Vec2> v) {
  fast::Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.01);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

// The inputs of one slice benchmark.
struct SliceInput {
  fast::Task task;
  exact::HalfAngle t;
  compare::FloatRotation rotation;
};

SliceInput peg(double phi) {
  SliceInput in{fast::default_task(), exact::HalfAngle::near(phi, 1e-12), {}};
  in.rotation = compare::float_rotation(exact::compute_slice(in.task, in.t));
  return in;
}

// A triangle against a square (CB a convex heptagon).
SliceInput convex(double phi) {
  fast::Task task;
  task.name = "triangle-in-square";
  task.moving = polygon({{0, 0}, {2, 0}, {1, 1}});
  task.statics.push_back(polygon({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  SliceInput in{task, exact::HalfAngle::near(phi, 1e-12), {}};
  in.rotation = compare::float_rotation(exact::compute_slice(in.task, in.t));
  return in;
}

// Two random star-shaped 8-gons (non-convex), fixed seed.
SliceInput star8(double phi) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto star = [&](fast::Vec2 c, double r) {
    std::vector<fast::Vec2> v;
    for (int i = 0; i < 8; ++i) {
      const double th = 2 * 3.141592653589793 * (i + 0.45 * u(rng)) / 8;
      const double rr = r * (0.4 + 0.6 * u(rng));
      v.push_back({c.x + rr * std::cos(th), c.y + rr * std::sin(th)});
    }
    return polygon(v);
  };
  fast::Task task;
  task.name = "star8";
  task.moving = star({0, 0.5}, 1.0);
  task.statics.push_back(star({0.3, -1.5}, 1.5));
  SliceInput in{task, exact::HalfAngle::near(phi, 1e-12), {}};
  in.rotation = compare::float_rotation(exact::compute_slice(in.task, in.t));
  return in;
}

void float_slice(benchmark::State& state, const SliceInput& in) {
  for (auto _ : state) {
    fast::Slice s = fast::compute_slice(in.task, in.rotation.r, in.rotation.err);
    benchmark::DoNotOptimize(s);
  }
}

void float_slice_boundary(benchmark::State& state, const SliceInput& in) {
  const fast::SliceOptions boundary_only{.decompose_free = false};
  for (auto _ : state) {
    fast::Slice s = fast::compute_slice(in.task, in.rotation.r, in.rotation.err, boundary_only);
    benchmark::DoNotOptimize(s);
  }
}

void float_slice_libm(benchmark::State& state, const SliceInput& in) {
  const double phi = in.t.phi();
  for (auto _ : state) {
    fast::Slice s = fast::compute_slice(in.task, phi);
    benchmark::DoNotOptimize(s);
  }
}

void exact_slice(benchmark::State& state, const SliceInput& in) {
  for (auto _ : state) {
    exact::Slice s = exact::compute_slice(in.task, in.t);
    benchmark::DoNotOptimize(s);
  }
}

void cgal_minkowski(benchmark::State& state, const SliceInput& in, exact::MinkowskiStrategy s) {
  const exact::MinkowskiSum sum(in.task, in.t);
  for (auto _ : state) {
    std::size_t edges = sum.run(s);
    benchmark::DoNotOptimize(edges);
  }
}

const SliceInput& peg005() {
  static const SliceInput in = peg(0.05);
  return in;
}
const SliceInput& peg0() {
  static const SliceInput in = peg(0.0);
  return in;
}
const SliceInput& convex03() {
  static const SliceInput in = convex(0.3);
  return in;
}
const SliceInput& star03() {
  static const SliceInput in = star8(0.3);
  return in;
}

// --- the peg-in-hole at φ = 0.05 (t = 23999/959760): generic, certified.
void BM_FloatSlice_Peg_Phi005(benchmark::State& st) { float_slice(st, peg005()); }
void BM_FloatSlice_Peg_Phi005_Libm(benchmark::State& st) { float_slice_libm(st, peg005()); }
void BM_FloatSliceBoundary_Peg_Phi005(benchmark::State& st) { float_slice_boundary(st, peg005()); }
void BM_ExactSlice_Peg_Phi005(benchmark::State& st) { exact_slice(st, peg005()); }
void BM_CgalMinkowski_ReducedConvolution_Peg_Phi005(benchmark::State& st) {
  cgal_minkowski(st, peg005(), exact::MinkowskiStrategy::reduced_convolution);
}
void BM_CgalMinkowski_FullConvolution_Peg_Phi005(benchmark::State& st) {
  cgal_minkowski(st, peg005(), exact::MinkowskiStrategy::full_convolution);
}
void BM_CgalMinkowski_VerticalDecomposition_Peg_Phi005(benchmark::State& st) {
  cgal_minkowski(st, peg005(), exact::MinkowskiStrategy::vertical_decomposition);
}
void BM_CgalMinkowski_SmallSideAngleBisector_Peg_Phi005(benchmark::State& st) {
  cgal_minkowski(st, peg005(), exact::MinkowskiStrategy::small_side_angle_bisector);
}
// --- the peg-in-hole at φ = 0: edges along edges, the float slice says uncertain.
void BM_FloatSlice_Peg_Phi0(benchmark::State& st) { float_slice(st, peg0()); }
void BM_FloatSliceBoundary_Peg_Phi0(benchmark::State& st) { float_slice_boundary(st, peg0()); }
void BM_ExactSlice_Peg_Phi0(benchmark::State& st) { exact_slice(st, peg0()); }
void BM_CgalMinkowski_ReducedConvolution_Peg_Phi0(benchmark::State& st) {
  cgal_minkowski(st, peg0(), exact::MinkowskiStrategy::reduced_convolution);
}
// --- a convex pair and a non-convex pair.
void BM_FloatSlice_Convex_Phi03(benchmark::State& st) { float_slice(st, convex03()); }
void BM_FloatSliceBoundary_Convex_Phi03(benchmark::State& st) {
  float_slice_boundary(st, convex03());
}
void BM_ExactSlice_Convex_Phi03(benchmark::State& st) { exact_slice(st, convex03()); }
void BM_CgalMinkowski_ReducedConvolution_Convex_Phi03(benchmark::State& st) {
  cgal_minkowski(st, convex03(), exact::MinkowskiStrategy::reduced_convolution);
}
void BM_FloatSlice_Star8_Phi03(benchmark::State& st) { float_slice(st, star03()); }
void BM_FloatSliceBoundary_Star8_Phi03(benchmark::State& st) { float_slice_boundary(st, star03()); }
void BM_ExactSlice_Star8_Phi03(benchmark::State& st) { exact_slice(st, star03()); }
void BM_CgalMinkowski_ReducedConvolution_Star8_Phi03(benchmark::State& st) {
  cgal_minkowski(st, star03(), exact::MinkowskiStrategy::reduced_convolution);
}
// --- the C-item partition of the peg-in-hole over all orientations.
void BM_FloatPartition_Peg(benchmark::State& st) {
  const fast::Task task = fast::default_task();
  for (auto _ : st) {
    fast::Partition p = fast::compute_partition(task);
    benchmark::DoNotOptimize(p);
  }
}
void BM_ExactPartition_Peg(benchmark::State& st) {
  const fast::Task task = fast::default_task();
  for (auto _ : st) {
    exact::Partition p = exact::compute_partition(task);
    benchmark::DoNotOptimize(p);
  }
}

}  // namespace

GUR_BENCH(BM_FloatSlice_Peg_Phi005)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSlice_Peg_Phi005_Libm)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSliceBoundary_Peg_Phi005)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_ExactSlice_Peg_Phi005)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_CgalMinkowski_ReducedConvolution_Peg_Phi005)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_CgalMinkowski_FullConvolution_Peg_Phi005)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_CgalMinkowski_VerticalDecomposition_Peg_Phi005)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_CgalMinkowski_SmallSideAngleBisector_Peg_Phi005)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSlice_Peg_Phi0)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSliceBoundary_Peg_Phi0)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_ExactSlice_Peg_Phi0)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_CgalMinkowski_ReducedConvolution_Peg_Phi0)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSlice_Convex_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSliceBoundary_Convex_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_ExactSlice_Convex_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_CgalMinkowski_ReducedConvolution_Convex_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSlice_Star8_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatSliceBoundary_Star8_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_ExactSlice_Star8_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_CgalMinkowski_ReducedConvolution_Star8_Phi03)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_FloatPartition_Peg)->Unit(benchmark::kMillisecond);
GUR_BENCH(BM_ExactPartition_Peg)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
