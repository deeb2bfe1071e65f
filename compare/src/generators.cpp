// The generators of a certification campaign (generators.hpp).
#include "gur/compare/generators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "gur/fast/actual.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/validate.hpp"

namespace gur::compare {

namespace fa = gur::fast;
using fa::Vec2;

namespace {

constexpr double kPi = std::numbers::pi;

constexpr const char* kGeneratorNames[] = {"random",         "physical",       "near_parallel",
                                           "near_threshold", "beta_threshold", "axis_aligned",
                                           "perturbed",      "scaled"};
static_assert(std::size(kGeneratorNames) == kGeneratorCount);

// The schedule over index mod 20.
constexpr Generator kSchedule[20] = {
    Generator::random,         Generator::physical, Generator::random,
    Generator::near_threshold, Generator::physical, Generator::axis_aligned,
    Generator::random,         Generator::physical, Generator::near_parallel,
    Generator::random,         Generator::physical, Generator::beta_threshold,
    Generator::random,         Generator::physical, Generator::near_threshold,
    Generator::random,         Generator::physical, Generator::axis_aligned,
    Generator::perturbed,      Generator::scaled,
};

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Doubles from the raw 64-bit output (the same on every platform).
double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }
double uniform(std::mt19937_64& g, double a, double b) { return a + (b - a) * u01(g); }
int integer(std::mt19937_64& g, int lo, int hi) {  // [lo, hi]
  return lo + static_cast<int>(g() % static_cast<std::uint64_t>(hi - lo + 1));
}
bool chance(std::mt19937_64& g, double p) { return u01(g) < p; }
double sign(std::mt19937_64& g) { return chance(g, 0.5) ? 1.0 : -1.0; }
// 2^x, x uniform in [lo, hi].
double log_uniform(std::mt19937_64& g, double lo, double hi) {
  return std::exp2(uniform(g, lo, hi));
}

Vec2 rotate(double phi, Vec2 p) { return fa::Rotation::of(phi).apply(p); }

// --- Tasks -----------------------------------------------------------------

std::vector<Vec2> star(std::mt19937_64& g, Vec2 centre, double radius, int min_n, int max_n) {
  const int n = integer(g, min_n, max_n);
  const double turn = u01(g);
  std::vector<Vec2> v;
  for (int i = 0; i < n; ++i) {
    // Angle gaps in 2π/n·[0.55, 1.45]: sorted, each below π.
    const double theta = 2.0 * kPi * (i + turn + 0.45 * u01(g)) / n;
    const double r = radius * (0.3 + 0.7 * u01(g));
    v.push_back({centre.x + r * std::cos(theta), centre.y + r * std::sin(theta)});
  }
  return v;
}

// Radii for a polygon: 2ε below every edge, scalar or per vertex, ε_t ≤ ε.
// With `allow_zero`, a polygon has zero radii with probability 1/25.
void radii(std::mt19937_64& g, fa::Polygon& p, double min_fraction, bool allow_zero) {
  const std::size_t n = p.size();
  double min_len = fa::kInfinity;
  for (std::size_t j = 0; j < n; ++j) {
    min_len = std::min(min_len, fa::norm(p.vertices[(j + 1) % n] - p.vertices[j]));
  }
  const double cap = 0.45 * min_len;
  auto eps_draw = [&] { return cap * log_uniform(g, std::log2(min_fraction), 0.0); };
  auto t_fraction = [&] {
    const double r = u01(g);
    return r < 0.1 ? 0.0 : (r < 0.2 ? 1.0 : u01(g));
  };
  const bool zero = allow_zero && chance(g, 0.04);
  p.eps.assign(n, 0.0);
  p.eps_t.assign(n, 0.0);
  if (zero) return;
  if (chance(g, 0.5)) {
    const double e = eps_draw();
    const double t = e * t_fraction();
    p.eps.assign(n, e);
    p.eps_t.assign(n, t);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      p.eps[i] = eps_draw();
      p.eps_t[i] = p.eps[i] * t_fraction();
    }
  }
}

