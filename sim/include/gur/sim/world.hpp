// gur::sim — the world a compliant motion is executed in: a MuJoCo model of
// an *actual* task (fast::draw_actual_task), A driven as a generalized
// damper. docs/execution.md, "The world", says what is modelled and why.
//
// This header is MuJoCo-free (pimpl); MuJoCo's headers are included by
// sim/src/*.cpp only.
//
// The model. Every polygon is split into convex pieces
// (gur::exact::convex_pieces); each piece is a prism extruded along z from
// −thickness/2 to +thickness/2: a box where the piece is a rectangle, a
// convex mesh of its 2n corners otherwise. The static polygons B_k are
// geoms of the world body, in {W}. A's pieces are geoms of one body whose
// frame is {T}; the body sits on three joints in this order: slide x, slide
// y (world axes), hinge about +z through {T}'s origin, so qpos = (x, y, φ)
// is the configuration c of SPEC §1 (φ counter-clockwise about +z). Lengths
// are the task's units; time is in seconds; mass in the options' unit.
// Gravity is off. Three velocity actuators (gains kv, kv, kv_phi) make A a
// generalized damper: the force on A is kv·(v_cmd − v) per axis, integrated
// implicitly (integrator="implicit").
//
// Time and data. step() is mj_step1 (kinematics and collision at the
// current configuration c_k), the commanded velocity into ctrl, mj_step2
// (the constraint forces at c_k under that command, then the integration to
// c_{k+1}). After step(): configuration() is c_{k+1}; reaction(),
// contacts() and contact_count() are those computed during the step, at
// contact_configuration() = c_k: the wrench that acted over [t_k, t_{k+1}]
// (what a force sensor sampled with the configuration would read, one step
// of lag, which is inherent: a contact force is an acceleration-level
// quantity that depends on the command of the step).
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/wrench.hpp"

