// The compliant C-path planner within one exact C-slice (plan.hpp,
// docs/plan.md): nodes are the C-edges of the slice and the points where the
// start, the goal and their approach / departure motions meet C_contact;
// arcs are the pieces between them (C-arcs) and the approach / departure
// (free motions); Boost.Graph's Dijkstra finds the shortest.
#include "gur/exact/plan.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gur/fast/cspace.hpp"
#include "gur/motion/plan_check.hpp"

namespace gur::exact {

using fast::Config;
using fast::Contact;
using fast::Vec2;

const char* to_string(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::ok:
      return "ok";
    case PlanStatus::invalid_request:
      return "invalid_request";
    case PlanStatus::orientations_differ:
      return "orientations_differ";
    case PlanStatus::same_configuration:
      return "same_configuration";
    case PlanStatus::start_inside:
      return "start_inside";
    case PlanStatus::goal_inside:
      return "goal_inside";
    case PlanStatus::not_connected:
      return "not_connected";
  }
  return "unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Projection {
  double at = 0.0;  // distance from the piece's source along it
  double distance = kInf;
  Vec2 point;
};

// The nearest point of segment a-b to p. Inside the segment it is the foot
// of the perpendicular, p minus its distance along the unit normal: on an
// axis-aligned piece the coordinate along the piece is p's, exactly.
Projection project(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double len = fast::norm(d);
  Projection r;
  if (!(len > 0.0)) {
    r.point = a;
    r.distance = fast::norm(p - a);
    return r;
  }
  // Divided, not multiplied by 1/len: an axis-aligned direction is exact.
  const Vec2 u{d.x / len, d.y / len};
  const double at = fast::dot(p - a, u);
  if (at <= 0.0) {
    r.at = 0.0;
    r.point = a;
  } else if (at >= len) {
    r.at = len;
    r.point = b;
  } else {
    const Vec2 n = fast::perp_cw(u);
    r.at = at;
    r.point = p - fast::dot(p - a, n) * n;
  }
  r.distance = fast::norm(p - r.point);
  return r;
}

std::string text(const Config& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g, %.17g)", c.x, c.y, c.phi);
  return buf;
}

// The contacts of `vertex` that are not in `face`.
std::vector<Contact> edge_contacts(const Slice& s, std::uint32_t vertex,
                                   const std::vector<Contact>& face) {
  std::vector<Contact> out;
  for (const Contact& c : s.vertices[vertex].contacts) {
    if (std::find(face.begin(), face.end(), c) == face.end()) out.push_back(c);
  }
  return out;
}

struct Planner {
  const fast::Task& task;
  const PlanRequest& req;
  const Slice& slice;
  double tol;
  double phi;

  // Nodes: the slice's vertices first, then extra points.
  std::vector<Vec2> pos;
  // Points on pieces: per piece, (distance along, node).
  std::vector<std::vector<std::pair<double, std::size_t>>> splits;
  struct Arc {
    std::size_t a = 0, b = 0;
    double weight = 0.0;
    std::int64_t piece = -1;  // -1: a free motion
  };
  std::vector<Arc> arcs;

  Vec2 vertex(std::uint32_t v) const { return slice.vertices[v].p.approx(); }

  std::size_t add_node(Vec2 p) {
    pos.push_back(p);
    return pos.size() - 1;
  }

  // The node at distance `at` along piece i (a C-edge within tol of an end,
  // or an earlier split within tol).
  std::size_t node_on_piece(std::size_t i, double at, Vec2 p) {
    const ContactPiece& piece = slice.pieces[i];
    const double len = fast::norm(vertex(piece.target) - vertex(piece.source));
    if (at <= tol) return piece.source;
    if (at >= len - tol) return piece.target;
    for (const auto& [d, n] : splits[i]) {
      if (std::fabs(d - at) <= tol) return n;
    }
    const std::size_t n = add_node(p);
    splits[i].push_back({at, n});
    return n;
  }

  struct Located {
    Place place = Place::free;
    std::size_t node = 0;  // contact: its node
  };

  // Where c lies; for a contact configuration, its node (created).
  Located locate(const Config& c) {
    const Vec2 p = c.position();
    for (std::size_t v = 0; v < slice.vertices.size(); ++v) {
      if (fast::norm(vertex(static_cast<std::uint32_t>(v)) - p) <= tol) {
        pos[v] = p;
        return {Place::contact, v};
      }
    }
    for (std::size_t i = 0; i < slice.pieces.size(); ++i) {
      const ContactPiece& piece = slice.pieces[i];
      const Projection pr = project(vertex(piece.source), vertex(piece.target), p);
      if (pr.distance <= tol) return {Place::contact, node_on_piece(i, pr.at, p)};
    }
    const Point exact_p{rational_from_double(p.x), rational_from_double(p.y)};
    if (placement_overlaps(task, slice.t, exact_p)) return {Place::inside, 0};
    return {Place::free, 0};
  }