fa::Polygon star_polygon(std::mt19937_64& g, Vec2 centre, double radius, double min_fraction,
                         bool allow_zero) {
  fa::Polygon p;
  p.vertices = star(g, centre, radius, 3, 8);
  radii(g, p, min_fraction, allow_zero);
  return p;
}

fa::Task random_task_with(std::mt19937_64& g, int e, double min_fraction, bool allow_zero = false) {
  for (int attempt = 0; attempt < 64; ++attempt) {
    fa::Task t;
    t.name = "certify-random";
    const double R = std::ldexp(1.0 + u01(g), e);
    t.moving = star_polygon(g, {0.3 * R * (u01(g) - 0.5), 0.3 * R * (u01(g) - 0.5)}, R,
                            min_fraction, allow_zero);
    const int statics = integer(g, 1, 2);
    for (int k = 0; k < statics; ++k) {
      const Vec2 c{3.0 * R * (k + 1), R * (u01(g) - 0.5)};
      t.statics.push_back(star_polygon(g, c, R * uniform(g, 0.5, 1.2), min_fraction, allow_zero));
    }
    if (!fa::has_errors(fa::validate(t))) return t;
  }
  return fa::default_task();
}

// --- Configurations ----------------------------------------------------------

fa::Polygon& edge_polygon(fa::Task& t, const fa::Contact& c) {
  return c.type == fa::ContactType::A ? t.moving : t.statics[c.object];
}

// A point of the edge's own frame: a + t(b − a) + s·n.
Vec2 edge_point(const fa::ContactFeatures& f, double t, double s) {
  return f.edge.a + t * (f.edge.b - f.edge.a) + s * f.edge.normal;
}

double nudge(double x, int ulps) {
  for (int i = 0; i < std::abs(ulps); ++i)
    x = std::nextafter(x, ulps > 0 ? fa::kInfinity : -fa::kInfinity);
  return x;
}

double random_phi(std::mt19937_64& g) {
  const double r = u01(g);
  if (r < 0.15) return 0.0;
  if (r < 0.2) return kPi / 2 * integer(g, -2, 2);
  if (r < 0.6) return uniform(g, -0.3, 0.3);
  return uniform(g, -kPi, kPi);
}

// A configuration near the contact: the vertex at the point t of the edge,
// moved by up to w·(ε_v + ε_e) in a random direction.
fa::Config near_contact(std::mt19937_64& g, const fa::ContactFeatures& f, double phi, double w) {
  const double t = uniform(g, -0.1, 1.1);
  const double theta = uniform(g, -kPi, kPi);
  const double r = w * u01(g) * (f.vertex.eps + f.edge.eps);
  const Vec2 p = edge_point(f, t, 0.0) + Vec2{r * std::cos(theta), r * std::sin(theta)};
  return configuration_for(f, phi, p);
}

fa::Contact random_contact(std::mt19937_64& g, const std::vector<fa::Contact>& all) {
  return all[g() % all.size()];
}

// Whether the C-faces of a and b are parallel at every φ: the same type and
// the same edge (type-A: one edge of A against two vertices of B; type-B: two
// vertices of A against one edge of B).
bool same_edge(const fa::Contact& a, const fa::Contact& b) {
  return a.type == b.type && a.edge == b.edge &&
         (a.type == fa::ContactType::A || a.object == b.object);
}

// The vertex-vertex contacts (vertex i of A at vertex j of B_k) that lie on
// a contact's C-face at every φ: the ends of its edge against its vertex.
struct VertexPair {
  std::uint32_t a, k, b;
  friend bool operator==(const VertexPair&, const VertexPair&) = default;
};
std::array<VertexPair, 2> vertex_pairs(const fa::Task& t, const fa::Contact& c) {
  if (c.type == fa::ContactType::B) {
    const auto n = static_cast<std::uint32_t>(t.statics[c.object].size());
    return {VertexPair{c.vertex, c.object, c.edge},
            VertexPair{c.vertex, c.object, (c.edge + 1) % n}};
  }
  const auto n = static_cast<std::uint32_t>(t.moving.size());
  return {VertexPair{c.edge, c.object, c.vertex}, VertexPair{(c.edge + 1) % n, c.object, c.vertex}};
}