namespace gur::sim {

/// Settings of the model. Lengths in the task's units, time in seconds.
/// The defaults are the measured millimetre-scale settings of
/// docs/execution.md ("The world").
struct WorldOptions {
  double timestep = 1e-4;   ///< s
  double timeconst = 5e-4;  ///< solref time constant, s (≥ 2·timestep, MuJoCo's refsafe)
  double dampratio = 1.0;   ///< solref damping ratio
  double solimp_dmin = 0.99;
  double solimp_dmax = 0.999;
  /// solimp width, a length: the penetration over which the impedance goes
  /// from dmin to dmax. ≤ 0: 2·10⁻⁴ × the task's smallest positive ε (the
  /// default task: 1e-5 mm), or 10⁻⁶ × the task's size when every ε is 0.
  double solimp_width = 0.0;
  double mu = 0.3;      ///< Coulomb friction coefficient (every contact)
  double kv = 50.0;     ///< damper gain on x and y: force per (length/s)
  double kv_phi = 0.0;  ///< damper gain on φ: torque per (rad/s); ≤ 0: kv·L², L = A's radius
  double mass = 0.1;    ///< A's mass; the inertia is A's polygon's, uniform density
  /// Where A's centre of mass is: at the origin of {T} (true: the robot
  /// holding A is modelled as driving its reference point, and the inertia
  /// does not couple translation into rotation), or at the polygon's centroid.
  bool mass_at_reference = true;
  double thickness = 10.0;    ///< extrusion along z
  int noslip_iterations = 5;  ///< MuJoCo's noslip solver (friction without creep)
  bool multiccd = true;       ///< several contact points per convex–convex pair
  /// MuJoCo's convex collision (MPR) tolerance and iteration limit.
  double mpr_tolerance = 1e-10;
  int mpr_iterations = 500;
  /// Contact detection margin, a length: pairs closer than it are detected,
  /// and become active constraints only when they touch (gap = margin).
  double margin = 0.0;
  /// Friction cone: elliptic (true) or pyramidal; MuJoCo's impratio.
  bool elliptic_cone = true;
  double impratio = 1.0;
};

/// The contact reaction on A: force (fx, fy) in {W} and torque tau about +z
/// at A's reference point (the origin of {T}).
/// (The controller's type: the world reports what the controller reads.)
using Wrench = motion::Wrench;

/// Which polygon and convex piece a geom of the model is.
struct GeomOwner {
  bool moving = false;       ///< A (else static polygon `object`)
  std::uint32_t object = 0;  ///< index of B_k (0 for A)
  std::uint32_t piece = 0;   ///< index of the convex piece in the polygon's partition
};

/// One MuJoCo contact between A and a static piece.
struct ContactPoint {
  fast::Vec2 point;   ///< contact point in {W} (x, y; the z of MuJoCo's point is dropped)
  double z = 0.0;     ///< its z
  fast::Vec2 normal;  ///< unit normal in {W} pointing from the static piece into A (xy part)
  double dist = 0.0;  ///< MuJoCo's signed distance (negative: penetration)
  fast::Vec2 force;   ///< the contact force on A in {W} (xy part)
  double tau = 0.0;   ///< its torque about +z at A's reference point
  GeomOwner a;        ///< A's piece
  GeomOwner b;        ///< the static piece
};

/// How the model represents one convex piece (for tests and debugging).
struct PieceGeom {
  GeomOwner owner;
  bool box = false;                 ///< a box (rectangle) or a convex mesh prism
  std::vector<fast::Vec2> polygon;  ///< the piece's vertices, in its polygon's frame
};

enum class WorldStatus : std::uint8_t {
  ok,
  invalid_options,  ///< a non-finite or out-of-range option
  invalid_task,     ///< a polygon that is not simple or not counter-clockwise
  mujoco_error,     ///< MuJoCo refused the model (message quotes it)
};
const char* to_string(WorldStatus s) noexcept;

class World;

struct Created {
  std::unique_ptr<World> world;  ///< null unless status == ok
  WorldStatus status = WorldStatus::ok;
  std::string message;
};

class World {
 public:
  /// The model of `actual` (A at `start`, at rest, command 0).
  static Created create(const fast::Task& actual, const fast::Config& start,
                        const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The commanded velocity (ẋ, ẏ, φ̇) of the generalized damper, used
  /// from the next step() on.
  void set_velocity(const fast::Config& v) noexcept;
  /// One physics step (see the header comment).
  void step() noexcept;
  /// A's actual configuration c_a now (after the last step).
  fast::Config configuration() const noexcept;
  /// A's velocity now.
  fast::Config velocity() const noexcept;
  /// The configuration at which the last step's contacts and reaction were
  /// computed (the start of the last step; the start configuration before
  /// any step).
  fast::Config contact_configuration() const noexcept;
  /// The contact reaction on A during the last step, summed at A's
  /// reference point in {W} (mj_contactForce per contact, rotated from the
  /// contact frame into {W}). Zero before the first step.
  Wrench reaction() const noexcept;
  /// The mean of reaction() over the steps since the last reset_average()
  /// (or creation): what a force sensor that low-passes over a control
  /// cycle reads. Under sliding friction MuJoCo's contact chatters (the
  /// contact opens and closes every few steps, docs/execution.md); the
  /// per-step reaction then swings between 0 and ~3× its mean, while the
  /// mean over a millisecond is the Coulomb reaction.
  Wrench average_reaction() const noexcept;
  /// Steps counted in average_reaction(), and how many of them had contact.
  int average_steps() const noexcept;
  int average_contact_steps() const noexcept;
  void reset_average() noexcept;
  /// The same wrench read from A's joint constraint forces (qfrc_constraint
  /// of x, y, φ): equal up to rounding, a cross-check.
  Wrench joint_reaction() const noexcept;
  /// Simulated time, s.
  double time() const noexcept;
  /// Number of contacts of the last step, and the contacts themselves.
  int contact_count() const noexcept;
  const std::vector<ContactPoint>& contacts() const noexcept;
  /// The largest penetration MuJoCo reports in the last step (max of
  /// −dist, 0 without contacts).
  double mujoco_penetration() const noexcept;

  /// The generated MJCF.
  const std::string& model_xml() const noexcept;
  /// The pieces the model was built from, in geom order of each polygon.
  const std::vector<PieceGeom>& pieces() const noexcept;
  /// The options with the automatic values resolved (solimp_width, kv_phi).
  const WorldOptions& options() const noexcept;

  /// The corners of every geom in {W} from the compiled model and the
  /// current state (box corners, mesh vertices; z dropped, duplicates kept),
  /// grouped per geom with its owner: what MuJoCo collides.
  struct CompiledGeom {
    GeomOwner owner;
    bool box = false;
    std::vector<fast::Vec2>
        corners;  ///< in {W}: 4 for a box (z = +½ face), the mesh's vertices (z > 0)
    double z_min = 0.0, z_max = 0.0;
  };
  std::vector<CompiledGeom> compiled_geoms() const;

  struct Impl;

 private:
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace gur::sim
