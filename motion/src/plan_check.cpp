// check_plan: whether a C-path fits a task (plan_check.hpp, docs/plan.md).
#include "gur/motion/plan_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>

#include "gur/fast/cspace.hpp"

namespace gur::motion {

using fast::Config;
using fast::Contact;
using fast::ContactType;
using fast::Polygon;
using fast::Task;
using fast::Vec2;

double task_scale(const Task& task) noexcept {
  double s = 0.0;
  const auto grow = [&](const Polygon& p) {
    for (const Vec2 v : p.vertices) s = std::max({s, std::fabs(v.x), std::fabs(v.y)});
  };
  grow(task.moving);
  for (const Polygon& b : task.statics) grow(b);
  return s > 0.0 && std::isfinite(s) ? s : 1.0;
}

double plan_tolerance(const Task& task, double relative) noexcept {
  return relative * task_scale(task);
}

namespace {

// The parameter of p along a → b, in units of length, and the length.
struct Along {
  double at = 0.0;
  double length = 0.0;
};
Along along(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double len = fast::norm(d);
  if (!(len > 0.0)) return {fast::norm(p - a), 0.0};
  return {fast::dot(p - a, d) / len, len};
}

double segment_distance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double l2 = fast::dot(d, d);
  double t = l2 > 0.0 ? fast::dot(p - a, d) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return fast::norm(p - (a + t * d));
}

// Strictly inside `poly` by more than tol (even-odd rule, then the distance
// to every edge).
bool deep_inside(const std::vector<Vec2>& poly, Vec2 p, double tol) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[j], b = poly[i];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (p.x < x) inside = !inside;
    }
  }
  if (!inside) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (segment_distance(poly[i], poly[(i + 1) % n], p) <= tol) return false;
  }
  return true;
}

// Signed distance of p from the line through a, b (positive on the left).
double side(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double len = fast::norm(d);
  if (!(len > 0.0)) return 0.0;
  return fast::cross(d, p - a) / len;
}

bool crossing(Vec2 p, Vec2 q, Vec2 r, Vec2 s, double tol) {
  const double a = side(r, s, p), b = side(r, s, q);
  const double c = side(p, q, r), d = side(p, q, s);
  return ((a > tol && b < -tol) || (a < -tol && b > tol)) &&
         ((c > tol && d < -tol) || (c < -tol && d > tol));
}

bool overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tol) {
  const auto points_inside = [tol](const std::vector<Vec2>& from, const std::vector<Vec2>& into) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      const Vec2 v = from[i], w = from[(i + 1) % from.size()];
      if (deep_inside(into, v, tol) || deep_inside(into, 0.5 * (v + w), tol)) return true;
    }
    return false;
  };
  if (points_inside(a, b) || points_inside(b, a)) return true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (crossing(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()], tol)) return true;
    }
  }
  return false;
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  // The shortest of %.6g .. %.17g that reads back to v.
  for (int p = 6; p < 17; ++p) {
    char b2[64];
    std::snprintf(b2, sizeof b2, "%.*g", p, v);
    if (std::strtod(b2, nullptr) == v) return b2;
  }
  return buf;
}

// Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a chain of +.
std::string text(const Config& c) {
  std::string s = "(";
  s += num(c.x);
  s += ", ";
  s += num(c.y);
  s += ", ";
  s += num(c.phi);
  s += ')';
  return s;
}

std::string key(const std::string& base, const char* k) {
  std::string s = base;
  s += '.';
  s += k;
  return s;
}
std::string index(const std::string& base, std::size_t i) {
  std::string s = base;
  s += '[';
  s += std::to_string(i);
  s += ']';
  return s;
}