// Whether three C-faces pass through one vertex-vertex contact at every φ:
// then the C-item of a between b and c has e₁ = e₂ for every φ.
bool concurrent(const fa::Task& t, const fa::Contact& a, const fa::Contact& b,
                const fa::Contact& c) {
  for (const VertexPair& p : vertex_pairs(t, a)) {
    const auto pb = vertex_pairs(t, b), pc = vertex_pairs(t, c);
    if ((pb[0] == p || pb[1] == p) && (pc[0] == p || pc[1] == p)) return true;
  }
  return false;
}

// A contact other than a and b; with `generic`, one whose C-face is not
// parallel to a's and b's at every φ, nor concurrent with both (a random case
// is in general position).
fa::Contact other_contact(std::mt19937_64& g, const fa::Task& t,
                          const std::vector<fa::Contact>& all, const fa::Contact& a,
                          const fa::Contact& b, bool generic = false) {
  for (int i = 0; i < 64; ++i) {
    const fa::Contact c = random_contact(g, all);
    if (c == a || c == b) continue;
    if (generic && (same_edge(c, a) || same_edge(c, b) || concurrent(t, a, b, c))) continue;
    return c;
  }
  for (const fa::Contact& c : all) {
    if (!(c == a) && !(c == b)) return c;
  }
  return all.front();
}

// The C-space extras: a C-edge partner (unless given), a C-item and a C-arc
// from the first observation to a configuration Δφ away.
CSpaceExtras cspace_extras(std::mt19937_64& g, const fa::Task& t, const fa::Contact& c,
                           const std::vector<fa::Config>& obs, bool generic,
                           std::optional<fa::Contact> second = std::nullopt) {
  const std::vector<fa::Contact> all = fa::enumerate_contacts(t);
  CSpaceExtras x;
  x.second = second ? *second : other_contact(g, t, all, c, c, generic);
  x.third = other_contact(g, t, all, c, x.second, generic);
  const fa::ContactFeatures f = fa::contact_features(t, c);
  x.n_i = obs.empty() ? near_contact(g, f, 0.0, 0.0) : obs.front();
  const double dphi = sign(g) * (chance(g, 0.2) ? log_uniform(g, -30, -8) : uniform(g, 0.01, 0.3));
  x.n_g = near_contact(g, f, x.n_i.phi + dphi, 0.5);
  if (x.n_g.phi == x.n_i.phi) x.n_g.phi = std::nextafter(x.n_i.phi, fa::kInfinity);
  x.arc_phis = {x.n_i.phi + 0.25 * (x.n_g.phi - x.n_i.phi),
                x.n_i.phi + 0.7 * (x.n_g.phi - x.n_i.phi)};
  return x;
}

int observation_count(std::mt19937_64& g, int max_n) {
  const double r = u01(g);
  const int n = r < 0.5 ? 1 : (r < 0.8 ? 2 : 3);
  return std::min(n, max_n);
}

// --- The generators ------------------------------------------------------------

Case gen_random(std::mt19937_64& g, int e_lo, int e_hi) {
  Case c;
  c.task = random_task_with(g, integer(g, e_lo, e_hi), 1e-4);
  const std::vector<fa::Contact> all = fa::enumerate_contacts(c.task);
  c.contact = random_contact(g, all);
  const fa::ContactFeatures f = fa::contact_features(c.task, c.contact);
  const int n = observation_count(g, 3);
  const double phi0 = random_phi(g);
  for (int k = 0; k < n; ++k) {
    // Later observations stay closer (they must share an actual β).
    const double phi = k == 0 ? phi0 : phi0 + uniform(g, -0.2, 0.2);
    c.observations.push_back(near_contact(g, f, phi, k == 0 ? 1.3 : 0.5));
  }
  c.cspace = cspace_extras(g, c.task, c.contact, c.observations, true);
  return c;
}

