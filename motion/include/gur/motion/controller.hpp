// The compliant-motion controller of SPEC §7: generalized damping along a
// C-path, with the on-line uncertainty reduction of the paper switched on or
// off (docs/execution.md, "The controller").
//
// Per control cycle, step() takes the observed configuration c_o, the
// measured reaction wrench F_m on A (at A's reference point, in {W}) and the
// time, and returns the velocity command
//     v = s·v_t + v_f,   v_f = K·PID(F_d − F_m),   K = −diag(k_x, k_y, k_φ)
// (K's sign made explicit: F_m is the reaction *on A*, which grows when A
// moves against it, so a reaction below the desired one must drive A towards
// the contact; with K positive the loop would push A away). What a cycle
// does, in order:
//   1. refuses a non-finite input (invalid_input) and stops on |F_m| > F_max
//      (force_exceeded) or t − t₀ > the time limit (timeout);
//   2. classifies, with the sensing tolerance, the basic contacts the plan
//      makes possible here — the current segment's, the contacts of the
//      C-edge it ends at, and the next segment's — with
//      ContactIdentifier::region_verdict() — identification's first test,
//      V_v ∩ E(0), sound and a tenth of the full classify() — never the
//      whole task, and each only when
//      a decision of this cycle needs it (an ending contact only once the
//      wrench says it may bear load);
//   3. with estimation on, feeds every contact of the current C-arc that is
//      compatible with c_o — the contact of a C-item with one basic
//      contact; where several hold together only with observe_shared_faces — away from both ends of
//      the arc (by 2·max ε + δ_p + L·δ_φ: near a C-edge of the plan the contacts of this arc and of
//      its neighbour are at the same place within the tolerances, and the wrench cannot tell which
//      one holds), and bears load (A is loaded, |F_m| ≥ the contact threshold, and for several
//      contacts holding together the centre of pressure of F_m is at this one) to its estimator
//      (observe(c_o));
//   4. decides the segment: a free segment ends when A is loaded and one of
//      the next segment's contacts is compatible; a C-arc ends when a
//      contact of the C-edge it ends at, or of the next segment, is
//      compatible and carries load (F_m lies outside the current contacts'
//      friction cones and has a component along its normal; an ending
//      contact on the current contacts' own line adds no load, and ends the
//      arc at n_g once it is compatible), or when every
//      current contact is excluded and a next one is compatible (the
//      contact that ended the arc was lost, e.g. the peg dropped over the
//      hole's edge), or — sooner — when A has been unloaded for loss_cycles
//      cycles while an ending contact is possible. The last segment ends in goal_reached the same
//      way, or within the goal tolerance of its n_g. A loaded A with no planned contact compatible
//      stops in unplanned_contact; a free segment or C-arc that overshoots its n_g by more than the
//      overshoot allowance stops in missed_transition;
//   5. v_t (plus a pull of φ back to the segment's orientation at the
//      current progress, orientation_gain): free segment: the unit
//      direction n_i → n_g in (x, y, L·φ); C-arc:
//      the tangent of the C-arc over the segment's C-item (CArcEstimator:
//      the nominal C-arc with estimation off — the estimators are then never
//      fed — the modified C-arc (34) with it); a translation over a C-item
//      whose bounding C-edges the plan does not name uses the (modified)
//      C-face's direction, signed towards n_g;
//   6. F_d: f_d split over the segment's basic contacts, each along its
//      (nominal or modified) C-face normal n, tilted against the sliding of
//      its contact point by the friction angle (n − μ·ŝ), as a wrench at the
//      (nominal or estimated) contact point; 0 in a free segment. Where
//      several basic contacts hold together (an edge against an edge) any
//      split of f_d between them is an equilibrium: F_d's torque is then the
//      measured one clamped to the range the contacts can produce (f_d all
//      on one or all on the other), so the torque is not forced;
//   7. v_f from the PID of the error F_d − F_m (components f_x, f_y, τ/L),
//      integrator and derivative reset at every segment switch.
//
// Real-time rules (as float/): step() is noexcept, allocates nothing
// (tests/motion counts), is deterministic; create() validates and may
// allocate, and reports failures as typed errors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gur/fast/estimator.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/identify.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/plan.hpp"
#include "gur/motion/wrench.hpp"