// Why a label does not exist in the task.
std::string out_of_range(const Task& task, const Contact& c) {
  const std::string l = fast::label(c);
  const std::size_t na = task.moving.size();
  const auto what = [](std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::string why;
  if (c.object >= task.statics.size()) {
    why = "static object " + std::to_string(c.object) + " does not exist (the task has " +
          what(task.statics.size(), "static object", "static objects") + ")";
  } else if (c.type == ContactType::B) {
    if (c.vertex >= na) {
      why = "A has " + what(na, "vertex", "vertices");
    } else {
      why = "static[" + std::to_string(c.object) + "] has " +
            what(task.statics[c.object].size(), "edge", "edges");
    }
  } else if (c.edge >= na) {
    why = "A has " + what(na, "edge", "edges");
  } else {
    why = "static[" + std::to_string(c.object) + "] has " +
          what(task.statics[c.object].size(), "vertex", "vertices");
  }
  return "contact " + l + " does not exist in task \"" + task.name + "\": " + why;
}

std::string hold_failure(const Contact& c, const ContactHold& h, double tol) {
  if (std::fabs(h.distance) > tol) {
    return "contact " + fast::label(c) + " does not hold: the configuration is " + num(h.distance) +
           " from its C-face (tolerance " + num(tol) + ")";
  }
  return "contact " + fast::label(c) +
         " does not hold: the configuration is on its C-face line but the contact point lies "
         "beyond the edge";
}

Config lerp(const Config& a, const Config& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.phi + s * (b.phi - a.phi)};
}

double shortest_edge(const Task& task) {
  double m = std::numeric_limits<double>::infinity();
  const auto grow = [&](const Polygon& p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double l = fast::norm(p.vertices[(i + 1) % p.size()] - p.vertices[i]);
      if (l > 0.0) m = std::min(m, l);
    }
  };
  grow(task.moving);
  for (const Polygon& b : task.statics) grow(b);
  return std::isfinite(m) ? m : 1.0;
}

bool same_config(const Config& a, const Config& b) {
  return a == b && std::signbit(a.x) == std::signbit(b.x) &&
         std::signbit(a.y) == std::signbit(b.y) && std::signbit(a.phi) == std::signbit(b.phi);
}

fast::ContactGeometry geometry(const Task& task, const Contact& c) {
  return fast::contact_geometry(fast::contact_features(task, c));
}

struct Checker {
  const Task& task;
  const PlanCheckOptions& o;
  double tol;
  std::vector<Contact> all;  // every basic contact of the task
  std::vector<PlanIssue> issues;

  void issue(std::string path, std::string message) {
    issues.push_back({std::move(path), std::move(message)});
  }

