// The compliant-motion controller (motion/include/gur/motion/controller.hpp;
// docs/execution.md, "The controller").
#include "gur/motion/controller.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "gur/fast/cspace.hpp"
#include "gur/fast/validate.hpp"

namespace gur::motion {

namespace {

using fast::Config;
using fast::Contact;
using fast::Vec2;

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

bool finite(double v) noexcept { return std::isfinite(v); }
bool finite(const Config& c) noexcept { return finite(c.x) && finite(c.y) && finite(c.phi); }
bool finite(const Wrench& w) noexcept { return finite(w.fx) && finite(w.fy) && finite(w.tau); }

using fast::cross;
using fast::dot;

/// A configuration difference in (x, y, L·φ).
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
Vec3 scaled_delta(const Config& from, const Config& to, double L) noexcept {
  return {to.x - from.x, to.y - from.y, L * (to.phi - from.phi)};
}
double norm(const Vec3& v) noexcept { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
double dot(const Vec3& a, const Vec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// Whether identification leaves a contact possible.
bool possible(fast::Compatibility c) noexcept { return c != fast::Compatibility::excluded; }

}  // namespace

const char* to_string(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::running:
      return "running";
    case ControlStatus::switched:
      return "switched";
    case ControlStatus::goal_reached:
      return "goal_reached";
    case ControlStatus::unplanned_contact:
      return "unplanned_contact";
    case ControlStatus::missed_transition:
      return "missed_transition";
    case ControlStatus::lost_contact:
      return "lost_contact";
    case ControlStatus::force_exceeded:
      return "force_exceeded";
    case ControlStatus::timeout:
      return "timeout";
    case ControlStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

const char* to_string(ControllerError e) noexcept {
  switch (e) {
    case ControllerError::none:
      return "none";
    case ControllerError::invalid_task:
      return "invalid_task";
    case ControllerError::invalid_options:
      return "invalid_options";
    case ControllerError::invalid_plan:
      return "invalid_plan";
    case ControllerError::invalid_sensing:
      return "invalid_sensing";
  }
  return "unknown";
}

Wrench desired_wrench(Vec2 n, Vec2 p, Vec2 origin, const Config& motion, double f,
                      double mu) noexcept {
  const Vec2 r = p - origin;
  // The contact point's velocity under the motion: v + φ̇ × r.
  const Vec2 v{motion.x - motion.phi * r.y, motion.y + motion.phi * r.x};
  const Vec2 tangent{-n.y, n.x};
  const double slide = dot(v, tangent);
  const double size = std::abs(motion.x) + std::abs(motion.y) +
                      std::abs(motion.phi) * (std::abs(r.x) + std::abs(r.y));
  Vec2 dir = n;
  if (std::abs(slide) > 1e-12 * size && mu != 0.0) {
    const double s = slide > 0.0 ? 1.0 : -1.0;
    dir = n - (mu * s) * tangent;
  }
  const Vec2 force = f * dir;
  return {force.x, force.y, cross(r, force)};
}

// ---------------------------------------------------------------------------
// The controller's data
// ---------------------------------------------------------------------------

struct SegmentData {
  SegmentKind kind = SegmentKind::free;
  std::vector<std::size_t> face;  ///< estimators of the C-item's contacts
  std::vector<std::size_t>
      ends;  ///< contacts that end it: edge_to and the next segment's, minus face
  std::vector<std::size_t> next;  ///< the next segment's contacts
  std::size_t first = kNone;      ///< C-edge contacts of the C-arc (CArcEstimator)
  std::size_t second = kNone;
  std::optional<fast::CArcEstimator> arc;
  Vec3 direction;  ///< unit n_i → n_g in (x, y, L·φ)
  double span = 0.0;
  /// Observations are taken only this far from both ends of the segment
  /// (along n_i → n_g): near a C-edge of the plan the contact of this
  /// segment and that of its neighbour are at the same place within the
  /// tolerances, and the wrench cannot tell which one holds.
  double margin = 0.0;
  bool last = false;
};

struct Controller::Impl {
  fast::Task task;
  Plan plan;
  ControllerOptions opt;
  double L = 1.0;
  double kphi = 0.0;  ///< k_φ resolved
  std::optional<fast::ContactIdentifier> identifier;
  std::vector<Contact> contacts;
  std::vector<std::size_t>
      identifier_index;  ///< per estimator: its index in identifier->contacts()
  std::vector<fast::ContactEstimator> estimators;
  std::vector<SegmentData> segments;
  /// Per estimator, this cycle: the verdict and the C-face normal at c_o's
  /// φ, each computed when first needed (valid when its stamp is `cycle`).
  mutable std::vector<fast::Compatibility> verdict;
  mutable std::vector<std::uint64_t> verdict_stamp;
  mutable std::vector<Vec2> normal;
  mutable std::vector<std::uint64_t> normal_stamp;
  std::uint64_t cycle = 0;
  Config current;  ///< c_o of this cycle

  // --- state
  std::uint32_t k = 0;
  ControlStatus final_status = ControlStatus::running;
  bool started = false;
  double t0 = 0.0;
  double t_prev = 0.0;
  std::array<double, 3> integral{};
  std::array<double, 3> previous{};
  bool has_previous = false;
  bool arc_dirty = true;
  std::uint32_t unloaded = 0;  ///< consecutive unloaded cycles in the current segment

  std::size_t index_of(const Contact& c) const noexcept {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i] == c) return i;
    }
    return kNone;
  }

