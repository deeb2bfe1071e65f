// gur's ContactEstimator against Orocos BFL's EKF, iterated EKF and
// bootstrap particle filter on the same contact streams (docs/peers.md):
// errors, containment and widths after 1, 2, 5, 10 and 50 observations.
//
//   peers_report [--streams N] [--seed S] [--write docs/peers.md] [--check]
//
// N streams (half on the default task, half on random tasks), each run with
// exact readings and with readings within δ. --write replaces the text
// between the markers `<!-- peers-report:begin -->` and
// `<!-- peers-report:end -->` of the file with the tables; without it they go
// to stdout. --check exits 1 unless gur's regions contained the actual β
// and vertex every time, no reading was rejected by gur, and the Kalman
// filters' median C-face error after 50 exact readings is below that after
// 1, the actual state satisfies the closure equation (|h| ≤ 10⁻⁹ ε) and its
// gradient matches central differences, and BFL's EKF agrees with the same
// update written out (PlainEkf) to 10⁻⁶ of a bound.
// Deterministic for a given seed apart from the particle filter, whose
// process noise and resampling draw from BFL's one static generator: it
// cannot be seeded from outside and is shared by every particle filter of
// the process, so the same arguments give the same tables, but a stream's
// particle filter depends on every draw made before it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/estimator.hpp"
#include "leuven.hpp"
#include "streams.hpp"