  // A free configuration's motions to its nearest contact configurations
  // (every piece within tol of the least distance): a new node for c and the
  // free arcs.
  std::size_t approach(const Config& c) {
    const Vec2 p = c.position();
    std::vector<Projection> pr(slice.pieces.size());
    double least = kInf;
    for (std::size_t i = 0; i < slice.pieces.size(); ++i) {
      const ContactPiece& piece = slice.pieces[i];
      pr[i] = project(vertex(piece.source), vertex(piece.target), p);
      least = std::min(least, pr[i].distance);
    }
    const std::size_t self = add_node(p);
    for (std::size_t i = 0; i < slice.pieces.size(); ++i) {
      if (!(pr[i].distance <= least + tol)) continue;
      const std::size_t n = node_on_piece(i, pr[i].at, pr[i].point);
      if (std::none_of(arcs.begin(), arcs.end(), [&](const Arc& a) {
            return a.piece < 0 && ((a.a == self && a.b == n) || (a.a == n && a.b == self));
          })) {
        arcs.push_back({self, n, fast::norm(pos[n] - p), -1});
      }
    }
    return self;
  }

  void piece_arcs() {
    for (std::size_t i = 0; i < slice.pieces.size(); ++i) {
      const ContactPiece& piece = slice.pieces[i];
      auto points = splits[i];
      points.push_back({0.0, piece.source});
      points.push_back({kInf, piece.target});
      std::sort(points.begin(), points.end());
      for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        const std::size_t a = points[k].second, b = points[k + 1].second;
        if (a == b) continue;
        arcs.push_back({a, b, fast::norm(pos[b] - pos[a]), static_cast<std::int64_t>(i)});
      }
    }
  }
};

// Dijkstra over the planner's arcs from start: the predecessors, and in
// dist the distances (Boost marks the unreached with the largest double).
std::vector<std::size_t> shortest_paths(const Planner& p, std::size_t start,
                                        std::vector<double>& dist) {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;
  Graph g(p.pos.size());
  for (const Planner::Arc& a : p.arcs) boost::add_edge(a.a, a.b, a.weight, g);
  std::vector<std::size_t> pred(p.pos.size());
  dist.assign(p.pos.size(), kInf);
  boost::dijkstra_shortest_paths(
      g, start,
      boost::predecessor_map(
          boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, g)))
          .distance_map(
              boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g))));
  return pred;
}

// The nodes from start to goal along the predecessors (goal reached).
std::vector<std::size_t> path_nodes(const std::vector<std::size_t>& pred, std::size_t start,
                                    std::size_t goal) {
  std::vector<std::size_t> nodes{goal};
  while (nodes.back() != start && nodes.size() <= pred.size()) {
    nodes.push_back(pred[nodes.back()]);
  }
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

// The contacts and C-edges of a C-arc segment from node a to node b along
// the piece.
void carc_contacts(const fast::Task& task, const PlanRequest& req, const Planner& p,
                   const ContactPiece& piece, std::size_t a, std::size_t b, motion::Segment& seg) {
  const Slice& s = p.slice;
  seg.kind = motion::SegmentKind::carc;
  seg.contacts = piece.contacts;
  // Which way along the piece: towards its target when b is farther
  // from the source than a.
  const Vec2 src = p.vertex(piece.source), dst = p.vertex(piece.target);
  const bool forward = fast::dot(p.pos[b] - p.pos[a], dst - src) > 0.0;
  seg.edge_from = edge_contacts(s, forward ? piece.source : piece.target, piece.contacts);
  seg.edge_to = edge_contacts(s, forward ? piece.target : piece.source, piece.contacts);
  // The contacts whose C-face crosses the item's first come first, so
  // that contacts[0] and edge_from[0] (edge_to[0]) make the C-edge (7)
  // whenever one does (fast::CItem); a C-edge of coincident C-faces (a
  // vertex-vertex contact along the face) keeps its contacts after them.
  const fast::ContactGeometry face =
      fast::contact_geometry(fast::contact_features(task, seg.contacts[0]));
  const auto crosses = [&](const Contact& c) {
    return fast::cedge(face, fast::contact_geometry(fast::contact_features(task, c)), req.from.phi)
               .status == fast::CStatus::ok;
  };
  std::stable_partition(seg.edge_from.begin(), seg.edge_from.end(), crosses);
  std::stable_partition(seg.edge_to.begin(), seg.edge_to.end(), crosses);
}

// The plan along the path's nodes: one segment per free arc, one per run of
// arcs along the same piece (the cheapest arc between two nodes).
motion::Plan plan_of(const fast::Task& task, const PlanRequest& req, const Planner& p,
                     const std::vector<std::size_t>& nodes, std::size_t start, std::size_t goal,
                     double length) {
  const Slice& s = p.slice;
  const auto config = [&](std::size_t n) {
    if (n == start) return req.from;
    if (n == goal) return req.to;
    return Config{p.pos[n].x, p.pos[n].y, req.from.phi};
  };
  motion::Plan plan;
  plan.task = task.name;
  plan.length = length;
  std::int64_t last_piece = -2;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    const std::size_t a = nodes[k], b = nodes[k + 1];
    const Planner::Arc* best = nullptr;
    for (const Planner::Arc& arc : p.arcs) {
      if (!((arc.a == a && arc.b == b) || (arc.a == b && arc.b == a))) continue;
      if (best == nullptr || arc.weight < best->weight) best = &arc;
    }
    if (best->piece >= 0 && best->piece == last_piece) {
      plan.segments.back().n_g = config(b);
      continue;
    }
    last_piece = best->piece;
    motion::Segment seg;
    seg.n_i = config(a);
    seg.n_g = config(b);
    if (best->piece < 0) {
      seg.kind = motion::SegmentKind::free;
    } else {
      carc_contacts(task, req, p, s.pieces[static_cast<std::size_t>(best->piece)], a, b, seg);
    }
    plan.segments.push_back(std::move(seg));
  }
  return plan;
}