  void reset() noexcept {
    for (auto& e : estimators) e.reset();
    k = 0;
    final_status = ControlStatus::running;
    started = false;
    t0 = t_prev = 0.0;
    reset_pid();
    arc_dirty = true;
    unloaded = 0;
  }
  void reset_pid() noexcept {
    integral = {};
    previous = {};
    has_previous = false;
  }

  // --- construction (Controller::create): each stage returns the message of
  // its refusal of the plan, empty if it accepts it
  std::string gather_contacts(const fast::Task& nominal, const Plan& plan);
  std::string create_estimators(const fast::Task& nominal, const ControllerOptions& options);
  std::string build_segments(const Plan& plan, const ControllerOptions& options,
                             double largest_eps);
  void build_arcs(const Plan& plan);

  Command step(const Config& c, const Wrench& f, double t) noexcept;
  fast::Compatibility verdict_of(std::size_t i) const noexcept;
  ControlStatus decide(const SegmentData& s, const Config& c, const Wrench& f,
                       bool loaded) const noexcept;
  bool bears_load(const SegmentData& s, std::size_t i, const Config& c,
                  const Wrench& f) const noexcept;
  bool explained(const SegmentData& s, const Config& c, const Wrench& f) const noexcept;
  bool carries_load(std::size_t i, const SegmentData& s, const Config& c,
                    const Wrench& f) const noexcept;
  Vec2 face_normal(std::size_t i, double phi) const noexcept;
  Vec2 contact_point(std::size_t i, const Config& c) const noexcept;
  void command(SegmentData& s, const Config& c, const Wrench& f, double dt, Command& out) noexcept;
  Config tangent(SegmentData& s, const Config& c) noexcept;
  Command finish(Command cmd, ControlStatus status) noexcept {
    final_status = status;
    cmd.status = status;
    cmd.velocity = {};
    cmd.tangential = {};
    cmd.compliant = {};
    cmd.segment = k;
    return cmd;
  }
};

// ---------------------------------------------------------------------------
// Construction
// ---------------------------------------------------------------------------

namespace {

ControllerCreated failure(ControllerError e, std::string message) {
  ControllerCreated r;
  r.error = e;
  r.message = std::move(message);
  return r;
}

/// The first option that is out of its range, or an empty string.
std::string check_options(const ControllerOptions& o) {
  struct Rule {
    const char* name;
    double value;
    bool zero_ok;
  };
  const Rule rules[] = {
      {"length", o.length, true},
      {"speed", o.speed, false},
      {"force", o.force, true},
      {"mu", o.mu, true},
      {"force_max", o.force_max, false},
      {"contact_force", o.contact_force, false},
      {"kp", o.kp, true},
      {"ki", o.ki, true},
      {"kd", o.kd, true},
      {"kx", o.kx, true},
      {"ky", o.ky, true},
      {"kphi", o.kphi, true},
      {"goal_tolerance", o.goal_tolerance, false},
      {"overshoot", o.overshoot, true},
      {"pressure_tolerance", o.pressure_tolerance, true},
      {"loss_cycles", static_cast<double>(o.loss_cycles), false},
      {"orientation_gain", o.orientation_gain, true},
      {"time_limit", o.time_limit, false},
  };
  for (const Rule& r : rules) {
    if (!std::isfinite(r.value) || r.value < 0.0 || (!r.zero_ok && r.value == 0.0)) {
      return std::string(r.name) + " must be finite and " + (r.zero_ok ? "≥ 0" : "> 0");
    }
  }
  if (o.contact_force >= o.force_max) return "contact_force must be below force_max";
  return {};
}

void append_unique(std::vector<std::size_t>& v, std::size_t i) {
  if (i != kNone && std::find(v.begin(), v.end(), i) == v.end()) v.push_back(i);
}

}  // namespace

namespace {

/// The largest vertex tolerance of the task, moving polygon and statics.
double largest_vertex_eps(const fast::Task& nominal) {
  double largest = 0.0;
  for (double e : nominal.moving.eps) largest = std::max(largest, e);
  for (const fast::Polygon& poly : nominal.statics) {
    for (double e : poly.eps) largest = std::max(largest, e);
  }
  return largest;
}

}  // namespace

/// Every distinct contact the plan names, in order of first appearance.
std::string Controller::Impl::gather_contacts(const fast::Task& nominal, const Plan& plan) {
  for (std::size_t s = 0; s < plan.segments.size(); ++s) {
    const Segment& seg = plan.segments[s];
    const std::string where = "segment " + std::to_string(s) + ": ";
    if (seg.kind == SegmentKind::carc && seg.contacts.empty()) {
      return where + "a carc needs the contacts of its C-item";
    }
    if (seg.kind == SegmentKind::free && !seg.contacts.empty()) {
      return where + "a free segment has no contacts";
    }
    if (!finite(seg.n_i) || !finite(seg.n_g)) {
      return where + "n_i and n_g must be finite";
    }
    for (const auto* list : {&seg.contacts, &seg.edge_from, &seg.edge_to}) {
      for (const Contact& c : *list) {
        if (!fast::in_range(nominal, c)) {
          return where + "contact " + fast::label(c) + " is not in the task";
        }
        if (index_of(c) == kNone) contacts.push_back(c);
      }
    }
  }
  return {};
}

/// One estimator per contact, its index among the identifier's contacts,
/// and the per-cycle caches sized.
std::string Controller::Impl::create_estimators(const fast::Task& nominal,
                                                const ControllerOptions& options) {
  const auto all = identifier->contacts();
  estimators.reserve(contacts.size());  // CArcEstimator holds their addresses
  for (const Contact& c : contacts) {
    auto e = fast::ContactEstimator::create(nominal, c, fast::EstimatorOptions{options.sensing});
    if (!e) return fast::label(c) + ": " + e.message;
    estimators.push_back(*e.estimator);
    identifier_index.push_back(
        static_cast<std::size_t>(std::find(all.begin(), all.end(), c) - all.begin()));
  }
  verdict.assign(contacts.size(), fast::Compatibility::uncertain);
  verdict_stamp.assign(contacts.size(), 0);
  normal.assign(contacts.size(), Vec2{});
  normal_stamp.assign(contacts.size(), 0);
  return {};
}

/// Per segment: its face, the contacts that end it, those of the next
/// segment, its direction and margin, and a carc's bounding C-edges.
std::string Controller::Impl::build_segments(const Plan& plan, const ControllerOptions& options,
                                             double largest_eps) {
  const std::size_t n = plan.segments.size();
  segments.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const Segment& seg = plan.segments[s];
    SegmentData& d = segments[s];
    d.kind = seg.kind;
    d.last = s + 1 == n;
    for (const Contact& c : seg.contacts) append_unique(d.face, index_of(c));
    auto not_face = [&](std::size_t i) {
      return std::find(d.face.begin(), d.face.end(), i) == d.face.end();
    };
    for (const Contact& c : seg.edge_to) {
      if (std::size_t i = index_of(c); not_face(i)) append_unique(d.ends, i);
    }
    if (!d.last) {
      for (const Contact& c : plan.segments[s + 1].contacts) {
        std::size_t i = index_of(c);
        append_unique(d.next, i);
        if (not_face(i)) append_unique(d.ends, i);
      }
    }
    const Vec3 delta = scaled_delta(seg.n_i, seg.n_g, L);
    d.span = norm(delta);
    d.margin = 2.0 * largest_eps + options.sensing.delta_p + L * options.sensing.delta_phi;
    if (d.span > 0.0) d.direction = {delta.x / d.span, delta.y / d.span, delta.z / d.span};
    if (seg.kind == SegmentKind::free && !(d.span > 0.0)) {
      return "segment " + std::to_string(s) + ": a free segment needs n_i ≠ n_g";
    }
    if (seg.kind == SegmentKind::carc) {
      for (const Contact& c : seg.edge_from) {
        if (std::size_t i = index_of(c); not_face(i) && d.first == kNone) d.first = i;
      }
      for (const Contact& c : seg.edge_to) {
        if (std::size_t i = index_of(c); not_face(i) && d.second == kNone) d.second = i;
      }
      const bool translation = seg.n_i.phi == seg.n_g.phi;
      if ((d.first == kNone || d.second == kNone) && !translation) {
        return "segment " + std::to_string(s) +
               ": a rotating C-arc needs the contacts of both C-edges that bound its C-item";
      }
    }
  }
  return {};
}