namespace gur::motion {

/// The controller's parameters (units: the task's length unit ℓ, seconds,
/// the simulator's force unit F).
struct ControllerOptions {
  /// On-line uncertainty reduction (the paper) on or off; all else identical.
  bool estimation = true;
  /// The sensing tolerance of the readings (SPEC §6).
  fast::SensingTolerance sensing;
  /// L: one radian counts as L in path lengths and in v_t (0: the task's
  /// characteristic length).
  double length = 0.0;
  /// s: the path speed, ℓ/s along (x, y, L·φ).
  double speed = 2.0;
  /// f_d: the desired normal reaction in contact, F.
  double force = 2.0;
  /// μ: the friction coefficient F_d accounts for.
  double mu = 0.3;
  /// F_max: the largest |F_m| (force part) tolerated, F.
  double force_max = 50.0;
  /// |F_m| at or above which A counts as loaded (in contact), F.
  double contact_force = 0.2;
  /// PID on the wrench error (dimensionless gains per component: kp, ki in
  /// 1/s, kd in s).
  double kp = 3.0;
  double ki = 30.0;
  double kd = 0.0;
  /// The accommodation gains k_x, k_y (ℓ/s per F) and k_φ (rad/s per F,
  /// applied to τ/L); K = −diag(k_x, k_y, k_φ). k_φ = 0: k_y/L, which gives
  /// the rotation the same loop gain as the translation when the robot's
  /// rotational damping is kv·L² (gur::sim's default). Stability against a
  /// stiff contact: a velocity v into it makes a reaction kv·v at once, so
  /// the proportional loop gain per cycle is kv·k·kp, which must stay below
  /// 1 (the defaults: 5·0.05·3 = 0.75 with gur execute's kv = 5).
  double kx = 0.05;
  double ky = 0.05;
  double kphi = 0.0;
  /// The goal is reached within this distance of the last n_g in (x, y, L·φ).
  double goal_tolerance = 0.15;
  /// How far past its n_g (along n_i → n_g, in (x, y, L·φ)) a segment may
  /// run before missed_transition.
  double overshoot = 1.0;
  /// Where several basic contacts hold together (an edge against an edge),
  /// which of them bears the load is read from the measured wrench: its
  /// centre of pressure on the line of their contact points, as a fraction
  /// of the distance between the outermost two. A contact is observed only
  /// when the centre of pressure is within this fraction of its point. An
  /// actual edge tilted within its tolerance touches at one end only, and an
  /// observation of a contact that does not hold is unsound; a centre of
  /// pressure between the points is ambiguous (a spread load, or a
  /// simulator that puts one contact's force there) and observes nothing.
  double pressure_tolerance = 0.05;
  /// Whether the contacts of a C-item where several hold together are
  /// observed at all (by the centre-of-pressure rule above). Off by default:
  /// in the MuJoCo world the measured torque put the load at the peg's
  /// corner while the actual gap there was 15–23 µm (6 of 200 default-task
  /// runs unsound, docs/execution.md), so the rule is only as good as the
  /// simulator's (or sensor's) contact localization.
  bool observe_shared_faces = false;
  /// A C-arc also ends when A has been unloaded for this many consecutive
  /// cycles while a contact that ends it is possible: the contact was lost
  /// where the plan expects it to end (the peg passing the hole's edge).
  std::uint32_t loss_cycles = 5;
  /// 1/s: φ is pulled back towards the segment's orientation at the current
  /// progress (φ̇ += gain·(φ_seg − φ_o), part of s·v_t). Pure damping has no
  /// position feedback, and a load at one end of A turns it steadily (the
  /// peg resting on one corner); 0 switches it off.
  double orientation_gain = 5.0;
  /// The time limit from the first step(), s.
  double time_limit = 30.0;
};

/// What a cycle ended in. The names are a contract (gur execute's JSON).
enum class ControlStatus : std::uint8_t {
  running,            ///< on the current segment
  switched,           ///< this cycle moved to the next segment
  goal_reached,       ///< done: the command is zero
  unplanned_contact,  ///< loaded with no planned contact compatible
  missed_transition,  ///< a segment ran past its n_g by more than the allowance
  lost_contact,       ///< every current contact excluded, no next one compatible
  force_exceeded,     ///< |F_m| > F_max
  timeout,            ///< the time limit passed
  invalid_input,      ///< a non-finite configuration, wrench or time, or time going back
};

/// "running", "switched", "goal_reached", "unplanned_contact",
/// "missed_transition", "lost_contact", "force_exceeded", "timeout",
/// "invalid_input".
const char* to_string(ControlStatus s) noexcept;

/// Whether a status ends the execution (everything but running and switched).
constexpr bool is_final(ControlStatus s) noexcept {
  return s != ControlStatus::running && s != ControlStatus::switched;
}

/// One cycle's output.
struct Command {
  ControlStatus status = ControlStatus::running;
  /// The velocity command (ẋ, ẏ, φ̇); zero once the status is final.
  fast::Config velocity;
  /// Its parts: s·v_t and v_f.
  fast::Config tangential;
  fast::Config compliant;
  /// F_d of this cycle (zero in a free segment).
  Wrench desired;
  /// The segment the command is for (after a switch: the new one).
  std::uint32_t segment = 0;
  /// Whether A counted as loaded (|F_m| ≥ contact_force).
  bool loaded = false;
  /// Observations committed to estimators this cycle, and refused ones.
  std::uint32_t observed = 0;
  std::uint32_t refused = 0;
};

/// Why a controller could not be built.
enum class ControllerError : std::uint8_t {
  none,
  invalid_task,     ///< the nominal task is refused
  invalid_options,  ///< a parameter is negative, zero where it must not be, or not finite
  invalid_plan,     ///< no segments, a label outside the task, a carc without contacts, …
  invalid_sensing,  ///< the sensing tolerance is refused
};
const char* to_string(ControllerError e) noexcept;

struct ControllerCreated;

/// The controller of one execution of a plan. Holds the plan's estimators:
/// one per distinct basic contact the plan names.
class Controller {
 public:
  static ControllerCreated create(const fast::Task& nominal, const Plan& plan,
                                  const ControllerOptions& options);

  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  Controller(Controller&&) = delete;
  Controller& operator=(Controller&&) = delete;
  ~Controller();