  bool labels_exist(const std::vector<Contact>& cs, const std::string& path) {
    bool ok = true;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (!fast::in_range(task, cs[i])) {
        issue(index(path, i), out_of_range(task, cs[i]));
        ok = false;
      }
    }
    return ok;
  }

  void not_inside(const Config& q, const std::string& path, const char* what) {
    if (overlaps_obstacle(task, q, tol)) {
      issue(path, std::string(what) + " " + text(q) +
                      " is inside the nominal C-obstacle (A overlaps a static object)");
    }
  }

  void free_segment(const Segment& s, const std::string& path) {
    for (const char* k : {"contacts", "edge_from", "edge_to"}) {
      const auto& cs = k[0] == 'c' ? s.contacts : (k[5] == 'f' ? s.edge_from : s.edge_to);
      if (!cs.empty()) issue(key(path, k), "a free segment has no contacts");
    }
    not_inside(s.n_i, key(path, "n_i"), "n_i");
    not_inside(s.n_g, key(path, "n_g"), "n_g");
    const double dx = s.n_g.x - s.n_i.x, dy = s.n_g.y - s.n_i.y;
    const double dphi = s.n_g.phi - s.n_i.phi;
    const double length =
        std::sqrt(dx * dx + dy * dy + (dphi * dphi) * (plan_length * plan_length));
    const double step = 0.25 * shortest_edge(task);
    const double n = std::min(4096.0, std::ceil(length / step));
    const auto steps = static_cast<std::size_t>(std::max(1.0, n));
    for (std::size_t i = 1; i < steps; ++i) {
      const Config q = lerp(s.n_i, s.n_g, static_cast<double>(i) / static_cast<double>(steps));
      if (overlaps_obstacle(task, q, tol)) {
        issue(path, "the free motion passes through the nominal C-obstacle at " + text(q) +
                        " (A overlaps a static object there)");
        return;
      }
    }
  }

  double plan_length = 1.0;

  /// The face at both ends of a carc segment: its contacts hold at n_i and
  /// n_g, outside the nominal C-obstacle.
  bool carc_ends(const Segment& s, const std::string& path) {
    bool ends = true;
    for (const auto& [q, k] : {std::pair{s.n_i, "n_i"}, std::pair{s.n_g, "n_g"}}) {
      for (const Contact& c : s.contacts) {
        const ContactHold h = contact_holds(task, c, q, tol);
        if (!h.holds) {
          issue(key(path, k), hold_failure(c, h, tol) + " at " + k + " " + text(q));
          ends = false;
        }
      }
      if (overlaps_obstacle(task, q, tol)) {
        issue(key(path, k), std::string(k) + " " + text(q) +
                                " is inside the nominal C-obstacle (A overlaps a static object)");
        ends = false;
      }
    }
    return ends;
  }

  // The C-edges that bound the item. A C-edge is the intersection of the
  // C-face with the C-face of a contact of the edge list; where every such
  // C-face is parallel to the item's (coincident C-faces, as along the
  // peg-in-hole's top surface at phi = 0, where the C-edge is a
  // vertex-vertex contact), its position along the face is not checked,
  // only that the C-faces coincide.
  struct CEdgePair {
    std::size_t face = 0, edge = 0;
    fast::CEdge cedge;
  };

  /// The first contact of the face and of the edge list, in that order, that
  /// make a C-edge at n_i's orientation.
  std::optional<CEdgePair> cedge_pair(const Segment& s, const std::vector<Contact>& edge) const {
    for (std::size_t i = 0; i < s.contacts.size(); ++i) {
      for (std::size_t j = 0; j < edge.size(); ++j) {
        const fast::CEdge e =
            fast::cedge(geometry(task, s.contacts[i]), geometry(task, edge[j]), s.n_i.phi);
        if (e.status == fast::CStatus::ok) return CEdgePair{i, j, e};
      }
    }
    return std::nullopt;
  }

  /// The contacts of the face and of the edge list hold at their C-edge
  /// (or, with no C-edge, the edge list's C-faces coincide with the face).
  void cedge_holds(const Segment& s, const std::string& path, const std::vector<Contact>& edge,
                   const char* k, const std::optional<CEdgePair>& pr) {
    if (edge.empty()) return;
    if (!pr) {
      for (std::size_t j = 0; j < edge.size(); ++j) {
        const fast::CFace f = fast::cface(geometry(task, edge[j]), s.n_i.phi);
        const fast::Bounded r = fast::cface_residual(f, s.n_i);
        if (!(std::fabs(r.value) <= tol + r.err)) {
          issue(index(key(path, k), j),
                "contact " + fast::label(edge[j]) + " makes no C-edge with the face " +
                    fast::label(s.contacts[0]) + " at phi = " + num(s.n_i.phi) +
                    " (parallel C-faces that do not coincide)");
        }
      }
      return;
    }
    const Config q{pr->cedge.point.x, pr->cedge.point.y, s.n_i.phi};
    for (const auto* list : {&s.contacts, &edge}) {
      for (std::size_t j = 0; j < list->size(); ++j) {
        const Contact& c = (*list)[j];
        const ContactHold h = contact_holds(task, c, q, tol + pr->cedge.point_err);
        // Contacts of the list whose C-face is the item's hold along the
        // face, not necessarily at this C-edge.
        if (!h.holds && list == &edge && std::fabs(h.distance) <= tol) continue;
        if (!h.holds) {
          issue(list == &edge ? index(key(path, k), j) : key(path, k),
                "at the C-edge " + text(q) + " of " + fast::label(s.contacts[pr->face]) + " and " +
                    fast::label(edge[pr->edge]) + ": " + hold_failure(c, h, tol));
        }
      }
    }
  }

  /// A translating carc's ends lie between the C-item's C-edges.
  void carc_between(const Segment& s, const std::string& path, const fast::CItem& item) {
    for (const auto& [q, k] : {std::pair{s.n_i, "n_i"}, std::pair{s.n_g, "n_g"}}) {
      const fast::CAlpha a = fast::citem_alpha(item, q, std::numeric_limits<double>::infinity());
      if (a.status != fast::CStatus::ok) continue;
      const fast::CEdge e1 = fast::cedge(item.face, item.first, q.phi);
      const fast::CEdge e2 = fast::cedge(item.face, item.second, q.phi);
      const double len = fast::norm(e2.point - e1.point);
      const double slack = len > 0.0 ? (tol + a.alpha.err * len) / len : 0.0;
      if (a.alpha.value < -slack || a.alpha.value > 1.0 + slack) {
        issue(key(path, k), std::string(k) + " " + text(q) +
                                " is not between the C-item's C-edges (alpha = " +
                                num(a.alpha.value) + ", outside [0, 1])");
      }
    }
  }

  /// Interior points: the contacts hold together from n_i to n_g, outside
  /// the nominal C-obstacle, and no other contact holds; the first failure
  /// is the only issue.
  void carc_interior(const Segment& s, const std::string& path,
                     const std::optional<fast::CItem>& item, bool rotation) {
    std::optional<fast::CArc> arc;
    if (rotation && item) {
      const fast::CArcResult r =
          fast::carc(*item, s.n_i, s.n_g, std::numeric_limits<double>::infinity());
      if (r.status == fast::CStatus::ok) arc = r.arc;
    }
    const std::size_t n = o.arc_samples;
    for (std::size_t i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(n + 1);
      Config q = lerp(s.n_i, s.n_g, t);
      if (arc) {
        const fast::CArcPoint p = fast::carc_point(*arc, t);
        if (p.status == fast::CStatus::ok) q = p.c;
      }
      for (std::size_t j = 0; j < s.contacts.size(); ++j) {
        const ContactHold h = contact_holds(task, s.contacts[j], q, tol);
        if (!h.holds) {
          issue(index(key(path, "contacts"), j),
                hold_failure(s.contacts[j], h, tol) + " along the arc, at " + text(q) +
                    ": the contacts do not hold together from n_i to n_g (no C-item of the task)");
          return;
        }
      }
      if (overlaps_obstacle(task, q, tol)) {
        issue(path, "the arc runs inside the nominal C-obstacle at " + text(q) +
                        " (A overlaps a static object): its contacts are no C-item of the task");
        return;
      }
      for (const Contact& c : all) {
        if (std::find(s.contacts.begin(), s.contacts.end(), c) != s.contacts.end()) continue;
        if (contact_holds(task, c, q, tol).holds) {
          issue(key(path, "contacts"),
                "contact " + fast::label(c) + " holds too at " + text(q) +
                    ", inside the arc: the arc is not within one C-item with exactly these "
                    "contacts (it crosses a C-edge, or the list misses a contact of the item)");
          return;
        }
      }
    }
  }

  void carc_segment(const Segment& s, const std::string& path) {
    if (s.contacts.empty()) {
      issue(key(path, "contacts"), "a carc segment lists the contacts of its C-item");
      return;
    }
    const bool ok = labels_exist(s.contacts, key(path, "contacts")) &
                    labels_exist(s.edge_from, key(path, "edge_from")) &
                    labels_exist(s.edge_to, key(path, "edge_to"));
    if (!ok) return;
    const bool ends = carc_ends(s, path);
    const bool rotation = s.n_i.phi != s.n_g.phi;
    const std::optional<CEdgePair> from_pair = cedge_pair(s, s.edge_from);
    const std::optional<CEdgePair> to_pair = cedge_pair(s, s.edge_to);
    cedge_holds(s, path, s.edge_from, "edge_from", from_pair);
    cedge_holds(s, path, s.edge_to, "edge_to", to_pair);
    std::optional<fast::CItem> item;
    if (from_pair && to_pair && from_pair->face == to_pair->face) {
      item = fast::CItem{geometry(task, s.contacts[from_pair->face]),
                         geometry(task, s.edge_from[from_pair->edge]),
                         geometry(task, s.edge_to[to_pair->edge])};
    }
    if (item && !rotation) carc_between(s, path, *item);
    if (!ends) return;
    carc_interior(s, path, item, rotation);
  }

  void run(const Plan& plan) {
    if (o.check_task_name && plan.task != task.name) {
      issue("task", "the plan is for task \"" + plan.task + "\", not for \"" + task.name + "\"");
    }
    if (!std::isfinite(plan.length) || !(plan.length > 0)) {
      issue("length", "the length L must be positive and finite, got " + num(plan.length));
    } else {
      plan_length = plan.length;
    }
    if (plan.segments.empty()) {
      issue("segments", "a plan has at least one segment");
      return;
    }
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
      const Segment& s = plan.segments[k];
      const std::string path = index("segments", k);
      if (k > 0 && !same_config(plan.segments[k - 1].n_g, s.n_i)) {
        issue(key(path, "n_i"), "segment " + std::to_string(k) + " starts at " + text(s.n_i) +
                                    ", not where segment " + std::to_string(k - 1) + " ends " +
                                    text(plan.segments[k - 1].n_g));
      }
      bool finite = true;
      for (const Config& q : {s.n_i, s.n_g}) {
        finite = finite && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.phi);
      }
      if (!finite) {
        issue(path, "a configuration is not finite");
        continue;
      }
      if (s.kind == SegmentKind::free) {
        free_segment(s, path);
      } else {
        carc_segment(s, path);
      }
    }
  }
};

}  // namespace

