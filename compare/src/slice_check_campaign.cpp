// The cases of the slice and partition cross-check (docs/cell-partition.md
// §9.3): one generator per family, deterministic for a seed, and the
// campaign that runs them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "gur/compare/slice_check.hpp"
#include "gur/fast/validate.hpp"

namespace gur::compare {

namespace {

using fast::Polygon;
using fast::Task;
using fast::Vec2;
using Rng = std::mt19937_64;

Polygon polygon(std::vector<Vec2> v, double eps = 0.01) {
  Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), eps);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

double uniform(Rng& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}
int integer(Rng& rng, int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }

// A random rational t = p/q, |t| ≤ bound.
exact::HalfAngle random_t(Rng& rng, int den_max = 64, int bound = 4) {
  const int q = integer(rng, 1, den_max);
  const int p = integer(rng, -bound * q, bound * q);
  return exact::HalfAngle::of(std::to_string(p) + "/" + std::to_string(q));
}

// A star-shaped simple polygon about c (angle gaps below π), optionally
// snapped to multiples of 1/64; convex when `convex` (points on a circle).
std::vector<Vec2> star(Rng& rng, Vec2 c, double radius, int n, bool snap, bool convex) {
  std::vector<Vec2> v;
  const double turn = uniform(rng, 0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * std::numbers::pi * (i + turn + 0.45 * uniform(rng, 0.0, 1.0)) / n;
    const double r = convex ? radius : radius * uniform(rng, 0.3, 1.0);
    Vec2 p{c.x + r * std::cos(th), c.y + r * std::sin(th)};
    if (snap) p = {std::round(p.x * 64) / 64, std::round(p.y * 64) / 64};
    v.push_back(p);
  }
  return v;
}

bool valid(const Task& t) {
  for (const auto& d : fast::validate(t)) {
    if (d.severity == fast::Severity::error) return false;
  }
  return true;
}

// A C-shaped cavity (a square ring with a slot at the top narrower than A):
// the cavity is a hole of CB.
Task cavity(Rng& rng) {
  Task t;
  const double w = uniform(rng, 1.0, 2.0), h = uniform(rng, 1.0, 2.0);
  t.moving = polygon({{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}});
  const double s = uniform(rng, 8.0, 12.0), a = uniform(rng, 1.0, 2.5);
  const double m = uniform(rng, 0.3, 0.9) * std::min(w, h);
  const double c = s / 2;
  t.statics.push_back(polygon({{0, 0},
                               {s, 0},
                               {s, s},
                               {c + m / 2, s},
                               {c + m / 2, s - a},
                               {s - a, s - a},
                               {s - a, a},
                               {a, a},
                               {a, s - a},
                               {c - m / 2, s - a},
                               {c - m / 2, s},
                               {0, s}}));
  return t;
}

// Four bars around a room, gaps narrower than A: a hole of CB only in the
// union over the objects.
Task room(Rng& rng) {
  Task t;
  const double w = uniform(rng, 1.5, 2.5);
  t.moving = polygon({{-w / 2, -w / 2}, {w / 2, -w / 2}, {w / 2, w / 2}, {-w / 2, w / 2}});
  const double g = uniform(rng, 0.2, 0.8), s = uniform(rng, 8.0, 12.0), b = 1.0;
  t.statics = {
      polygon({{0, 0}, {s, 0}, {s, b}, {0, b}}),
      polygon({{s + g, 0}, {s + g + b, 0}, {s + g + b, s}, {s + g, s}}),
      polygon({{b + g, s + g}, {s + g + b, s + g}, {s + g + b, s + g + b}, {b + g, s + g + b}}),
      polygon({{0, b + g}, {b, b + g}, {b, s + g + b}, {0, s + g + b}})};
  return t;
}

Task random_task(Rng& rng, int objects, int min_n, int max_n, bool convex) {
  for (;;) {
    Task t;
    const bool snap = integer(rng, 0, 1) == 1;
    t.moving = polygon(star(rng, {0.0, 0.3}, 1.0, integer(rng, min_n, max_n), snap, convex));
    for (int k = 0; k < objects; ++k) {
      // Two columns, a row per two objects.
      const int column = k % 2, row = k / 2;
      const Vec2 c{3.0 * column - 1.0, -2.0 - 3.0 * row};
      t.statics.push_back(
          polygon(star(rng, c, uniform(rng, 0.8, 1.4), integer(rng, min_n, max_n), snap, convex)));
    }
    if (valid(t)) return t;
  }
}

// A rectilinear task: a rectangle against one or two histograms.
Task rectilinear(Rng& rng) {
  Task t;
  const int w = integer(rng, 1, 3), h = integer(rng, 1, 3);
  t.moving = polygon({{0, 0}, {1.0 * w, 0}, {1.0 * w, 1.0 * h}, {0, 1.0 * h}});
  const int cols = integer(rng, 1, 4);
  std::vector<int> hs;
  hs.reserve(static_cast<std::size_t>(cols));
  for (int i = 0; i < cols; ++i) hs.push_back(integer(rng, 1, 3));
  const double x0 = -3, y0 = -5;
  std::vector<Vec2> v = {{x0, y0}, {x0 + cols, y0}};
  for (int i = cols - 1; i >= 0; --i) {
    v.push_back({x0 + i + 1, y0 + hs[i]});
    if (i == 0 || hs[i - 1] != hs[i]) v.push_back({x0 + i, y0 + hs[i]});
  }
  t.statics.push_back(polygon(v));
  return t;
}

// The rational t nearest an orientation where an edge of A is parallel to
// an edge of B (a near-degenerate orientation; exact when rational).
exact::HalfAngle parallel_t(Rng& rng, const Task& t) {
  const auto& a = t.moving.vertices;
  const auto& b = t.statics.front().vertices;
  const std::size_t i = static_cast<std::size_t>(integer(rng, 0, static_cast<int>(a.size()) - 1));
  const std::size_t j = static_cast<std::size_t>(integer(rng, 0, static_cast<int>(b.size()) - 1));
  const Vec2 d = a[(i + 1) % a.size()] - a[i], e = b[(j + 1) % b.size()] - b[j];
  double phi = std::atan2(e.y, e.x) - std::atan2(d.y, d.x);
  if (integer(rng, 0, 1)) phi += std::numbers::pi;
  while (phi > std::numbers::pi) phi -= 2 * std::numbers::pi;
  while (phi <= -std::numbers::pi) phi += 2 * std::numbers::pi;
  return exact::HalfAngle::near(phi, integer(rng, 0, 1) ? 1e-15 : 1e-6);
}

struct SliceCase {
  Task task;
  exact::HalfAngle t;
};

SliceCase slice_case(SliceFamily f, Rng& rng, std::uint64_t index) {
  switch (f) {
    case SliceFamily::peg_in_hole: {
      static const char* fixed[] = {"0", "120/4799", "1", "-1", "inf", "1/40", "-1/40"};
      if (index < std::size(fixed))
        return {fast::default_task(), exact::HalfAngle::parse(fixed[index])};
      return {fast::default_task(), random_t(rng, 1000, 3)};
    }
    case SliceFamily::convex_convex:
      return {random_task(rng, 1, 3, 7, true), random_t(rng)};
    case SliceFamily::holes:
      return {index % 2 ? room(rng) : cavity(rng), random_t(rng, 64, 1)};
    case SliceFamily::several_objects:
      return {random_task(rng, integer(rng, 2, 4), 3, 6, false), random_t(rng)};
    case SliceFamily::random_simple:
      return {random_task(rng, 1, 3, 9, false), random_t(rng)};
    case SliceFamily::degenerate: {
      if (index % 2 == 0) {
        static const char* axis[] = {"0", "1", "-1", "inf"};
        return {rectilinear(rng), exact::HalfAngle::parse(axis[integer(rng, 0, 3)])};
      }
      Task t = random_task(rng, 1, 3, 6, false);
      const exact::HalfAngle h = parallel_t(rng, t);
      return {std::move(t), h};
    }
    case SliceFamily::count_:
      break;
  }
  return {fast::default_task(), exact::HalfAngle::of("0")};
}

// Partition cases: small tasks (the exact partition's cost grows with the
// cube of the number of candidate contacts).
Task partition_case(SliceFamily f, Rng& rng, std::uint64_t index) {
  switch (f) {
    case SliceFamily::peg_in_hole:
      return fast::default_task();
    case SliceFamily::convex_convex:
      return random_task(rng, 1, 3, 4, true);
    case SliceFamily::holes: {
      // The cavity with a triangle for A (fewer candidate contacts than a
      // rectangle: the exact partition stays around a second).
      Task t = cavity(rng);
      const double r = uniform(rng, 0.6, 1.0);
      t.moving = polygon({{-r, -0.6 * r}, {r, -0.6 * r}, {0.1 * r, r}});
      (void)index;
      return t;
    }
    case SliceFamily::several_objects:
      return random_task(rng, 2, 3, 3, false);
    case SliceFamily::random_simple:
      return random_task(rng, 1, 3, 5, false);
    case SliceFamily::degenerate:
      return rectilinear(rng);
    case SliceFamily::count_:
      break;
  }
  return fast::default_task();
}

}  // namespace