Case gen_physical(std::mt19937_64& g) {
  Case c;
  c.task = chance(g, 0.2) ? fa::default_task() : random_task_with(g, integer(g, -4, 8), 1e-3);
  const std::vector<fa::Contact> all = fa::enumerate_contacts(c.task);
  c.contact = random_contact(g, all);
  Physical ph;
  ph.actual = fa::draw_actual_task(c.task, g).task;
  const int n = integer(g, 1, 4);
  for (int k = 0; k < n; ++k) {
    const double phi = random_phi(g);
    const double r = u01(g);
    const double t = r < 0.05 ? 0.0 : (r < 0.1 ? 1.0 : u01(g));
    const fa::RealizedContact rc = fa::realize_contact(c.task, ph.actual, c.contact, phi, t);
    if (!rc.ok) continue;
    c.observations.push_back(rc.c);
    ph.realized.push_back(rc);
  }
  c.physical = std::move(ph);
  c.cspace = cspace_extras(g, c.task, c.contact, c.observations, true);
  return c;
}

Case gen_near_parallel(std::mt19937_64& g) {
  Case c;
  c.task = chance(g, 0.3) ? axis_aligned_task(g, integer(g, -2, 6))
                          : random_task_with(g, integer(g, -3, 6), 1e-4);
  const fa::Task& t = c.task;
  // A type-A contact (edge i of A) and a type-B one on edge j of B_k: their
  // C-face normals −R(φ)n_A and n_B are parallel at φ* = ψ_B − ψ_A − π.
  const std::uint32_t k = static_cast<std::uint32_t>(g() % t.statics.size());
  const std::uint32_t i = static_cast<std::uint32_t>(g() % t.moving.size());
  const std::uint32_t j = static_cast<std::uint32_t>(g() % t.statics[k].size());
  const fa::Contact ca{fa::ContactType::A, static_cast<std::uint32_t>(g() % t.statics[k].size()), i,
                       k};
  const fa::Contact cb{fa::ContactType::B, static_cast<std::uint32_t>(g() % t.moving.size()), j, k};
  const double psi_a = fa::edge_feature(t.moving, i).psi;
  const double psi_b = fa::edge_feature(t.statics[k], j).psi;
  double phi = std::remainder(psi_b - psi_a - kPi, 2.0 * kPi);
  if (chance(g, 0.5)) phi = std::remainder(phi + kPi, 2.0 * kPi);  // opposite normals
  if (!chance(g, 0.3)) phi += sign(g) * log_uniform(g, -55, -8);
  const bool a_first = chance(g, 0.5);
  c.contact = a_first ? ca : cb;
  const fa::Contact second = a_first ? cb : ca;
  const fa::ContactFeatures f = fa::contact_features(t, c.contact);
  const int n = observation_count(g, 2);
  for (int m = 0; m < n; ++m) c.observations.push_back(near_contact(g, f, phi, 0.8));
  c.cspace = cspace_extras(g, t, c.contact, c.observations, false, second);
  return c;
}

Case gen_near_threshold(std::mt19937_64& g) {
  Case c;
  const bool axis = chance(g, 0.3);
  c.task = axis ? axis_aligned_task(g, integer(g, -2, 6))
                : random_task_with(g, integer(g, -3, 6), 1e-3, true);
  const std::vector<fa::Contact> all = fa::enumerate_contacts(c.task);
  c.contact = random_contact(g, all);
  const fa::ContactFeatures f = fa::contact_features(c.task, c.contact);
  const double phi = axis ? 0.0 : random_phi(g);
  const double ev = f.vertex.eps, ee = f.edge.eps;
  const double t = uniform(g, 0.05, 0.95);
  const double theta = uniform(g, -kPi, kPi);
  Vec2 p;
  switch (integer(g, 0, 4)) {
    case 0:  // the emptiness of V_v ∩ E(0): D = ε_v + ε_e
      p = edge_point(f, t, sign(g) * (ev + ee));
      break;
    case 1:  // the case of the estimate: D = |ε_e − ε_v|
      p = edge_point(f, t, sign(g) * std::fabs(ee - ev));
      break;
    case 2: {  // a pair bound: |V − V_a| (or |V − V_b|) = ε_e + ε_v
      const Vec2 end = chance(g, 0.5) ? f.edge.a : f.edge.b;
      p = end + (ev + ee) * Vec2{std::cos(theta), std::sin(theta)};
      break;
    }
    case 3:  // on the edge's supporting line
      p = edge_point(f, uniform(g, -0.2, 1.2), 0.0);
      break;
    default: {  // at an end, or on the cap of the stadium beyond it
      const bool at_a = chance(g, 0.5);
      const Vec2 end = at_a ? f.edge.a : f.edge.b;
      const Vec2 out = (at_a ? -1.0 : 1.0) * f.edge.direction;
      const double r = chance(g, 0.5) ? 0.0 : (ev + ee);
      p = end + r * out;
      break;
    }
  }
  fa::Config co = configuration_for(f, phi, p);
  co.x = nudge(co.x, integer(g, -4, 4));
  co.y = nudge(co.y, integer(g, -4, 4));
  c.observations.push_back(co);
  if (chance(g, 0.3)) c.observations.push_back(near_contact(g, f, phi, 0.5));
  c.cspace = cspace_extras(g, c.task, c.contact, c.observations, false);
  return c;
}