ContactHold contact_holds(const Task& task, const Contact& c, const Config& q, double tol) {
  ContactHold h;
  const fast::ContactFeatures f = fast::contact_features(task, c);
  const fast::CFace face = fast::cface(fast::contact_geometry(f), q.phi);
  const fast::Bounded r = fast::cface_residual(face, q);
  h.distance = r.value;
  if (c.type == ContactType::B) {
    const Vec2 p = fast::place(q, f.vertex.p);
    const Along a = along(f.edge.a, f.edge.b, p);
    h.on_edge = a.at >= -tol && a.at <= a.length + tol;
  } else {
    const Along a = along(fast::place(q, f.edge.a), fast::place(q, f.edge.b), f.vertex.p);
    h.on_edge = a.at >= -tol && a.at <= a.length + tol;
  }
  h.holds = face.status == fast::CStatus::ok && std::fabs(r.value) <= tol + r.err && h.on_edge;
  return h;
}

bool overlaps_obstacle(const Task& task, const Config& q, double tol) {
  std::vector<Vec2> a;
  a.reserve(task.moving.size());
  for (const Vec2 v : task.moving.vertices) a.push_back(fast::place(q, v));
  for (const Polygon& b : task.statics) {
    if (overlap(a, b.vertices, tol)) return true;
  }
  return false;
}

std::vector<PlanIssue> check_plan(const Plan& plan, const Task& task,
                                  const PlanCheckOptions& options) {
  Checker c{task,
            options,
            plan_tolerance(task, options.relative_tolerance),
            fast::enumerate_contacts(task),
            {}};
  c.run(plan);
  return std::move(c.issues);
}

}  // namespace gur::motion