std::string_view to_string(SliceFamily f) noexcept {
  switch (f) {
    case SliceFamily::peg_in_hole:
      return "peg_in_hole";
    case SliceFamily::convex_convex:
      return "convex_convex";
    case SliceFamily::holes:
      return "holes";
    case SliceFamily::several_objects:
      return "several_objects";
    case SliceFamily::random_simple:
      return "random_simple";
    case SliceFamily::degenerate:
      return "degenerate";
    case SliceFamily::count_:
      break;
  }
  return "unknown";
}

SliceCampaignReport slice_campaign(const SliceCampaignOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SliceCampaignReport out;
  for (std::size_t fi = 0; fi < kSliceFamilyCount; ++fi) {
    const auto f = static_cast<SliceFamily>(fi);
    Rng rng(options.seed * 0x9E3779B97F4A7C15ull + fi);
    SliceReport& rep = out.families[fi];
    for (std::uint64_t i = 0; i < options.slices_per_family; ++i) {
      const SliceCase c = slice_case(f, rng, i);
      const std::string ctx = std::string(to_string(f)) + " case " + std::to_string(i) + " (seed " +
                              std::to_string(options.seed) + ")";
      const bool mk =
          options.minkowski && i % std::max<std::uint64_t>(options.minkowski_every, 1) == 0;
      rep.merge(check_slice(c.task, c.t, mk, ctx));
    }
    for (std::uint64_t i = 0; i < options.partitions_per_family; ++i) {
      const Task t = partition_case(f, rng, i);
      const std::string ctx = std::string(to_string(f)) + " partition " + std::to_string(i) +
                              " (seed " + std::to_string(options.seed) + ")";
      rep.merge(check_partition(t, ctx));
    }
    out.total.merge(rep);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string_view to_string(SliceCaseKind k) noexcept {
  return k == SliceCaseKind::slice       ? "slice"
         : k == SliceCaseKind::partition ? "partition"
                                         : "unknown";
}

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

SliceCampaignCase generate_slice_case(std::uint64_t seed, SliceCaseKind kind, std::uint64_t index) {
  SliceCampaignCase c;
  c.kind = kind;
  c.seed = seed;
  c.index = index;
  c.family = static_cast<SliceFamily>(index % kSliceFamilyCount);
  const std::uint64_t k = index / kSliceFamilyCount;
  // The engine of (seed, kind, index) alone: a shard regenerates its cases
  // without the others'.
  Rng rng(splitmix64(splitmix64(seed) ^ (2 * index + static_cast<std::uint64_t>(kind))));
  if (kind == SliceCaseKind::slice) {
    SliceCase sc = slice_case(c.family, rng, k);
    c.task = std::move(sc.task);
    c.t = sc.t;
    c.minkowski = k % kSliceMinkowskiEvery == 0;
  } else {
    c.task = partition_case(c.family, rng, k);
  }
  return c;
}

std::string slice_case_context(const SliceCampaignCase& c) {
  return std::string(to_string(c.kind)) + " case " + std::to_string(c.index) + " (" +
         std::string(to_string(c.family)) + ", seed " + std::to_string(c.seed) + ")";
}

SliceReport check_slice_case(const SliceCampaignCase& c) {
  const std::string ctx = slice_case_context(c);
  if (c.kind == SliceCaseKind::partition) return check_partition(c.task, ctx);
  return check_slice(c.task, c.t, c.minkowski, ctx);
}

std::string format_slice_report(const SliceCampaignReport& r) {
  std::ostringstream os;
  const auto row = [&](std::string_view name, const SliceCount& c) {
    os << "  " << name;
    for (std::size_t i = name.size(); i < 22; ++i) os << ' ';
    os << ' ' << c.checks << " checks, " << c.certified << " certified, " << c.uncertain
       << " uncertain, " << c.violations << " violations\n";
  };
  os << "slice and partition cross-check (float vs exact), " << r.seconds << " s\n";
  for (std::size_t q = 0; q < kSliceQuantityCount; ++q) {
    row(to_string(static_cast<SliceQuantity>(q)), r.total.counts[q]);
  }
  os << " by family:\n";
  for (std::size_t f = 0; f < kSliceFamilyCount; ++f) {
    row(to_string(static_cast<SliceFamily>(f)), r.families[f].total());
  }
  if (!r.total.violations.empty()) {
    os << " violations (" << r.total.violation_count << "):\n";
    for (const std::string& v : r.total.violations) os << "  " << v << '\n';
  }
  return os.str();
}

}  // namespace gur::compare