Case gen_beta_threshold(std::mt19937_64& g) {
  Case c;
  c.task = random_task_with(g, integer(g, -3, 6), 1e-3);
  const std::vector<fa::Contact> all = fa::enumerate_contacts(c.task);
  c.contact = random_contact(g, all);
  fa::Polygon& poly = edge_polygon(c.task, c.contact);
  const std::size_t n = poly.size();
  const std::size_t j = c.contact.edge, j1 = (j + 1) % n;
  const double l0 = fa::norm(poly.vertices[j1] - poly.vertices[j]);
  const double te = l0 * uniform(g, 0.01, 0.49);
  double ee = chance(g, 0.6) ? std::sqrt(te * (l0 - te))  // g = 0: tangent | length
                             : l0 - te;                   // l₀ = ε_e + ε_te: unbounded
  ee = nudge(ee, integer(g, -8, 8));
  ee = std::max(ee, te);
  for (const std::size_t v : {j, j1}) {
    poly.eps[v] = ee;
    poly.eps_t[v] = te;
  }
  // The other vertices keep ε_t ≤ ε (already so); the task stays valid
  // (short edges are warnings).
  if (fa::has_errors(fa::validate(c.task))) return gen_random(g, -3, 6);
  const fa::ContactFeatures f = fa::contact_features(c.task, c.contact);
  const int m = observation_count(g, 2);
  const double phi = random_phi(g);
  for (int k = 0; k < m; ++k) c.observations.push_back(near_contact(g, f, phi, 0.8));
  c.cspace = cspace_extras(g, c.task, c.contact, c.observations, false);
  return c;
}

// Exact contacts at φ = 0 on an axis-aligned task: dyadic points of the
// edge, dyadic offsets along its (exact) normal.
fa::Config axis_observation(std::mt19937_64& g, const fa::ContactFeatures& f, double phi) {
  const double t = integer(g, -2, 18) / 16.0;
  const double unit = (f.vertex.eps + f.edge.eps) / 4.0;
  const double s = integer(g, -6, 6) * unit;
  const Vec2 q = f.edge.a + t * (f.edge.b - f.edge.a);
  return configuration_for(f, phi, q + s * f.edge.normal);
}

Case gen_axis_aligned(std::mt19937_64& g) {
  Case c;
  c.task = axis_aligned_task(g, integer(g, -4, 8));
  const std::vector<fa::Contact> all = fa::enumerate_contacts(c.task);
  c.contact = random_contact(g, all);
  const fa::ContactFeatures f = fa::contact_features(c.task, c.contact);
  const int n = observation_count(g, 3);
  for (int k = 0; k < n; ++k) c.observations.push_back(axis_observation(g, f, 0.0));
  c.cspace = cspace_extras(g, c.task, c.contact, c.observations, false);
  return c;
}