/// The C-arc estimator of each carc with both bounding C-edges.
void Controller::Impl::build_arcs(const Plan& plan) {
  for (SegmentData& d : segments) {
    if (d.kind == SegmentKind::carc && d.first != kNone && d.second != kNone) {
      const std::size_t s = static_cast<std::size_t>(&d - segments.data());
      d.arc.emplace(estimators[d.face.front()], estimators[d.first], estimators[d.second],
                    plan.segments[s].n_i, plan.segments[s].n_g, L);
    }
  }
}

ControllerCreated Controller::create(const fast::Task& nominal, const Plan& plan,
                                     const ControllerOptions& options) {
  if (std::string m = check_options(options); !m.empty()) {
    return failure(ControllerError::invalid_options, m);
  }
  if (fast::validate(options.sensing) != fast::SensingStatus::ok) {
    return failure(ControllerError::invalid_sensing, "the sensing tolerance is refused");
  }
  if (plan.segments.empty())
    return failure(ControllerError::invalid_plan, "the plan has no segments");
  auto impl = std::make_unique<Impl>();
  impl->task = nominal;
  impl->plan = plan;
  impl->opt = options;
  impl->L = options.length > 0.0 ? options.length : fast::characteristic_length(nominal.moving);
  if (!(impl->L > 0.0))
    return failure(ControllerError::invalid_task, "the moving polygon has no extent");
  impl->kphi = options.kphi > 0.0 ? options.kphi : options.ky / impl->L;

  auto identifier =
      fast::ContactIdentifier::create(nominal, fast::EstimatorOptions{options.sensing});
  if (!identifier) return failure(ControllerError::invalid_task, identifier.message);
  impl->identifier.emplace(std::move(*identifier.identifier));

  const double eps = largest_vertex_eps(nominal);
  if (std::string m = impl->gather_contacts(nominal, plan); !m.empty()) {
    return failure(ControllerError::invalid_plan, m);
  }
  if (std::string m = impl->create_estimators(nominal, options); !m.empty()) {
    return failure(ControllerError::invalid_plan, m);
  }
  if (std::string m = impl->build_segments(plan, options, eps); !m.empty()) {
    return failure(ControllerError::invalid_plan, m);
  }
  impl->build_arcs(plan);
  ControllerCreated r;
  r.controller.reset(new Controller(std::move(impl)));
  return r;
}

