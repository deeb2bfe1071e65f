// The MuJoCo world of an actual task (gur/sim/world.hpp).
#include "gur/sim/world.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <utility>

#include "gur/exact/convex_pieces.hpp"

namespace gur::sim {

namespace {

// Shortest text that reads back as the same double.
std::string num(double v) {
  char buf[64];
  if (v == std::trunc(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

struct Mass {
  double area = 0.0;
  fast::Vec2 centroid;
  double j_centroid = 0.0;  // polar second moment of area about the centroid
};

// Area, centroid and polar moment of a CCW simple polygon (Green's theorem).
Mass polygon_mass(const std::vector<fast::Vec2>& p) {
  double a2 = 0.0, cx = 0.0, cy = 0.0, j = 0.0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const fast::Vec2 u = p[i];
    const fast::Vec2 v = p[(i + 1) % n];
    const double c = u.x * v.y - v.x * u.y;
    a2 += c;
    cx += (u.x + v.x) * c;
    cy += (u.y + v.y) * c;
    j += c * (u.x * u.x + u.x * v.x + v.x * v.x + u.y * u.y + u.y * v.y + v.y * v.y);
  }
  Mass m;
  m.area = 0.5 * a2;
  m.centroid = {cx / (3.0 * a2), cy / (3.0 * a2)};
  const double j_origin = j / 12.0;
  m.j_centroid = j_origin - m.area * (m.centroid.x * m.centroid.x + m.centroid.y * m.centroid.y);
  return m;
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

const char* to_string(WorldStatus s) noexcept {
  switch (s) {
    case WorldStatus::ok:
      return "ok";
    case WorldStatus::invalid_options:
      return "invalid_options";
    case WorldStatus::invalid_task:
      return "invalid_task";
    case WorldStatus::mujoco_error:
      return "mujoco_error";
  }
  return "unknown";
}

struct World::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::string xml;
  WorldOptions opt;
  std::vector<PieceGeom> pieces;
  std::vector<GeomOwner> geom_owner;  // per MuJoCo geom id
  std::vector<bool> geom_is_piece;
  int body_a = -1;
  int qadr[3] = {0, 1, 2};
  int dadr[3] = {0, 1, 2};
  double cmd[3] = {0.0, 0.0, 0.0};
  fast::Config contact_c;
  Wrench reaction;
  std::vector<ContactPoint> contacts;
  double penetration = 0.0;
  Wrench sum;
  int steps = 0, contact_steps = 0;

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

namespace {

// The MJCF of the task (and the pieces, in geom order).
struct Built {
  std::string xml;
  std::vector<PieceGeom> pieces;
  std::string error;
};

Built build_xml(const fast::Task& task, const fast::Config& start, const WorldOptions& o) {
  Built out;
  std::ostringstream assets, world, body;
  const double hz = 0.5 * o.thickness;
  int mesh_count = 0;
  auto add_polygon = [&](const fast::Polygon& poly, bool moving, std::uint32_t object,
                         std::ostringstream& into) -> bool {
    const auto part = exact::convex_pieces(poly.vertices);
    if (part.status != exact::PartitionStatus::ok) {
      out.error = std::string(moving ? "moving" : "static[" + std::to_string(object) + "]") + ": " +
                  part.message;
      return false;
    }
    for (std::size_t i = 0; i < part.pieces.size(); ++i) {
      const auto& piece = part.pieces[i];
      PieceGeom g;
      g.owner = {moving, object, static_cast<std::uint32_t>(i)};
      g.polygon = piece.vertices;
      const std::string name =
          std::string(moving ? "A" : "B" + std::to_string(object)) + "_p" + std::to_string(i);
      const auto rect = exact::as_rectangle(piece.vertices);
      if (rect) {
        g.box = true;
        double hu = rect->half_u, hv = rect->half_v;
        std::string quat;
        if (rect->axis_aligned) {
          // Axis-aligned: no rotation at all (an exact box), sizes along x, y.
          if (rect->cos_theta == 0.0) std::swap(hu, hv);
          quat = "1 0 0 0";
        } else {
          const double th = std::atan2(rect->sin_theta, rect->cos_theta);
          quat = num(std::cos(0.5 * th)) + " 0 0 " + num(std::sin(0.5 * th));
        }
        into << "    <geom name=\"" << name << "\" type=\"box\" pos=\"" << num(rect->center.x)
             << ' ' << num(rect->center.y) << " 0\" size=\"" << num(hu) << ' ' << num(hv) << ' '
             << num(hz) << "\" quat=\"" << quat << "\"/>\n";
      } else {
        const std::string mesh = "m" + std::to_string(mesh_count++);
        assets << "    <mesh name=\"" << mesh << "\" vertex=\"";
        for (const auto& v : piece.vertices) {
          assets << num(v.x) << ' ' << num(v.y) << ' ' << num(-hz) << ' ' << num(v.x) << ' '
                 << num(v.y) << ' ' << num(hz) << ' ';
        }
        assets << "\"/>\n";
        into << "    <geom name=\"" << name << "\" type=\"mesh\" mesh=\"" << mesh << "\"/>\n";
      }
      out.pieces.push_back(std::move(g));
    }
    return true;
  };

  for (std::size_t k = 0; k < task.statics.size(); ++k) {
    if (!add_polygon(task.statics[k], false, static_cast<std::uint32_t>(k), world)) return out;
  }
  if (!add_polygon(task.moving, true, 0, body)) return out;

  const Mass mass = polygon_mass(task.moving.vertices);
  const double izz = std::max(o.mass * mass.j_centroid / mass.area, 1e-12);
  const fast::Vec2 com = o.mass_at_reference ? fast::Vec2{0.0, 0.0} : mass.centroid;

  std::ostringstream x;
  x << "<mujoco model=\"gur " << task.name << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"false\"/>\n"
    << "  <option timestep=\"" << num(o.timestep) << "\" mpr_tolerance=\"" << num(o.mpr_tolerance)
    << "\" mpr_iterations=\"" << o.mpr_iterations
    << "\" gravity=\"0 0 0\" integrator=\"implicit\" cone=\""
    << (o.elliptic_cone ? "elliptic" : "pyramidal") << "\" impratio=\"" << num(o.impratio)
    << "\" noslip_iterations=\"" << o.noslip_iterations << "\">\n"
    << "    <flag multiccd=\"" << (o.multiccd ? "enable" : "disable") << "\"/>\n"
    << "  </option>\n"
    << "  <default>\n"
    << "    <geom condim=\"3\" friction=\"" << num(o.mu) << " 0 0\" solref=\"" << num(o.timeconst)
    << ' ' << num(o.dampratio) << "\" solimp=\"" << num(o.solimp_dmin) << ' ' << num(o.solimp_dmax)
    << ' ' << num(o.solimp_width) << " 0.5 2\" margin=\"" << num(o.margin) << "\" gap=\""
    << num(o.margin) << "\"/>\n"
    << "  </default>\n"
    << "  <asset>\n"
    << assets.str() << "  </asset>\n"
    << "  <worldbody>\n"
    << world.str() << "    <body name=\"A\" pos=\"0 0 0\">\n"
    << "      <joint name=\"x\" type=\"slide\" axis=\"1 0 0\" pos=\"0 0 0\"/>\n"
    << "      <joint name=\"y\" type=\"slide\" axis=\"0 1 0\" pos=\"0 0 0\"/>\n"
    << "      <joint name=\"phi\" type=\"hinge\" axis=\"0 0 1\" pos=\"0 0 0\"/>\n"
    << "      <inertial pos=\"" << num(com.x) << ' ' << num(com.y) << " 0\" mass=\"" << num(o.mass)
    << "\" diaginertia=\"" << num(izz) << ' ' << num(izz) << ' ' << num(izz) << "\"/>\n";
  // A's geoms, indented one more level.
  std::istringstream lines(body.str());
  for (std::string line; std::getline(lines, line);) x << "  " << line << '\n';
  x << "    </body>\n"
    << "  </worldbody>\n"
    << "  <actuator>\n"
    << "    <velocity name=\"vx\" joint=\"x\" kv=\"" << num(o.kv) << "\" ctrllimited=\"false\"/>\n"
    << "    <velocity name=\"vy\" joint=\"y\" kv=\"" << num(o.kv) << "\" ctrllimited=\"false\"/>\n"
    << "    <velocity name=\"vphi\" joint=\"phi\" kv=\"" << num(o.kv_phi)
    << "\" ctrllimited=\"false\"/>\n"
    << "  </actuator>\n"
    << "  <!-- start: " << num(start.x) << ' ' << num(start.y) << ' ' << num(start.phi) << " -->\n"
    << "</mujoco>\n";
  out.xml = x.str();
  return out;
}

double smallest_positive_eps(const fast::Task& t) {
  double e = std::numeric_limits<double>::infinity();
  auto scan = [&](const fast::Polygon& p) {
    for (double v : p.eps)
      if (v > 0.0) e = std::min(e, v);
  };
  scan(t.moving);
  for (const auto& b : t.statics) scan(b);
  return e;
}

double task_size(const fast::Task& t) {
  double s = 0.0;
  auto scan = [&](const fast::Polygon& p) {
    for (const auto& v : p.vertices) s = std::max({s, std::fabs(v.x), std::fabs(v.y)});
  };
  scan(t.moving);
  for (const auto& b : t.statics) scan(b);
  return s;
}

double radius(const fast::Polygon& p) {
  double r = 0.0;
  for (const auto& v : p.vertices) r = std::max(r, std::hypot(v.x, v.y));
  return r;
}

}  // namespace

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::~World() = default;

Created World::create(const fast::Task& actual, const fast::Config& start,
                      const WorldOptions& options) {
  Created out;
  WorldOptions o = options;
  if (o.solimp_width <= 0.0) {
    const double e = smallest_positive_eps(actual);
    o.solimp_width = std::isfinite(e) ? 2e-4 * e : 1e-6 * std::max(task_size(actual), 1.0);
  }
  if (o.kv_phi <= 0.0) {
    const double l = radius(actual.moving);
    o.kv_phi = o.kv * std::max(l * l, 1e-12);
  }
  const bool ok = finite_positive(o.timestep) && finite_positive(o.timeconst) &&
                  o.timeconst >= 2.0 * o.timestep && finite_positive(o.dampratio) &&
                  std::isfinite(o.solimp_dmin) && std::isfinite(o.solimp_dmax) &&
                  0.0 < o.solimp_dmin && o.solimp_dmin <= o.solimp_dmax && o.solimp_dmax < 1.0 &&
                  finite_positive(o.solimp_width) && std::isfinite(o.mu) && o.mu >= 0.0 &&
                  finite_positive(o.kv) && finite_positive(o.kv_phi) && finite_positive(o.mass) &&
                  finite_positive(o.thickness) && o.noslip_iterations >= 0 &&
                  finite_positive(o.mpr_tolerance) && o.mpr_iterations > 0 &&
                  std::isfinite(o.margin) && o.margin >= 0.0 && finite_positive(o.impratio) &&
                  std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.phi);
  if (!ok) {
    out.status = WorldStatus::invalid_options;
    out.message =
        "world options: every value must be finite and positive (mu ≥ 0), timeconst ≥ "
        "2·timestep, 0 < solimp_dmin ≤ solimp_dmax < 1, and the start finite";
    return out;
  }
  Built built = build_xml(actual, start, o);
  if (!built.error.empty()) {
    out.status = WorldStatus::invalid_task;
    out.message = built.error;
    return out;
  }

  auto impl = std::make_unique<Impl>();
  impl->xml = std::move(built.xml);
  impl->pieces = std::move(built.pieces);
  impl->opt = o;

  // Load from memory: a one-file virtual file system (mjVFS is ~2 MB: heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* fname = "gur_world.xml";
  const int size = static_cast<int>(impl->xml.size());
  if (mj_makeEmptyFileVFS(vfs.get(), fname, size) != 0) {
    out.status = WorldStatus::mujoco_error;
    out.message = "MuJoCo: could not make the in-memory model file";
    return out;
  }
  const int idx = mj_findFileVFS(vfs.get(), fname);
  std::memcpy(vfs->filedata[idx], impl->xml.data(), impl->xml.size());
  char err[1024] = {0};
  impl->m = mj_loadXML(fname, vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  if (!impl->m) {
    out.status = WorldStatus::mujoco_error;
    out.message = std::string("MuJoCo: ") + err;
    return out;
  }
  impl->d = mj_makeData(impl->m);
  mjModel* m = impl->m;

  // Map geoms to pieces: statics first (world body), then A's, in order.
  impl->geom_owner.assign(m->ngeom, GeomOwner{});
  impl->geom_is_piece.assign(m->ngeom, false);
  for (std::size_t i = 0; i < impl->pieces.size(); ++i) {
    const auto& g = impl->pieces[i];
    const std::string name =
        std::string(g.owner.moving ? "A" : "B" + std::to_string(g.owner.object)) + "_p" +
        std::to_string(g.owner.piece);
    const int id = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    if (id >= 0) {
      impl->geom_owner[id] = g.owner;
      impl->geom_is_piece[id] = true;
    }
  }
  impl->body_a = mj_name2id(m, mjOBJ_BODY, "A");
  const char* joints[3] = {"x", "y", "phi"};
  for (int i = 0; i < 3; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, joints[i]);
    impl->qadr[i] = m->jnt_qposadr[j];
    impl->dadr[i] = m->jnt_dofadr[j];
  }
  mjData* d = impl->d;
  d->qpos[impl->qadr[0]] = start.x;
  d->qpos[impl->qadr[1]] = start.y;
  d->qpos[impl->qadr[2]] = start.phi;
  mj_forward(m, d);
  impl->contact_c = start;
  out.world = std::unique_ptr<World>(new World(std::move(impl)));
  return out;
}

void World::set_velocity(const fast::Config& v) noexcept {
  impl_->cmd[0] = v.x;
  impl_->cmd[1] = v.y;
  impl_->cmd[2] = v.phi;
}

void World::step() noexcept {
  Impl& s = *impl_;
  const mjModel* m = s.m;
  mjData* d = s.d;
  mj_step1(m, d);
  s.contact_c = {d->qpos[s.qadr[0]], d->qpos[s.qadr[1]], d->qpos[s.qadr[2]]};
  for (int i = 0; i < 3; ++i) d->ctrl[i] = s.cmd[i];
  mj_step2(m, d);

  // The contact forces of the step (computed at contact_c).
  s.contacts.clear();
  s.reaction = {};
  s.penetration = 0.0;
  const fast::Vec2 ref{s.contact_c.x, s.contact_c.y};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int g1 = c.geom1, g2 = c.geom2;
    const bool a1 = m->geom_bodyid[g1] == s.body_a;
    const bool a2 = m->geom_bodyid[g2] == s.body_a;
    if (a1 == a2) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    // The contact frame's rows are the normal (from geom1 to geom2) and two
    // tangents; f is the force geom1 exerts on geom2, in that frame.
    double fw[3];
    for (int k = 0; k < 3; ++k)
      fw[k] = f[0] * c.frame[k] + f[1] * c.frame[3 + k] + f[2] * c.frame[6 + k];
    const double sign = a2 ? 1.0 : -1.0;  // force on A
    ContactPoint p;
    p.point = {c.pos[0], c.pos[1]};
    p.z = c.pos[2];
    p.normal = {sign * c.frame[0], sign * c.frame[1]};
    p.dist = c.dist;
    p.force = {sign * fw[0], sign * fw[1]};
    p.tau = fast::cross(p.point - ref, p.force);
    p.a = s.geom_owner[a1 ? g1 : g2];
    p.b = s.geom_owner[a1 ? g2 : g1];
    s.reaction.fx += p.force.x;
    s.reaction.fy += p.force.y;
    s.reaction.tau += p.tau;
    s.penetration = std::max(s.penetration, -c.dist);
    s.contacts.push_back(p);
  }
  s.sum.fx += s.reaction.fx;
  s.sum.fy += s.reaction.fy;
  s.sum.tau += s.reaction.tau;
  ++s.steps;
  if (!s.contacts.empty()) ++s.contact_steps;
}

Wrench World::average_reaction() const noexcept {
  const Impl& s = *impl_;
  if (s.steps == 0) return {};
  const double n = s.steps;
  return {s.sum.fx / n, s.sum.fy / n, s.sum.tau / n};
}
int World::average_steps() const noexcept { return impl_->steps; }
int World::average_contact_steps() const noexcept { return impl_->contact_steps; }
void World::reset_average() noexcept {
  impl_->sum = {};
  impl_->steps = 0;
  impl_->contact_steps = 0;
}

fast::Config World::configuration() const noexcept {
  const mjData* d = impl_->d;
  return {d->qpos[impl_->qadr[0]], d->qpos[impl_->qadr[1]], d->qpos[impl_->qadr[2]]};
}

fast::Config World::velocity() const noexcept {
  const mjData* d = impl_->d;
  return {d->qvel[impl_->dadr[0]], d->qvel[impl_->dadr[1]], d->qvel[impl_->dadr[2]]};
}

fast::Config World::contact_configuration() const noexcept { return impl_->contact_c; }
Wrench World::reaction() const noexcept { return impl_->reaction; }

Wrench World::joint_reaction() const noexcept {
  const mjData* d = impl_->d;
  return {d->qfrc_constraint[impl_->dadr[0]], d->qfrc_constraint[impl_->dadr[1]],
          d->qfrc_constraint[impl_->dadr[2]]};
}

double World::time() const noexcept { return impl_->d->time; }
int World::contact_count() const noexcept { return static_cast<int>(impl_->contacts.size()); }
const std::vector<ContactPoint>& World::contacts() const noexcept { return impl_->contacts; }
double World::mujoco_penetration() const noexcept { return impl_->penetration; }
const std::string& World::model_xml() const noexcept { return impl_->xml; }
const std::vector<PieceGeom>& World::pieces() const noexcept { return impl_->pieces; }
const WorldOptions& World::options() const noexcept { return impl_->opt; }

std::vector<World::CompiledGeom> World::compiled_geoms() const {
  const mjModel* m = impl_->m;
  const mjData* d = impl_->d;
  std::vector<CompiledGeom> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!impl_->geom_is_piece[g]) continue;
    CompiledGeom cg;
    cg.owner = impl_->geom_owner[g];
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* r = d->geom_xmat + 9 * g;
    auto place = [&](double lx, double ly, double lz, double& wz) -> fast::Vec2 {
      wz = p[2] + r[6] * lx + r[7] * ly + r[8] * lz;
      return {p[0] + r[0] * lx + r[1] * ly + r[2] * lz, p[1] + r[3] * lx + r[4] * ly + r[5] * lz};
    };
    cg.z_min = std::numeric_limits<double>::infinity();
    cg.z_max = -cg.z_min;
    if (m->geom_type[g] == mjGEOM_BOX) {
      cg.box = true;
      const mjtNum* s = m->geom_size + 3 * g;
      const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        double wz = 0.0;
        cg.corners.push_back(place(sx[k] * s[0], sy[k] * s[1], s[2], wz));
        cg.z_max = std::max(cg.z_max, wz);
        place(sx[k] * s[0], sy[k] * s[1], -s[2], wz);
        cg.z_min = std::min(cg.z_min, wz);
      }
    } else if (m->geom_type[g] == mjGEOM_MESH) {
      const int mesh = m->geom_dataid[g];
      const int adr = m->mesh_vertadr[mesh];
      const int n = m->mesh_vertnum[mesh];
      for (int k = 0; k < n; ++k) {
        const float* v = m->mesh_vert + 3 * (adr + k);
        double wz = 0.0;
        const fast::Vec2 w = place(v[0], v[1], v[2], wz);
        cg.z_min = std::min(cg.z_min, wz);
        cg.z_max = std::max(cg.z_max, wz);
        if (wz > 0.0) cg.corners.push_back(w);
      }
    }
    out.push_back(std::move(cg));
  }
  return out;
}

}  // namespace gur::sim