namespace {

using namespace gur;
using namespace gur::peers;
using fast::Vec2;

constexpr std::array<std::size_t, 5> kCheckpoints{1, 2, 5, 10, 50};
// gur, then BFL's filters; the last two only on exact readings.
constexpr int kEstimators = 6;
const char* const kNames[kEstimators] = {"gur",    "BFL EKF",       "BFL IEKF",
                                         "BFL PF", "BFL EKF, hard", "BFL IEKF, hard"};

// One estimator's state at a checkpoint, against the actual geometry (β in
// units of β_max, lengths in units of ε = max(ε_v, ε_e)).
struct Sample {
  double beta_err = 0, vertex_err = 0, face_err = 0;
  bool beta_in = false, vertex_in = false;
  double beta_width = 0, normal_width = 0, along_width = 0;
};

struct Cell {
  std::vector<Sample> v;
};

// Key: mode (0 exact, 1 within δ) × family × estimator × checkpoint.
using Table = std::map<std::array<int, 4>, Cell>;

struct Counters {
  long gur_uncertain = 0, gur_rejected = 0, gur_missing = 0;
  long beta_out = 0, vertex_out = 0;
  long failed = 0, nonfinite = 0;
  long streams = 0, readings = 0;
  /// The model against actual.hpp: the largest |h(x*; c_a)|/ε of the actual
  /// state at an exact reading, and the largest relative difference of ∂h/∂x
  /// from central differences.
  double closure_residual = 0.0, gradient_error = 0.0;
  /// The largest difference between BFL's EKF and PlainEkf (relative to the
  /// prior bounds) over the readings of every run.
  double plain_difference = 0.0;
};

// The Leuven model checked on a stream: the actual state satisfies h = 0 at
// the realized configurations, and the gradient matches central differences.
void check_model(const Stream& s, Counters& n) {
  const LeuvenModel& m = s.model;
  const double eps = std::max(m.eps_v, m.eps_e);
  const State x = truth(m, s.real.front());
  for (const Config& c : s.exact)
    n.closure_residual = std::max(n.closure_residual, std::fabs(closure(m, x, c)) / eps);
  State g{};
  closure(m, x, s.exact.back(), &g);
  const State step{eps * 1e-4, eps * 1e-4, m.beta_max * 1e-4, eps * 1e-4};
  for (int i = 0; i < 4; ++i) {
    State hi = x, lo = x;
    hi[i] += step[i];
    lo[i] -= step[i];
    const double fd =
        (closure(m, hi, s.exact.back()) - closure(m, lo, s.exact.back())) / (2 * step[i]);
    n.gradient_error =
        std::max(n.gradient_error, std::fabs(fd - g[i]) / std::max(1.0, std::fabs(g[i])));
  }
}

// Distance of the actual C-face's segment at φ from an estimated C-face
// line (max over the actual edge's endpoints: the distance of two lines
// over a segment is largest at an end).
double face_error(const Stream& s, const fast::CFace& f, double phi) {
  double worst = 0.0;
  for (const double t : {0.0, 1.0}) {
    const RealizedContact r = fast::realize_contact(s.task, s.actual, s.contact, phi, t);
    const double d = fast::dot(f.normal, Vec2{r.c.x, r.c.y}) - f.d.value;
    worst = std::max(worst, std::fabs(d));
  }
  return worst;
}

// Andrew's monotone chain; the hull counter-clockwise.
std::vector<Vec2> hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && fast::cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && fast::cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

bool in_hull(const std::vector<Vec2>& h, Vec2 q) {
  if (h.size() < 3) return false;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (fast::cross(h[(i + 1) % h.size()] - h[i], q - h[i]) < 0) return false;
  return true;
}

// The edge normal in the vertex's own frame at c (the direction along which
// a reading constrains the vertex), from ∂h/∂dv.
Vec2 normal_dir(const LeuvenModel& m, const State& x, const Config& c) {
  State g{};
  closure(m, x, c, &g);
  const Vec2 u{g[0], g[1]};
  return (1.0 / fast::norm(u)) * u;
}

Sample filter_sample(const Stream& s, const PeerFilter& f, const State& truth_x, const Config& c_o,
                     double phi) {
  const LeuvenModel& m = s.model;
  const double eps = std::max(m.eps_v, m.eps_e);
  Sample out;
  const State x = f.mean();
  out.beta_err = std::fabs(x[2] - truth_x[2]) / m.beta_max;
  const Vec2 dv{x[0] - truth_x[0], x[1] - truth_x[1]};
  out.vertex_err = fast::norm(dv) / eps;
  out.face_err = face_error(s, fast::cface(geometry_of(m, x), phi), phi) / eps;
  const Vec2 u = normal_dir(m, x, c_o);
  const Vec2 w = fast::perp_ccw(u);
  if (f.kind() != PeerKind::pf) {
    const Cov P = f.covariance();
    const double sb = std::sqrt(P[2][2]);
    out.beta_in = std::fabs(x[2] - truth_x[2]) <= 3.0 * sb;
    out.beta_width = 6.0 * sb / m.beta_max;
    const double det = P[0][0] * P[1][1] - P[0][1] * P[1][0];
    const double maha =
        (P[1][1] * dv.x * dv.x - 2.0 * P[0][1] * dv.x * dv.y + P[0][0] * dv.y * dv.y) / det;
    out.vertex_in = det > 0 && maha <= 9.0;
    auto extent = [&](Vec2 d) {
      return 6.0 * std::sqrt(std::max(
                       0.0, d.x * d.x * P[0][0] + 2 * d.x * d.y * P[0][1] + d.y * d.y * P[1][1]));
    };
    out.normal_width = extent(u) / eps;
    out.along_width = extent(w) / eps;
  } else {
    const std::vector<State> ps = f.particles();
    double blo = INFINITY, bhi = -INFINITY, nlo = INFINITY, nhi = -INFINITY, alo = INFINITY,
           ahi = -INFINITY;
    std::vector<Vec2> pts;
    pts.reserve(ps.size());
    for (const State& p : ps) {
      blo = std::min(blo, p[2]);
      bhi = std::max(bhi, p[2]);
      const Vec2 q{p[0], p[1]};
      pts.push_back(q);
      nlo = std::min(nlo, fast::dot(u, q));
      nhi = std::max(nhi, fast::dot(u, q));
      alo = std::min(alo, fast::dot(w, q));
      ahi = std::max(ahi, fast::dot(w, q));
    }
    out.beta_in = blo <= truth_x[2] && truth_x[2] <= bhi;
    out.beta_width = ps.empty() ? 0.0 : (bhi - blo) / m.beta_max;
    out.vertex_in = in_hull(hull(pts), Vec2{truth_x[0], truth_x[1]});
    out.normal_width = ps.empty() ? 0.0 : (nhi - nlo) / eps;
    out.along_width = ps.empty() ? 0.0 : (ahi - alo) / eps;
  }
  return out;
}

// gur at a checkpoint; r: the actual contact of its latest accepted reading.
Sample gur_sample(const Stream& s, const fast::ContactEstimator& e, const RealizedContact& r,
                  double phi, Counters& n) {
  const LeuvenModel& m = s.model;
  const double eps = std::max(m.eps_v, m.eps_e);
  Sample out;
  out.beta_err = std::fabs(e.beta_e().value - r.beta) / m.beta_max;
  const Vec2 own = m.type == fast::ContactType::B ? e.state().vertex_T.p : e.vertex_estimate().p;
  out.vertex_err = fast::norm(own - r.vertex_own) / eps;
  out.face_err = face_error(s, e.cface_at(phi), phi) / eps;
  out.beta_in = e.beta_range().outer.contains(r.beta);
  // The region widened by the rounding of the realized contact (as in
  // tests/float/test_sensing.cpp).
  fast::VertexRegion widened = e.region();
  const Vec2 vw = r.vertex_W;
  const double slack =
      4.0 * fast::kUnitRoundoff * (std::fabs(vw.x) + std::fabs(vw.y)) + std::fabs(r.residual);
  widened.eps_v += slack;
  widened.eps_e += slack;
  out.vertex_in = fast::contains(widened, vw) != fast::Membership::outside;
  n.beta_out += !out.beta_in;
  n.vertex_out += !out.vertex_in;
  out.beta_width = e.beta_range().width().value / m.beta_max;
  out.normal_width = e.vertex().normal_width.value / eps;
  // Along the edge: the chord of V_v inside the band |n·p − d| ≤ ε_e (an
  // upper bound on the region's extent along the edge).
  const fast::VertexRegion& g = e.region();
  const double gap = std::max(0.0, std::fabs(e.vertex().offset.value) - g.eps_e);
  out.along_width = 2.0 * std::sqrt(std::max(0.0, g.eps_v * g.eps_v - gap * gap)) / eps;
  return out;
}

void run_stream(const Stream& s, int mode, std::uint64_t seed, Table& table, Counters& n) {
  const bool sensed = mode == 1;
  const std::vector<Config>& obs = sensed ? s.sensed : s.exact;
  const fast::EstimatorOptions eo{sensed ? s.delta : SensingTolerance{}};
  fast::EstimatorCreated made = fast::ContactEstimator::create(s.task, s.contact, eo);
  if (!made) return;
  fast::ContactEstimator& gur_e = *made.estimator;
  const PeerOptions po = peer_options(s, sensed);
  std::vector<PeerFilter> peers;
  peers.emplace_back(PeerKind::ekf, s.model, po, seed);
  peers.emplace_back(PeerKind::iekf, s.model, po, seed);
  peers.emplace_back(PeerKind::pf, s.model, po, seed);
  if (!sensed) {
    const PeerOptions hard = peer_options(s, sensed, true);
    peers.emplace_back(PeerKind::ekf, s.model, hard, seed);
    peers.emplace_back(PeerKind::iekf, s.model, hard, seed);
  }
  std::vector<bool> alive(peers.size(), true);
  PlainEkf plain(s.model, po);
  const State bound{s.model.eps_v, s.model.eps_v, s.model.beta_max, s.model.eps_e};
  const State truth_x = truth(s.model, s.real.front());
  const int fam = static_cast<int>(s.family);
  std::size_t last_ok = obs.size();
  ++n.streams;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    ++n.readings;
    const fast::EstimatorStatus st = gur_e.observe(obs[i]);
    if (st == fast::EstimatorStatus::ok)
      last_ok = i;
    else if (st == fast::EstimatorStatus::uncertain)
      ++n.gur_uncertain;
    else
      ++n.gur_rejected;
    for (std::size_t k = 0; k < peers.size(); ++k) {
      if (!alive[k]) continue;
      if (!peers[k].update(obs[i])) {
        alive[k] = false;
        ++n.failed;
      }
    }
    plain.update(obs[i]);
    if (alive[0]) {
      const State x = peers[0].mean();
      for (int c = 0; c < 4; ++c)
        n.plain_difference = std::max(n.plain_difference, std::fabs(x[c] - plain.x[c]) / bound[c]);
    }
    const std::size_t count = i + 1;
    if (std::find(kCheckpoints.begin(), kCheckpoints.end(), count) == kCheckpoints.end()) continue;
    const int cp = static_cast<int>(std::find(kCheckpoints.begin(), kCheckpoints.end(), count) -
                                    kCheckpoints.begin());
    const double phi = obs[i].phi;
    if (last_ok < obs.size())
      table[{mode, fam, 0, cp}].v.push_back(gur_sample(s, gur_e, s.real[last_ok], phi, n));
    else
      ++n.gur_missing;
    for (std::size_t k = 0; k < peers.size(); ++k) {
      if (!alive[k]) continue;
      const State x = peers[k].mean();
      if (!std::isfinite(x[0] + x[1] + x[2] + x[3])) {
        ++n.nonfinite;
        alive[k] = false;
        continue;
      }
      table[{mode, fam, static_cast<int>(k) + 1, cp}].v.push_back(
          filter_sample(s, peers[k], truth_x, obs[i], phi));
    }
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  return v[i];
}

std::string num(double x) {
  char b[32];
  if (!std::isfinite(x)) return "–";
  if (x != 0 && (std::fabs(x) < 1e-3 || std::fabs(x) >= 1e4))
    std::snprintf(b, sizeof b, "%.1e", x);
  else
    std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

std::string pct(long k, std::size_t n) {
  if (n == 0) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", 100.0 * static_cast<double>(k) / static_cast<double>(n));
  return b;
}

std::string tables(const Table& t, const Counters& n, std::size_t streams, std::uint64_t seed) {
  std::ostringstream o;
  o << "Generated by `peers_report --streams " << streams << " --seed " << seed
    << " --write docs/peers.md`: " << n.streams << " runs (" << streams
    << " streams × exact and within-δ readings), " << n.readings << " readings.\n\n";
  o << "gur: " << n.gur_uncertain << " readings `uncertain`, " << n.gur_rejected << " rejected, "
    << n.gur_missing << " checkpoints without an accepted reading, " << n.beta_out
    << " checkpoints with the actual β outside R_β, " << n.vertex_out
    << " with the actual vertex outside V_v ∩ E(0). BFL: " << n.failed
    << " filter runs stopped by a failed update (all particle weights zero), " << n.nonfinite
    << " by a non-finite estimate. The model: |h(x*; c_a)| ≤ " << num(n.closure_residual)
    << "·ε at every exact reading; BFL's EKF and the same update written out (`PlainEkf`) agree to "
    << num(n.plain_difference) << " of a bound.\n\n";
  const char* modes[2] = {"exact readings", "readings within δ"};
  for (int mode = 0; mode < 2; ++mode)
    for (int fam = 0; fam < 2; ++fam) {
      o << "#### " << (fam == 0 ? "Default task" : "Random tasks") << ", " << modes[mode] << "\n\n";
      o << "| estimator | k | β err (med / p95) | vertex err (med / p95) | C-face err (med / p95) "
           "| β in | vertex in | β width | vertex width ⊥ / ∥ |\n";
      o << "|---|---:|---|---|---|---:|---:|---:|---|\n";
      for (int est = 0; est < kEstimators; ++est)
        for (int cp = 0; cp < static_cast<int>(kCheckpoints.size()); ++cp) {
          const auto it = t.find({mode, fam, est, cp});
          if (it == t.end()) continue;
          const std::vector<Sample>& v = it->second.v;
          std::vector<double> be, ve, fe, bw, nw, aw;
          long bi = 0, vi = 0;
          for (const Sample& s : v) {
            be.push_back(s.beta_err);
            ve.push_back(s.vertex_err);
            fe.push_back(s.face_err);
            bw.push_back(s.beta_width);
            nw.push_back(s.normal_width);
            aw.push_back(s.along_width);
            bi += s.beta_in;
            vi += s.vertex_in;
          }
          o << "| " << kNames[est] << " | " << kCheckpoints[cp] << " | " << num(quantile(be, 0.5))
            << " / " << num(quantile(be, 0.95)) << " | " << num(quantile(ve, 0.5)) << " / "
            << num(quantile(ve, 0.95)) << " | " << num(quantile(fe, 0.5)) << " / "
            << num(quantile(fe, 0.95)) << " | " << pct(bi, v.size()) << " % | " << pct(vi, v.size())
            << " % | " << num(quantile(bw, 0.5)) << " | " << num(quantile(nw, 0.5)) << " / "
            << num(quantile(aw, 0.5)) << " |\n";
        }
      o << "\n";
    }
  return o.str();
}

bool write_between_markers(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  const std::string b = "<!-- peers-report:begin -->\n", e = "<!-- peers-report:end -->";
  const std::size_t i = doc.find(b), j = doc.find(e);
  if (i == std::string::npos || j == std::string::npos || j < i) return false;
  doc = doc.substr(0, i + b.size()) + text + doc.substr(j);
  std::ofstream out(path);
  out << doc;
  return static_cast<bool>(out);
}

// The median C-face error of estimator est after checkpoint cp, exact
// readings, both families.
double median_face(const Table& t, int est, int cp) {
  std::vector<double> v;
  for (int fam = 0; fam < 2; ++fam) {
    const auto it = t.find({0, fam, est, cp});
    if (it == t.end()) continue;
    for (const Sample& s : it->second.v) v.push_back(s.face_err);
  }
  return quantile(v, 0.5);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t streams = 1000;
  std::uint64_t seed = 20261222;
  std::string write;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--streams" && i + 1 < argc)
      streams = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--write" && i + 1 < argc)
      write = argv[++i];
    else if (a == "--check")
      check = true;
    else {
      std::fprintf(stderr,
                   "usage: peers_report [--streams N] [--seed S] [--write FILE] [--check]\n");
      return 2;
    }
  }
  Table table;
  Counters n;
  for (std::size_t k = 0; k < streams; ++k) {
    const Family fam = k % 2 == 0 ? Family::default_task : Family::random_task;
    const Stream s = make_stream(fam, seed, k / 2);
    if (s.real.empty()) continue;
    check_model(s, n);
    for (int mode = 0; mode < 2; ++mode) run_stream(s, mode, seed + k, table, n);
  }
  const std::string text = tables(table, n, streams, seed);
  if (!write.empty()) {
    if (!write_between_markers(write, text)) {
      std::fprintf(stderr, "peers_report: cannot write between the markers of %s\n", write.c_str());
      return 2;
    }
  } else {
    std::fputs(text.c_str(), stdout);
  }
  if (check) {
    bool ok = true;
    if (n.beta_out != 0 || n.vertex_out != 0 || n.gur_rejected != 0) {
      std::fprintf(stderr,
                   "check: gur's regions missed the actual geometry or a reading was rejected\n");
      ok = false;
    }
    for (int est : {1, 2}) {
      const double first = median_face(table, est, 0), last = median_face(table, est, 4);
      if (!(last < first)) {
        std::fprintf(stderr, "check: %s's median C-face error did not decrease (%g -> %g)\n",
                     kNames[est], first, last);
        ok = false;
      }
    }
    if (!(n.plain_difference <= 1e-6)) {
      std::fprintf(stderr, "check: BFL's EKF and PlainEkf differ by %g of a bound\n",
                   n.plain_difference);
      ok = false;
    }
    if (!(n.closure_residual <= 1e-9 && n.gradient_error <= 1e-6)) {
      std::fprintf(
          stderr,
          "check: the Leuven model disagrees with actual.hpp (|h(x*)|/eps %g, gradient %g)\n",
          n.closure_residual, n.gradient_error);
      ok = false;
    }
    if (!ok) return 1;
    std::printf("check: ok (%ld runs)\n", n.streams);
  }
  return 0;
}