PlanResult refuse(PlanResult r, PlanStatus s, std::string message) {
  r.status = s;
  r.message = std::move(message);
  return r;
}

PlanResult plan_impl(const fast::Task& task, const PlanRequest& req, const fast::Budget* budget) {
  PlanResult r;
  const auto finite = [](const Config& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.phi);
  };
  if (!finite(req.from) || !finite(req.to)) {
    return refuse(std::move(r), PlanStatus::invalid_request, "a configuration is not finite");
  }
  const double length = req.length == 0.0 ? fast::characteristic_length(task.moving) : req.length;
  if (!std::isfinite(length) || !(length > 0.0)) {
    return refuse(std::move(r), PlanStatus::invalid_request,
                  "the length L must be positive and finite");
  }
  if (req.from.phi != req.to.phi) {
    return refuse(std::move(r), PlanStatus::orientations_differ,
                  "from.phi and to.phi differ: gur plans within the C-slice of one orientation "
                  "only (rotations are not planned; docs/plan.md)");
  }
  const double tol = motion::plan_tolerance(task, req.relative_tolerance);
  {
    const double dx = req.to.x - req.from.x, dy = req.to.y - req.from.y;
    if (std::hypot(dx, dy) <= tol) {
      return refuse(std::move(r), PlanStatus::same_configuration,
                    "from and to are the same configuration: there is nothing to plan");
    }
  }
  const HalfAngle t = HalfAngle::near(req.from.phi, 1e-12);
  r.slice = budget != nullptr ? compute_slice(task, t, *budget) : compute_slice(task, t);
  const Slice& s = r.slice;

  Planner p{task, req, s, tol, req.from.phi, {}, {}, {}};
  for (const SliceVertex& v : s.vertices) p.pos.push_back(v.p.approx());
  p.splits.resize(s.pieces.size());

  const Planner::Located ls = p.locate(req.from);
  r.start = ls.place;
  if (ls.place == Place::inside) {
    return refuse(std::move(r), PlanStatus::start_inside,
                  "the start " + text(req.from) +
                      " is inside the C-obstacle (A overlaps a static object there)");
  }
  const Planner::Located lg = p.locate(req.to);
  r.goal = lg.place;
  if (lg.place == Place::inside) {
    return refuse(std::move(r), PlanStatus::goal_inside,
                  "the goal " + text(req.to) +
                      " is inside the C-obstacle (A overlaps a static object there): it is "
                      "unreachable");
  }
  if (s.pieces.empty()) {
    return refuse(std::move(r), PlanStatus::not_connected,
                  "the C-slice has no contact configurations: there is no compliant path");
  }
  const std::size_t start = ls.place == Place::contact ? ls.node : p.approach(req.from);
  const std::size_t goal = lg.place == Place::contact ? lg.node : p.approach(req.to);
  if (start == goal) {
    return refuse(std::move(r), PlanStatus::same_configuration,
                  "from and to are the same contact configuration (within the tolerance)");
  }
  p.piece_arcs();

  std::vector<double> dist;
  const std::vector<std::size_t> pred = shortest_paths(p, start, dist);
  // Boost marks the unreached with the largest double (its default "infinity").
  if (!(dist[goal] < std::numeric_limits<double>::max())) {
    return refuse(std::move(r), PlanStatus::not_connected,
                  "the goal " + text(req.to) + " is not reachable from the start " +
                      text(req.from) + " along C_contact (another component of G_contact" +
                      (lg.place == Place::free ? ", or of C_free" : "") +
                      "); gur plans no free transfer between contact configurations");
  }
  r.plan = plan_of(task, req, p, path_nodes(pred, start, goal), start, goal, length);
  r.cost = dist[goal];
  r.status = PlanStatus::ok;
  return r;
}

}  // namespace

PlanResult plan_path(const fast::Task& task, const PlanRequest& request) {
  return plan_impl(task, request, nullptr);
}

PlanResult plan_path(const fast::Task& task, const PlanRequest& request,
                     const fast::Budget& budget) {
  return plan_impl(task, request, &budget);
}

}  // namespace gur::exact
