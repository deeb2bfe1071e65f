// One execution of a plan in closed loop (motion/include/gur/motion/execution.hpp).
#include "gur/motion/execution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "gur/fast/actual.hpp"
#include "gur/fast/cspace.hpp"

namespace gur::motion {

ReadingNoise::ReadingNoise(fast::SensingTolerance delta, std::uint64_t seed,
                           double boundary) noexcept
    : delta_(delta), boundary_(boundary), rng_(seed ^ 0x5e451e9a0d3cc0deULL) {}

double ReadingNoise::uniform() noexcept { return static_cast<double>(rng_() >> 11) * 0x1p-53; }

fast::Config ReadingNoise::read(const fast::Config& actual) noexcept {
  if (fast::is_zero(delta_)) return actual;
  // The radii shrink by the rounding of the sums (4u·(|x| + |y| + δ_p),
  // 2u·(|φ| + δ_φ)), so that the rounded reading stays within δ of actual.
  constexpr double u = 0x1p-53;
  const double rmax = std::max(
      0.0, delta_.delta_p - 4.0 * u * (std::abs(actual.x) + std::abs(actual.y) + delta_.delta_p));
  const double amax =
      std::max(0.0, delta_.delta_phi - 2.0 * u * (std::abs(actual.phi) + delta_.delta_phi));
  const bool edge = boundary_ > 0.0 && uniform() < boundary_;
  const double r = edge ? rmax : rmax * std::sqrt(uniform());
  const double a = 2.0 * std::numbers::pi * uniform();
  const double v = 2.0 * uniform() - 1.0;
  const double dphi = edge ? (v < 0.0 ? -amax : amax) : amax * v;
  return {actual.x + r * std::cos(a), actual.y + r * std::sin(a), actual.phi + dphi};
}

namespace {

/// What the measurement needs of one planned contact in the actual world.
struct ActualContact {
  fast::Contact contact;
  fast::ContactGeometry geometry;  ///< from the actual vertices
  double beta = 0.0;               ///< the actual deviation of the contact edge
  fast::Vec2 vertex;               ///< the actual contact vertex in its own frame
};

ActualContact actual_contact(const fast::Task& nominal, const fast::Task& actual,
                             const fast::Contact& c) {
  ActualContact a;
  a.contact = c;
  a.geometry = fast::contact_geometry(fast::contact_features(actual, c));
  a.beta = fast::actual_beta(nominal, actual, c);
  a.vertex = a.geometry.vertex;
  return a;
}

/// The signed distance of c_a from the actual C-face (positive on the free side).
double actual_residual(const ActualContact& a, const fast::Config& c) noexcept {
  return fast::cface_residual(fast::cface(a.geometry, c.phi), c).value;
}

/// The actual contact vertex in {W} with A at c.
fast::Vec2 actual_vertex_W(const ActualContact& a, const fast::Config& c) noexcept {
  return a.contact.type == fast::ContactType::B ? fast::place(c, a.vertex) : a.vertex;
}

}  // namespace

ExecutionResult execute(const fast::Task& nominal, const fast::Task& actual, Controller& controller,
                        World& world, const ExecutionOptions& options) {
  controller.reset();
  const ControllerOptions& co = controller.options();
  ReadingNoise noise(options.reading, options.seed, options.boundary);
  const double tolerance = options.contact_tolerance > 0.0
                               ? options.contact_tolerance
                               : 1e-4 * fast::characteristic_length(nominal.moving);

  std::vector<ActualContact> contacts;
  std::vector<std::uint32_t> seen;  // observations per estimator at the last check
  for (const fast::Contact& c : controller.contacts()) {
    contacts.push_back(actual_contact(nominal, actual, c));
    seen.push_back(0);
  }
  auto find = [&](const fast::Contact& c) -> std::size_t {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].contact == c) return i;
    }
    return contacts.size();
  };

  ExecutionResult out;
  MetricsRecorder rec;
  double t = 0.0;
  ControlStatus status = ControlStatus::running;
  for (;;) {
    const fast::Config c_a = world.configuration();
    const Wrench f_m = world.reaction();
    const Command cmd = controller.step(noise.read(c_a), f_m, t);
    status = cmd.status;
    rec.cycle();
    const Segment& seg = controller.plan().segments[cmd.segment];
    double force_error = 0.0;
    if (cmd.loaded) {
      force_error = std::hypot(f_m.fx - cmd.desired.fx, f_m.fy - cmd.desired.fy);
      if (seg.kind == SegmentKind::carc) rec.force_error(force_error);
      rec.penetration(world.penetration());
    }
    if (seg.kind == SegmentKind::carc && !is_final(status)) {
      // The actual C-arc: where the segment's contacts hold in the actual
      // geometry. With several (an edge against an edge) the actual edges
      // are not parallel, and the actual C-item is the nearest of their
      // C-faces: the distance is the smallest |residual|.
      bool active = false;
      double tracking = fast::kInfinity;
      for (const fast::Contact& c : seg.contacts) {
        const double r = std::abs(actual_residual(contacts[find(c)], c_a));
        active = active || r <= tolerance;
        tracking = std::min(tracking, r);
      }
      rec.arc_cycle(active, tracking);
    }
    // Soundness of every estimate that changed: the actual contact vertex in
    // the reduced region of the latest observation, the actual β in R_β.
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const fast::ContactEstimator* e = controller.estimator(contacts[i].contact);
      if (e == nullptr || e->observations() == seen[i]) continue;
      seen[i] = e->observations();
      rec.observation();
      // The ground truth is the actual contact configuration nearest c_a
      // (c_a itself penetrates by the simulation's error): its actual
      // vertex lies on the actual edge.
      const fast::RealizedContact real =
          fast::realize_contact_near(nominal, actual, contacts[i].contact, c_a);
      const fast::Vec2 vertex = real.ok ? real.vertex_W : actual_vertex_W(contacts[i], c_a);
      const bool vertex_out = fast::contains(e->region(), vertex) == fast::Membership::outside;
      const bool beta_out = !e->beta_range().outer.contains(contacts[i].beta);
      if (vertex_out || beta_out) {
        rec.soundness_failure();
        if (out.metrics.first_unsound.empty()) {
          std::ostringstream why;
          why << fast::label(contacts[i].contact) << " at t = " << t << " (segment " << cmd.segment
              << "): " << (vertex_out ? "the actual vertex is outside the reduced region" : "")
              << (vertex_out && beta_out ? " and " : "")
              << (beta_out ? "the actual beta is outside R_beta" : "")
              << "; residual of c_a from the actual C-face " << actual_residual(contacts[i], c_a);
          out.metrics.first_unsound = why.str();
        }
      }
    }
    if (options.trace)
      out.trace.push_back(
          {t, c_a, cmd.segment, cmd.loaded, force_error, f_m, cmd.desired, cmd.velocity});
    if (is_final(status)) break;
    world.command(cmd.velocity);
    world.advance(options.period);
    t += options.period;
  }
  const std::string first_unsound = std::move(out.metrics.first_unsound);
  out.metrics = rec.finish(status, t, co.time_limit);
  out.metrics.first_unsound = first_unsound;
  out.metrics.final_segment = controller.segment();
  out.metrics.final_configuration = world.configuration();
  return out;
}

}  // namespace gur::motion