Case gen_perturbed(std::mt19937_64& g) {
  Case c;
  const int e = integer(g, -3, 6);
  for (int attempt = 0; attempt < 16; ++attempt) {
    c.task = axis_aligned_task(g, e);
    const double scale = std::ldexp(1.0, e);
    auto perturb = [&](fa::Polygon& p) {
      for (Vec2& v : p.vertices) {
        if (chance(g, 0.5)) v.x += sign(g) * scale * log_uniform(g, -50, -8);
        if (chance(g, 0.5)) v.y += sign(g) * scale * log_uniform(g, -50, -8);
      }
    };
    perturb(c.task.moving);
    for (fa::Polygon& b : c.task.statics) perturb(b);
    if (!fa::has_errors(fa::validate(c.task))) break;
    c.task = axis_aligned_task(g, e);
  }
  const std::vector<fa::Contact> all = fa::enumerate_contacts(c.task);
  c.contact = random_contact(g, all);
  const fa::ContactFeatures f = fa::contact_features(c.task, c.contact);
  const int n = observation_count(g, 3);
  for (int k = 0; k < n; ++k) {
    const double phi = chance(g, 0.3) ? 0.0 : sign(g) * log_uniform(g, -60, -4);
    c.observations.push_back(chance(g, 0.5) ? axis_observation(g, f, phi)
                                            : near_contact(g, f, phi, 0.8));
  }
  c.cspace = cspace_extras(g, c.task, c.contact, c.observations, false);
  return c;
}

Case gen_scaled(std::mt19937_64& g) {
  const int e = chance(g, 0.9) ? integer(g, -120, 120)
                               : (chance(g, 0.5) ? integer(g, -370, -300) : integer(g, 400, 470));
  return gen_random(g, e, e);
}

}  // namespace

std::string_view to_string(Generator g) noexcept {
  const auto i = static_cast<std::size_t>(g);
  return i < kGeneratorCount ? kGeneratorNames[i] : "unknown";
}

std::optional<Generator> generator_from_name(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kGeneratorCount; ++i) {
    if (name == kGeneratorNames[i]) return static_cast<Generator>(i);
  }
  return std::nullopt;
}

Generator generator_of(std::uint64_t index) noexcept { return kSchedule[index % 20]; }

std::mt19937_64 case_rng(std::uint64_t seed, std::uint64_t index) noexcept {
  return std::mt19937_64(splitmix64(splitmix64(seed) ^ splitmix64(~index)));
}

fa::Task random_task(std::mt19937_64& rng, int scale_exponent) {
  return random_task_with(rng, scale_exponent, 1e-4);
}

fa::Task axis_aligned_task(std::mt19937_64& g, int e) {
  // Units of 2^(e − 10): every coordinate is an integer number of units.
  const double u = std::ldexp(1.0, e - 10);
  const int pw = integer(g, 64, 1024);        // peg half-width
  const int ph = pw * integer(g, 2, 8);       // peg height
  const int cl = integer(g, 1, 64);           // clearance per side
  const int hw = pw + cl;                     // hole half-width
  const int hd = pw * integer(g, 1, 4);       // hole depth
  const int ow = hw + integer(g, 256, 2048);  // outer half-width
  const int bot = hd + integer(g, 128, 512);  // depth of the block
  fa::Task t;
  t.name = "certify-axis-aligned";
  t.moving.vertices = {{-pw * u, 0.0}, {pw * u, 0.0}, {pw * u, ph * u}, {-pw * u, ph * u}};
  fa::Polygon b;
  b.vertices = {{-ow * u, -bot * u}, {ow * u, -bot * u}, {ow * u, 0.0},  {hw * u, 0.0},
                {hw * u, -hd * u},   {-hw * u, -hd * u}, {-hw * u, 0.0}, {-ow * u, 0.0}};
  t.statics.push_back(b);
  // Dyadic radii below half the shortest edge (the clearance is not an edge).
  auto dyadic_radii = [&](fa::Polygon& p) {
    const double eu = std::ldexp(1.0, e - 14);
    const int k = integer(g, 0, 64);
    const int kt = integer(g, 0, k);
    p.eps.assign(p.size(), k * eu);
    p.eps_t.assign(p.size(), kt * eu);
  };
  dyadic_radii(t.moving);
  dyadic_radii(t.statics[0]);
  return t;
}

