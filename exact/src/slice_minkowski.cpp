// The second opinion on the exact C-slice: CGAL's Minkowski sums by several
// strategies, their union over the static objects, and an exact comparison
// of boundaries in canonical form (docs/cell-partition.md §4).
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_vertical_decomposition_2.h>
#include <CGAL/Small_side_angle_bisector_decomposition_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <sstream>
#include <tuple>

#include "gur/exact/slice_minkowski.hpp"
#include "slice_kernel.hpp"

namespace gur::exact {

namespace {

using namespace slice_detail;
using Polygon_2 = CGAL::Polygon_2<K>;
using Polygon_with_holes_2 = CGAL::Polygon_with_holes_2<K>;

// A supporting line a x + b y + c = 0, normalized so that the first non-zero
// of (a, b) is 1: a canonical key.
struct LineKey {
  FT a, b, c;
  bool operator<(const LineKey& o) const {
    if (a != o.a) return a < o.a;
    if (b != o.b) return b < o.b;
    return c < o.c;
  }
};

using Interval = std::pair<FT, FT>;

LineKey key_of(const Point_2& p, const Point_2& q) {
  FT a = p.y() - q.y();
  FT b = q.x() - p.x();
  FT c = p.x() * q.y() - q.x() * p.y();
  const FT n = a != 0 ? a : b;
  return {a / n, b / n, c / n};
}

// The parameter of a point along its line: x, or y on a vertical line (b = 0).
FT param(const LineKey& k, const Point_2& p) { return k.b != 0 ? p.x() : p.y(); }

Point_2 at(const LineKey& k, const FT& s) {
  if (k.b != 0) return Point_2(s, -(k.a * s + k.c) / k.b);
  return Point_2(-(k.b * s + k.c) / k.a, s);
}

using Canonical = std::map<LineKey, std::vector<Interval>>;

Canonical canonical(const std::vector<std::pair<Point_2, Point_2>>& segs) {
  Canonical m;
  for (const auto& [p, q] : segs) {
    if (p == q) continue;
    const LineKey k = key_of(p, q);
    FT s0 = param(k, p), s1 = param(k, q);
    if (s1 < s0) std::swap(s0, s1);
    m[k].push_back({s0, s1});
  }
  for (auto& [k, iv] : m) {
    std::sort(iv.begin(), iv.end(),
              [](const Interval& x, const Interval& y) { return x.first < y.first; });
    std::vector<Interval> merged;
    for (const Interval& i : iv) {
      if (!merged.empty() && i.first <= merged.back().second) {
        if (i.second > merged.back().second) merged.back().second = i.second;
      } else {
        merged.push_back(i);
      }
    }
    iv = std::move(merged);
  }
  return m;
}

std::vector<BoundarySegment> to_segments(const Canonical& m) {
  std::vector<BoundarySegment> out;
  for (const auto& [k, iv] : m) {
    for (const Interval& i : iv)
      out.push_back({from_point(at(k, i.first)), from_point(at(k, i.second))});
  }
  return out;
}

// x \ y for sorted disjoint closed interval lists; pieces of zero length are dropped.
std::vector<Interval> subtract(const std::vector<Interval>& x, const std::vector<Interval>& y) {
  std::vector<Interval> out;
  for (Interval cur : x) {
    bool alive = true;
    for (const Interval& h : y) {
      if (!alive) break;
      if (h.second <= cur.first || h.first >= cur.second) continue;
      if (h.first > cur.first) out.push_back({cur.first, h.first});
      if (h.second < cur.second) {
        cur.first = h.second;
      } else {
        alive = false;
      }
    }
    if (alive && cur.first < cur.second) out.push_back(cur);
  }
  return out;
}

Canonical difference(const Canonical& x, const Canonical& y) {
  Canonical out;
  for (const auto& [k, iv] : x) {
    const auto it = y.find(k);
    std::vector<Interval> d = it == y.end() ? iv : subtract(iv, it->second);
    if (!d.empty()) out[k] = std::move(d);
  }
  return out;
}

std::vector<std::pair<Point_2, Point_2>> edges_of(const std::vector<Polygon_with_holes_2>& ps) {
  std::vector<std::pair<Point_2, Point_2>> segs;
  const auto add = [&](const Polygon_2& p) {
    for (auto e = p.edges_begin(); e != p.edges_end(); ++e)
      segs.push_back({e->source(), e->target()});
  };
  for (const Polygon_with_holes_2& p : ps) {
    if (!p.is_unbounded()) add(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) add(*h);
  }
  return segs;
}

// The union over objects of the per-object sums.
std::vector<Polygon_with_holes_2> union_of(const std::vector<Polygon_with_holes_2>& sums) {
  if (sums.size() == 1) return sums;
  CGAL::Polygon_set_2<K> set;
  for (const Polygon_with_holes_2& s : sums) set.join(s);
  std::vector<Polygon_with_holes_2> out;
  set.polygons_with_holes(std::back_inserter(out));
  return out;
}

Polygon_with_holes_2 sum_by(MinkowskiStrategy s, const Polygon_2& b, const Polygon_2& ma) {
  switch (s) {
    case MinkowskiStrategy::reduced_convolution:
      return CGAL::minkowski_sum_by_reduced_convolution_2(b, ma);
    case MinkowskiStrategy::full_convolution:
      return CGAL::minkowski_sum_by_full_convolution_2(b, ma);
    case MinkowskiStrategy::vertical_decomposition:
      return CGAL::minkowski_sum_2(b, ma, CGAL::Polygon_vertical_decomposition_2<K>());
    case MinkowskiStrategy::small_side_angle_bisector:
      return CGAL::minkowski_sum_2(b, ma, CGAL::Small_side_angle_bisector_decomposition_2<K>());
    case MinkowskiStrategy::convex_hull: {
      std::vector<Point_2> sums;
      for (const Point_2& p : b.vertices()) {
        for (const Point_2& q : ma.vertices()) sums.push_back(p + (q - CGAL::ORIGIN));
      }
      std::vector<Point_2> hull;
      CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
      return Polygon_with_holes_2(Polygon_2(hull.begin(), hull.end()));
    }
  }
  throw std::logic_error("sum_by: unknown strategy");
}

// The result of one strategy, as text: "P <polygons> <holes>" then one
// "S x1 y1 x2 y2" per boundary edge, exact rationals. This is what a child
// process sends back to its parent.
std::string serialize(const std::vector<Polygon_with_holes_2>& u) {
  std::size_t holes = 0;
  for (const Polygon_with_holes_2& p : u) holes += p.number_of_holes();
  std::string out = "P " + std::to_string(u.size()) + " " + std::to_string(holes) + "\n";
  for (const auto& [p, q] : edges_of(u)) {
    out += "S " + from_ft(p.x()).str() + " " + from_ft(p.y()).str() + " " + from_ft(q.x()).str() +
           " " + from_ft(q.y()).str() + "\n";
  }
  return out;
}

struct Outcome {
  std::size_t polygons = 0;
  std::size_t holes = 0;
  std::vector<std::pair<Point_2, Point_2>> edges;
};

Outcome deserialize(const std::string& text) {
  Outcome o;
  std::istringstream in(text);
  std::string tag;
  while (in >> tag) {
    if (tag == "P") {
      in >> o.polygons >> o.holes;
    } else if (tag == "S") {
      std::string c[4];
      in >> c[0] >> c[1] >> c[2] >> c[3];
      o.edges.push_back({Point_2(to_ft(parse_rational(c[0])), to_ft(parse_rational(c[1]))),
                         Point_2(to_ft(parse_rational(c[2])), to_ft(parse_rational(c[3])))});
    } else {
      throw std::runtime_error("check_minkowski: garbled result from a child process");
    }
  }
  return o;
}

// Runs `work` (which returns the serialized result) in a forked child and
// collects its output; a crash, an exception or a timeout is reported in
// `failure`.
template <class Work>
std::string run_isolated(Work work, double timeout, std::string& failure) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // The child dies of its own crash: a handler inherited from the caller
    // (a test framework's, say) must not run the caller's code in the child.
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) signal(sig, SIG_DFL);
    close(fd[0]);
    std::string msg;
    int code = 0;
    try {
      msg = "O" + work();
    } catch (const std::exception& e) {
      msg = std::string("E") + e.what();
      code = 1;
    } catch (...) {
      msg = "Eunknown exception";
      code = 1;
    }
    std::size_t off = 0;
    while (off < msg.size()) {
      const ssize_t n = write(fd[1], msg.data() + off, msg.size() - off);
      if (n <= 0) break;
      off += static_cast<std::size_t>(n);
    }
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  std::string buf;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fd[0], POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    char chunk[65536];
    const ssize_t n = read(fd[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child is done
    buf.append(chunk, static_cast<std::size_t>(n));
  }
  close(fd[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    failure = "timeout";
  } else if (WIFSIGNALED(status)) {
    failure =
        "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  } else if (!buf.empty() && buf.front() == 'E') {
    failure = buf.substr(1);
  } else if (buf.empty() || buf.front() != 'O') {
    failure = "no result (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  } else {
    return buf.substr(1);
  }
  return {};
}

}  // namespace

std::string_view to_string(MinkowskiStrategy s) noexcept {
  switch (s) {
    case MinkowskiStrategy::reduced_convolution:
      return "reduced_convolution";
    case MinkowskiStrategy::full_convolution:
      return "full_convolution";
    case MinkowskiStrategy::vertical_decomposition:
      return "vertical_decomposition";
    case MinkowskiStrategy::small_side_angle_bisector:
      return "small_side_angle_bisector";
    case MinkowskiStrategy::convex_hull:
      return "convex_hull";
  }
  return "unknown";
}

bool MinkowskiCheck::all_agree() const noexcept {
  return std::all_of(strategies.begin(), strategies.end(), [](const StrategyResult& r) {
    return !r.applicable || (r.agrees && !r.failed);
  });
}

std::string MinkowskiCheck::summary() const {
  std::string s;
  const auto plural = [](std::size_t n, const char* w) {
    return std::to_string(n) + " " + w + (n == 1 ? "" : "s");
  };
  for (const StrategyResult& r : strategies) {
    s += std::string(to_string(r.strategy)) + ": ";
    if (!r.applicable) {
      s += "not applicable\n";
      continue;
    }
    if (r.failed) {
      s += "FAILED (" + r.failure + ")\n";
      continue;
    }
    if (r.agrees) {
      s += "agrees (" + plural(r.polygons, "polygon") + ", " + plural(r.holes, "hole") + ")\n";
    } else {
      s += "DISAGREES, " + std::to_string(r.missing.size()) + " missing, " +
           std::to_string(r.extra.size()) + " extra segments (" + plural(r.polygons, "polygon") +
           ", " + plural(r.holes, "hole") + "; slice: " + plural(slice_holes, "hole") + ")\n";
    }
  }
  return s;
}

std::vector<BoundarySegment> canonical_boundary(const std::vector<BoundarySegment>& segments) {
  std::vector<std::pair<Point_2, Point_2>> segs;
  for (const BoundarySegment& s : segments) segs.push_back({to_point(s.a), to_point(s.b)});
  return to_segments(canonical(segs));
}

struct MinkowskiSum::Impl {
  std::vector<Polygon_2> b;
  Polygon_2 minus_a;
};

MinkowskiSum::MinkowskiSum(const fast::Task& task, const HalfAngle& t)
    : impl_(std::make_unique<Impl>()) {
  const ExactTask et = exact_task(task);
  const ExactRotation r = rotation(t);
  std::vector<Point_2> neg;
  for (const Point_2& v : et.a.v) neg.push_back(CGAL::ORIGIN - r.apply(v - CGAL::ORIGIN));
  impl_->minus_a = Polygon_2(neg.begin(), neg.end());
  for (const ExactPolygon& b : et.b) impl_->b.emplace_back(b.v.begin(), b.v.end());
}
MinkowskiSum::~MinkowskiSum() = default;
MinkowskiSum::MinkowskiSum(MinkowskiSum&&) noexcept = default;
MinkowskiSum& MinkowskiSum::operator=(MinkowskiSum&&) noexcept = default;

std::size_t MinkowskiSum::run(MinkowskiStrategy s) const {
  std::vector<Polygon_with_holes_2> sums;
  for (const Polygon_2& b : impl_->b) sums.push_back(sum_by(s, b, impl_->minus_a));
  return edges_of(union_of(sums)).size();
}

MinkowskiCheck check_minkowski(const fast::Task& task, const HalfAngle& t,
                               const MinkowskiOptions& options) {
  return check_minkowski(task, compute_slice(task, t), options);
}

MinkowskiCheck check_minkowski(const fast::Task& task, const Slice& slice,
                               const MinkowskiOptions& options) {
  const ExactTask et = exact_task(task);
  const ExactRotation r = rotation(slice.t);

  MinkowskiCheck out;
  out.t = slice.t;
  std::vector<std::pair<Point_2, Point_2>> mine;
  for (const ContactPiece& p : slice.pieces) {
    if (p.kind != PieceKind::boundary) continue;
    mine.push_back({to_point(slice.vertices[p.source].p), to_point(slice.vertices[p.target].p)});
  }
  const Canonical reference = canonical(mine);
  out.slice_boundary = to_segments(reference);
  out.slice_holes = slice.free_components > 0 ? slice.free_components - 1 : 0;

  // −R(φ)A: the point reflection of the rotated A, still counter-clockwise.
  std::vector<Point_2> neg;
  for (const Point_2& v : et.a.v) neg.push_back(CGAL::ORIGIN - r.apply(v - CGAL::ORIGIN));
  const Polygon_2 minus_a(neg.begin(), neg.end());
  const bool all_convex =
      std::all_of(et.a.convex.begin(), et.a.convex.end(), [](bool c) { return c; }) &&
      std::all_of(et.b.begin(), et.b.end(), [](const ExactPolygon& p) {
        return std::all_of(p.convex.begin(), p.convex.end(), [](bool c) { return c; });
      });

  for (MinkowskiStrategy s :
       {MinkowskiStrategy::reduced_convolution, MinkowskiStrategy::full_convolution,
        MinkowskiStrategy::vertical_decomposition, MinkowskiStrategy::small_side_angle_bisector,
        MinkowskiStrategy::convex_hull}) {
    StrategyResult res;
    res.strategy = s;
    if (s == MinkowskiStrategy::convex_hull && !all_convex) {
      res.applicable = false;
      out.strategies.push_back(res);
      continue;
    }
    const auto work = [&] {
      std::vector<Polygon_with_holes_2> sums;
      for (const ExactPolygon& b : et.b) {
        sums.push_back(sum_by(s, Polygon_2(b.v.begin(), b.v.end()), minus_a));
      }
      return serialize(union_of(sums));
    };
    const auto t0 = std::chrono::steady_clock::now();
    std::string text;
    if (options.isolate) {
      text = run_isolated(work, options.timeout_seconds, res.failure);
    } else {
      text = work();
    }
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!res.failure.empty()) {
      res.failed = true;
      out.strategies.push_back(std::move(res));
      continue;
    }
    const Outcome o = deserialize(text);
    res.polygons = o.polygons;
    res.holes = o.holes;
    const Canonical theirs = canonical(o.edges);
    res.missing = to_segments(difference(reference, theirs));
    res.extra = to_segments(difference(theirs, reference));
    res.agrees = res.missing.empty() && res.extra.empty();
    out.strategies.push_back(std::move(res));
  }
  return out;
}

}  // namespace gur::exact