  /// One control cycle (see the file comment).
  Command step(const fast::Config& c_o, const Wrench& f_m, double t) noexcept;

  /// Back to the first segment with fresh (nominal) estimators.
  void reset() noexcept;

  const Plan& plan() const noexcept;
  const ControllerOptions& options() const noexcept;
  std::uint32_t segment() const noexcept;
  /// The final status once one was returned (running before).
  ControlStatus status() const noexcept;
  /// The estimator of a basic contact the plan names (nullptr otherwise).
  const fast::ContactEstimator* estimator(const fast::Contact& c) const noexcept;
  /// The basic contacts the plan names, in order of first appearance.
  const std::vector<fast::Contact>& contacts() const noexcept;

  struct Impl;

 private:
  explicit Controller(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
  friend struct ControllerCreated;
};

struct ControllerCreated {
  std::unique_ptr<Controller> controller;
  ControllerError error = ControllerError::none;
  std::string message;
  explicit operator bool() const noexcept { return controller != nullptr; }
};

/// F_d's part for one basic contact: f along the C-face normal n (unit, in
/// (x, y)) tilted against the sliding direction of the contact point p (in
/// {W}, A's reference point at `origin`) by the friction coefficient μ, as a
/// wrench at A's reference point: F = f·(n − μ·ŝ), τ = (p − origin) × F,
/// with ŝ the unit component, perpendicular to n, of the contact point's
/// velocity under the motion (ẋ, ẏ, φ̇) = `motion` (no tilt when that
/// component is below 1e-12 of the motion's size).
Wrench desired_wrench(fast::Vec2 n, fast::Vec2 p, fast::Vec2 origin, const fast::Config& motion,
                      double f, double mu) noexcept;

}  // namespace gur::motion