fa::Config configuration_for(const fa::ContactFeatures& f, double phi, Vec2 p_own) {
  if (f.type == fa::ContactType::B) {
    const Vec2 c = p_own - rotate(phi, f.vertex.p);
    return {c.x, c.y, phi};
  }
  const Vec2 c = f.vertex.p - rotate(phi, p_own);
  return {c.x, c.y, phi};
}

namespace {

// The sensing tolerance of a case (SPEC §6), from a stream of its own so
// that every other draw of the case is what it was before δ existed: zero
// (40 %), tiny (20 %: 10⁻¹² of the task's size and 10⁻¹³ rad), typical
// (25 %: up to 10⁻⁴ of the size and 5·10⁻⁶ rad — a few µm and µrad for the
// default task in mm) or so large that the regions stop shrinking (15 %:
// 5–50 % of the size, 0.2–1.2 rad). A δ outside the float path's range
// (scaled tasks) is dropped to zero.
fa::SensingTolerance draw_sensing(std::uint64_t seed, std::uint64_t index, const fa::Task& t) {
  std::mt19937_64 g(splitmix64(splitmix64(seed) ^ splitmix64(~index) ^ 0x5e25196d2f1b3a4dULL));
  const double size = fa::characteristic_length(t.moving);
  const double r = u01(g);
  fa::SensingTolerance s;
  if (r < 0.4) return s;
  if (r < 0.6) {
    s = {1e-12 * size * u01(g), 1e-13 * u01(g)};
  } else if (r < 0.85) {
    s = {1e-4 * size * u01(g), 5e-6 * u01(g)};
  } else {
    s = {size * uniform(g, 0.05, 0.5), uniform(g, 0.2, 1.2)};
  }
  if (fa::validate(s) != fa::SensingStatus::ok) return {};
  return s;
}

// A physical case's readings moved anywhere within δ of the actual
// configurations (the realized contacts), the boundary included in a third
// of the draws (up to a relative 10⁻⁶, for the rounding of the reading).
void move_within(const fa::SensingTolerance& s, std::uint64_t seed, std::uint64_t index, Case& c) {
  std::mt19937_64 g(splitmix64(splitmix64(seed) ^ splitmix64(~index) ^ 0x3c6ef372fe94f82bULL));
  constexpr double k = 1.0 - 1e-6;
  for (fa::Config& o : c.observations) {
    const double rad = (chance(g, 1.0 / 3.0) ? 1.0 : u01(g)) * s.delta_p * k;
    const double a = uniform(g, -std::numbers::pi, std::numbers::pi);
    const double dphi =
        (chance(g, 1.0 / 3.0) ? (chance(g, 0.5) ? 1.0 : -1.0) : uniform(g, -1.0, 1.0)) *
        s.delta_phi * k;
    o = {o.x + rad * std::cos(a), o.y + rad * std::sin(a), o.phi + dphi};
  }
}

}  // namespace

Case generate(Generator gen, std::uint64_t seed, std::uint64_t index) {
  std::mt19937_64 g = case_rng(seed, index);
  Case c;
  switch (gen) {
    case Generator::random:
      c = gen_random(g, -4, 8);
      break;
    case Generator::physical:
      c = gen_physical(g);
      break;
    case Generator::near_parallel:
      c = gen_near_parallel(g);
      break;
    case Generator::near_threshold:
      c = gen_near_threshold(g);
      break;
    case Generator::beta_threshold:
      c = gen_beta_threshold(g);
      break;
    case Generator::axis_aligned:
      c = gen_axis_aligned(g);
      break;
    case Generator::perturbed:
      c = gen_perturbed(g);
      break;
    case Generator::scaled:
    case Generator::count_:
      c = gen_scaled(g);
      break;
  }
  c.generator = std::string(to_string(gen));
  c.seed = seed;
  c.index = index;
  c.sensing = draw_sensing(seed, index, c.task);
  if (c.physical && !fa::is_zero(c.sensing)) move_within(c.sensing, seed, index, c);
  return c;
}

Case generate(std::uint64_t seed, std::uint64_t index) {
  return generate(generator_of(index), seed, index);
}

}  // namespace gur::compare