Controller::Controller(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
Controller::~Controller() = default;

void Controller::reset() noexcept { impl_->reset(); }
const Plan& Controller::plan() const noexcept { return impl_->plan; }
const ControllerOptions& Controller::options() const noexcept { return impl_->opt; }
std::uint32_t Controller::segment() const noexcept { return impl_->k; }
ControlStatus Controller::status() const noexcept { return impl_->final_status; }
const std::vector<Contact>& Controller::contacts() const noexcept { return impl_->contacts; }
const fast::ContactEstimator* Controller::estimator(const Contact& c) const noexcept {
  const std::size_t i = impl_->index_of(c);
  return i == kNone ? nullptr : &impl_->estimators[i];
}

Command Controller::step(const Config& c_o, const Wrench& f_m, double t) noexcept {
  return impl_->step(c_o, f_m, t);
}

// ---------------------------------------------------------------------------
// One cycle
// ---------------------------------------------------------------------------

fast::Compatibility Controller::Impl::verdict_of(std::size_t i) const noexcept {
  if (verdict_stamp[i] != cycle) {
    verdict[i] = identifier->region_verdict(identifier_index[i], current);
    verdict_stamp[i] = cycle;
  }
  return verdict[i];
}

Vec2 Controller::Impl::face_normal(std::size_t i, double phi) const noexcept {
  if (phi != current.phi) return estimators[i].cface_at(phi).normal;
  if (normal_stamp[i] != cycle) {
    normal[i] = estimators[i].cface_at(phi).normal;
    normal_stamp[i] = cycle;
  }
  return normal[i];
}

Vec2 Controller::Impl::contact_point(std::size_t i, const Config& c) const noexcept {
  const fast::ContactGeometry& g = estimators[i].geometry();
  return g.type == fast::ContactType::B ? fast::place(c, g.vertex) : g.vertex;
}

bool Controller::Impl::bears_load(const SegmentData& s, std::size_t i, const Config& c,
                                  const Wrench& f) const noexcept {
  if (s.face.size() < 2) return true;
  if (!opt.observe_shared_faces) return false;
  // The wrench's line of action, {q : (q − o) × F = τ}, meets the line of
  // the face's contact points at the centre of pressure, parameter u along
  // it; a contact is taken to bear the load when the centre of pressure is
  // at its point. A centre of pressure between the points is ambiguous (the
  // load may be spread, or the simulator may put a single contact's force
  // there: MuJoCo's convex contact does, for nearly parallel faces): no
  // contact is observed then.
  const Vec2 force{f.fx, f.fy};
  const Vec2 o = c.position();
  const Vec2 a = contact_point(s.face.front(), c);
  Vec2 far = a;
  for (std::size_t j : s.face) {
    const Vec2 p = contact_point(j, c);
    if (fast::norm(p - a) > fast::norm(far - a)) far = p;
  }
  const Vec2 d = far - a;
  const double span = fast::norm(d);
  const double den = cross(d, force);
  if (!(span > 0.0) || std::abs(den) <= 1e-12 * span * fast::norm(force)) return false;
  const double u = (f.tau - cross(a - o, force)) / den;
  const double ui = dot(contact_point(i, c) - a, d) / (span * span);
  return std::abs(u - ui) <= opt.pressure_tolerance;
}

bool Controller::Impl::explained(const SegmentData& s, const Config& c,
                                 const Wrench& f) const noexcept {
  // The current contacts' friction cones: F = Σ a_j n_j + tangential parts
  // with |tangential| ≤ μ·a_j. With one normal direction (several contacts
  // on one line count once): |T| ≤ μ·N + threshold and N ≥ −threshold. With
  // two: F = a·n₁ + b·n₂ (+ friction) with a, b ≥ −threshold after the
  // friction of each is allowed for.
  const Vec2 force{f.fx, f.fy};
  const double thr = opt.contact_force;
  const Vec2 n1 = face_normal(s.face.front(), c.phi);
  Vec2 n2 = n1;
  for (std::size_t j : s.face) {
    const Vec2 n = face_normal(j, c.phi);
    if (std::abs(cross(n, n1)) > 1e-2 || dot(n, n1) < 0.0) n2 = n;
  }
  auto in_cone = [&](Vec2 n) {
    const double N = dot(force, n);
    const double T = std::abs(cross(n, force));
    return N >= -thr && T <= opt.mu * std::max(0.0, N) + thr;
  };
  if (in_cone(n1) || in_cone(n2)) return true;
  const double det = cross(n1, n2);
  if (std::abs(det) <= 1e-9) return false;
  // F = a n₁ + b n₂: a = (F × n₂)/(n₁ × n₂), b = (n₁ × F)/(n₁ × n₂); the
  // friction of both widens the cone by μ on each side.
  const double a = cross(force, n2) / det, b = cross(n1, force) / det;
  const double slack = opt.mu * norm(force) + thr;
  return a >= -slack && b >= -slack;
}

bool Controller::Impl::carries_load(std::size_t i, const SegmentData& s, const Config& c,
                                    const Wrench& f) const noexcept {
  // A contact that ends the arc carries load when the wrench is no longer
  // explained by the current contacts' friction cones and has a component
  // along its normal.
  const Vec2 force{f.fx, f.fy};
  return dot(force, face_normal(i, c.phi)) > opt.contact_force && !explained(s, c, f);
}

ControlStatus Controller::Impl::decide(const SegmentData& s, const Config& c, const Wrench& f,
                                       bool loaded) const noexcept {
  const Segment& seg = plan.segments[k];
  const bool near_goal = s.last && norm(scaled_delta(c, seg.n_g, L)) <= opt.goal_tolerance;
  const ControlStatus done = s.last ? ControlStatus::goal_reached : ControlStatus::switched;
  auto any_possible = [&](const std::vector<std::size_t>& v) {
    return std::any_of(v.begin(), v.end(), [&](std::size_t i) { return possible(verdict_of(i)); });
  };
  if (s.kind == SegmentKind::free) {
    if (loaded) {
      if (any_possible(s.next)) return ControlStatus::switched;
      return ControlStatus::unplanned_contact;
    }
  } else {
    const bool current = any_possible(s.face);
    if (!current) {
      if (any_possible(s.ends)) return done;
      if (near_goal) return ControlStatus::goal_reached;
      return loaded ? ControlStatus::unplanned_contact : ControlStatus::lost_contact;
    }
    const double progress = dot(scaled_delta(seg.n_i, c, L), s.direction);
    if (loaded) {
      for (std::size_t i : s.ends) {
        // An ending contact on the current contacts' line (the peg's corner
        // passing the hole's corner along the top surface) adds no load of
        // its own: the arc then ends at n_g, where it is possible.
        // (Within 0.01 rad: a type-A normal turns with φ, a type-B one does not.)
        const bool collinear =
            std::abs(cross(face_normal(i, c.phi), face_normal(s.face.front(), c.phi))) <= 1e-2 &&
            dot(face_normal(i, c.phi), face_normal(s.face.front(), c.phi)) > 0.0;
        if (collinear ? progress >= s.span && possible(verdict_of(i))
                      : carries_load(i, s, c, f) && possible(verdict_of(i))) {
          return done;
        }
      }
    } else if (unloaded >= opt.loss_cycles && any_possible(s.ends)) {
      // The load is gone where an ending contact is possible: the contact
      // that ends the arc was lost (the peg passed the hole's edge), before
      // the geometry alone can tell (A moves on while it drops).
      return done;
    }
  }
  if (near_goal) return ControlStatus::goal_reached;
  if (dot(scaled_delta(seg.n_i, c, L), s.direction) > s.span + opt.overshoot)
    return ControlStatus::missed_transition;
  return ControlStatus::running;
}

Config Controller::Impl::tangent(SegmentData& s, const Config& c) noexcept {
  const Segment& seg = plan.segments[k];
  if (s.kind == SegmentKind::free) return {s.direction.x, s.direction.y, s.direction.z / L};
  if (s.arc) {
    if (arc_dirty) s.arc->update();
    arc_dirty = false;
    const fast::Tangent t = s.arc->tangent(c);
    if (t.status == fast::CStatus::ok) return {t.x, t.y, t.phi};
  }
  // A translation along the (modified) C-face, signed towards n_g.
  const Vec2 n = face_normal(s.face.front(), seg.n_i.phi);
  Vec2 d{-n.y, n.x};
  if (dot(d, Vec2{seg.n_g.x - seg.n_i.x, seg.n_g.y - seg.n_i.y}) < 0.0) d = -d;
  return {d.x, d.y, 0.0};
}

void Controller::Impl::command(SegmentData& s, const Config& c, const Wrench& f, double dt,
                               Command& out) noexcept {
  const Config vt = tangent(s, c);
  out.tangential = {opt.speed * vt.x, opt.speed * vt.y, opt.speed * vt.phi};
  // Orientation held on the segment: the damping law has no position
  // feedback, and a contact at one end of A turns it steadily; φ is pulled
  // back to the segment's φ at the current progress.
  if (opt.orientation_gain > 0.0) {
    const Segment& seg = plan.segments[k];
    const double progress =
        s.span > 0.0 ? std::clamp(dot(scaled_delta(seg.n_i, c, L), s.direction) / s.span, 0.0, 1.0)
                     : 0.0;
    const double target = seg.n_i.phi + progress * (seg.n_g.phi - seg.n_i.phi);
    out.tangential.phi += opt.orientation_gain * (target - c.phi);
  }
  Wrench fd;
  if (s.kind == SegmentKind::carc) {
    const double share = opt.force / static_cast<double>(s.face.size());
    double tau_lo = fast::kInfinity, tau_hi = -fast::kInfinity;
    for (std::size_t i : s.face) {
      const Wrench w = desired_wrench(face_normal(i, c.phi), contact_point(i, c), c.position(),
                                      out.tangential, share, opt.mu);
      fd.fx += w.fx;
      fd.fy += w.fy;
      fd.tau += w.tau;
      const double whole = w.tau * static_cast<double>(s.face.size());  // all of f_d on contact i
      tau_lo = std::min(tau_lo, whole);
      tau_hi = std::max(tau_hi, whole);
    }
    // Several contacts hold together (an edge against an edge): any split of
    // f_d between them is an equilibrium, so the torque is not prescribed:
    // it follows the measured one within the range the contacts can produce.
    if (s.face.size() > 1) fd.tau = std::clamp(f.tau, tau_lo, tau_hi);
  }
  out.desired = fd;
  // PID on F_d − F_m, the torque as τ/L (a force).
  const std::array<double, 3> e{fd.fx - f.fx, fd.fy - f.fy, (fd.tau - f.tau) / L};
  std::array<double, 3> u{};
  for (std::size_t j = 0; j < 3; ++j) {
    integral[j] += e[j] * dt;
    const double de = has_previous && dt > 0.0 ? (e[j] - previous[j]) / dt : 0.0;
    u[j] = opt.kp * e[j] + opt.ki * integral[j] + opt.kd * de;
    previous[j] = e[j];
  }
  has_previous = true;
  // In free space F_d = 0: only a reaction moves A back, and the integrator
  // does not wind up on noise.
  if (s.kind == SegmentKind::free) integral = {};
  out.compliant = {-opt.kx * u[0], -opt.ky * u[1], -kphi * u[2]};
  out.velocity = {out.tangential.x + out.compliant.x, out.tangential.y + out.compliant.y,
                  out.tangential.phi + out.compliant.phi};
}

Command Controller::Impl::step(const Config& c, const Wrench& f, double t) noexcept {
  Command cmd;
  cmd.segment = k;
  if (final_status != ControlStatus::running) {
    cmd.status = final_status;
    return cmd;
  }
  if (!finite(c) || !finite(f) || !finite(t) || (started && t < t_prev)) {
    return finish(cmd, ControlStatus::invalid_input);
  }
  if (!started) {
    started = true;
    t0 = t_prev = t;
  }
  const double dt = t - t_prev;
  t_prev = t;
  const double magnitude = std::hypot(f.fx, f.fy);
  if (magnitude > opt.force_max) return finish(cmd, ControlStatus::force_exceeded);
  if (t - t0 > opt.time_limit) return finish(cmd, ControlStatus::timeout);
  cmd.loaded = magnitude >= opt.contact_force;
  unloaded = cmd.loaded ? 0 : unloaded + 1;

  SegmentData* s = &segments[k];
  current = c;
  ++cycle;  // the verdicts and normals of the last cycle are stale
  const double progress = dot(scaled_delta(plan.segments[k].n_i, c, L), s->direction);
  if (opt.estimation && cmd.loaded && s->kind == SegmentKind::carc && progress >= s->margin &&
      progress <= s->span - s->margin) {
    for (std::size_t i : s->face) {
      if (verdict_of(i) != fast::Compatibility::compatible || !bears_load(*s, i, c, f)) continue;
      if (estimators[i].observe(c) == fast::EstimatorStatus::ok) {
        ++cmd.observed;
        arc_dirty = true;
      } else {
        ++cmd.refused;
      }
    }
  }
  if (cmd.observed > 0) {
    // The estimates moved: the normals of this cycle are recomputed.
    std::fill(normal_stamp.begin(), normal_stamp.end(), 0);
  }
  const ControlStatus d = decide(*s, c, f, cmd.loaded);
  if (d == ControlStatus::switched) {
    ++k;
    s = &segments[k];
    reset_pid();
    arc_dirty = true;
    unloaded = 0;
    cmd.segment = k;
  } else if (d != ControlStatus::running) {
    return finish(cmd, d);
  }
  command(*s, c, f, dt, cmd);
  cmd.status = d;
  return cmd;
}

}  // namespace gur::motion
