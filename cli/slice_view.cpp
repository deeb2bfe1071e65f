// The text and JSON forms of a C-slice and of the float partition
// (docs/cell-partition.md §11); the SVG is slice_svg.cpp, the view of an
// exact slice slice_view_exact.cpp (gur_cli: this file is in gur_report,
// which the Python module links, and needs no exact reference).
#include "slice_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "gur/io/format.hpp"

namespace gur::cli {

using io::join;
using io::strf;

namespace fast = gur::fast;

std::vector<std::string> labels(const std::vector<fast::Contact>& cs) {
  std::vector<std::string> out;
  out.reserve(cs.size());
  for (const auto& c : cs) out.push_back(fast::label(c));
  return out;
}

namespace {

OJson num(double v) { return std::isfinite(v) ? OJson(v) : OJson(nullptr); }
OJson pt(fast::Vec2 p) { return {num(p.x), num(p.y)}; }

}  // namespace

SliceView view_of(const fast::Task& task, const fast::Slice& s, double phi) {
  SliceView v;
  v.task_name = task.name;
  v.path = "float";
  v.phi = phi;
  for (const auto& c : s.candidates) {
    v.candidates.push_back({fast::label(c.contact), c.contact.type, c.source, c.target});
  }
  for (const auto& p : s.pieces) {
    v.pieces.push_back({{fast::label(p.contact)}, p.source, p.target, false, p.uncertain});
  }
  for (const auto& x : s.vertices) v.vertices.push_back({x.p, labels(x.contacts), false});
  for (const auto& c : s.cells) {
    v.cells.push_back({c.left_unbounded, c.right_unbounded, c.x_left, c.x_right, c.bottom, c.top,
                       c.y_bottom_left, c.y_bottom_right, c.y_top_left, c.y_top_right,
                       c.component});
  }
  for (const auto& a : s.free_adjacency) v.free_adjacency.push_back({a.a, a.b});
  v.free_components = s.free_components;
  v.contact_components = s.contact_components;
  v.status = s.uncertain
                 ? strf(
                       "uncertain: %zu decisions within their bounds of a tie (%zu of them about "
                       "the free cells); the float path does not decide them",
                       s.uncertain_decisions, s.uncertain_cell_decisions)
                 : std::string("certified: every decision beyond its error bound");
  return v;
}

void print_slice(std::ostream& os, const SliceView& v) {
  os << "gur slice: " << (v.task_name.empty() ? "task" : v.task_name)
     << " at phi = " << strf("%.17g", v.phi);
  if (!v.t.empty()) os << " (exact slice at t = tan(phi/2) = " << v.t << ")";
  os << " [" << v.path << " path]\n";

  os << "\nC-faces: " << v.candidates.size()
     << " candidate segments (the positions where each basic contact holds)\n";
  os << "    label                    source                          target\n";
  for (const auto& c : v.candidates) {
    os << strf("    %-22s (%13.6f, %13.6f)  (%13.6f, %13.6f)\n", c.label.c_str(), c.a.x, c.a.y,
               c.b.x, c.b.y);
  }

  std::size_t cedges = 0;
  std::vector<char> used(v.vertices.size(), 0);
  for (const auto& p : v.pieces) used[p.source] = used[p.target] = 1;
  for (std::size_t i = 0; i < v.vertices.size(); ++i) {
    if ((used[i] || v.vertices[i].isolated) && v.vertices[i].contacts.size() >= 2) ++cedges;
  }
  os << "\nC_contact: " << v.pieces.size() << " pieces, " << cedges << " C-edges, "
     << v.contact_components << " component" << (v.contact_components == 1 ? "" : "s")
     << " of G_contact\n";
  os << "  pieces (CB on the left of source -> target):\n";
  os << "    #    contacts                                   source  target\n";
  for (std::size_t i = 0; i < v.pieces.size(); ++i) {
    const auto& p = v.pieces[i];
    std::string c = join(p.contacts, ", ");
    if (p.channel) c += " (channel)";
    if (p.uncertain) c += " (uncertain)";
    os << strf("    p%-3zu %-42s v%-5u v%-5u\n", i, c.c_str(), p.source, p.target);
  }
  os << "  C-edges (vertices of C_contact, with every basic contact holding there):\n";
  os << "    #      x              y              contacts\n";
  for (std::size_t i = 0; i < v.vertices.size(); ++i) {
    if (!used[i] && !v.vertices[i].isolated) continue;
    const auto& x = v.vertices[i];
    os << strf("    v%-4zu %14.6f %14.6f  {%s}%s\n", i, x.p.x, x.p.y, join(x.contacts, ",").c_str(),
               x.isolated ? " (isolated)" : "");
  }

  os << "\nfree cells: " << v.cells.size() << " trapezoids of the vertical decomposition of "
     << "C_free, " << v.free_adjacency.size() << " arcs of G_free, " << v.free_components
     << " component" << (v.free_components == 1 ? "" : "s") << " ("
     << (v.free_components > 0 ? v.free_components - 1 : 0) << " hole"
     << (v.free_components == 2 ? "" : "s") << " of CB)\n";
  os << "    #     x_left          x_right         bottom  top     component\n";
  const auto piece = [](std::int32_t p) { return p < 0 ? std::string("-") : strf("p%d", p); };
  for (std::size_t i = 0; i < v.cells.size(); ++i) {
    const auto& c = v.cells[i];
    // An unbounded side is a word, never a printed infinity (docs/limits.md).
    const std::string xl = c.left_unbounded ? "unbounded" : strf("%.6f", c.x_left);
    const std::string xr = c.right_unbounded ? "unbounded" : strf("%.6f", c.x_right);
    os << strf("    c%-4zu %-15s %-15s %-7s %-7s %u\n", i, xl.c_str(), xr.c_str(),
               piece(c.bottom).c_str(), piece(c.top).c_str(), c.component);
  }
  os << "  G_free arcs:";
  for (const auto& [a, b] : v.free_adjacency) os << " c" << a << "-c" << b;
  os << "\n\n" << v.status << "\n";
}

// ---------------------------------------------------------------------------
// JSON

OJson float_slice_json(const fast::Slice& s) {
  OJson out;
  out["rotation"] = {s.rotation.c, s.rotation.s};
  out["rotation_err"] = s.rotation_err;
  out["point_err"] = s.point_err;
  out["uncertain"] = s.uncertain;
  out["uncertain_decisions"] = s.uncertain_decisions;
  out["uncertain_cell_decisions"] = s.uncertain_cell_decisions;
  OJson cands = OJson::array();
  for (const auto& c : s.candidates) {
    cands.push_back({{"contact", fast::label(c.contact)},
                     {"source", pt(c.source)},
                     {"target", pt(c.target)},
                     {"uncertain", c.uncertain}});
  }
  out["candidates"] = cands;
  OJson vs = OJson::array();
  for (const auto& v : s.vertices) {
    vs.push_back({{"point", pt(v.p)}, {"err", num(v.err)}, {"contacts", labels(v.contacts)}});
  }
  out["vertices"] = vs;
  OJson ps = OJson::array();
  for (const auto& p : s.pieces) {
    ps.push_back({{"source", p.source},
                  {"target", p.target},
                  {"contacts", {fast::label(p.contact)}},
                  {"uncertain", p.uncertain}});
  }
  out["pieces"] = ps;
  OJson ws = OJson::array();
  for (const auto& w : s.walls) {
    ws.push_back({{"x", num(w.x)}, {"err", num(w.err)}, {"vertices", w.vertices}});
  }
  out["walls"] = ws;
  OJson cells = OJson::array();
  for (const auto& c : s.cells) {
    cells.push_back({{"x_left", c.left_unbounded ? OJson(nullptr) : num(c.x_left)},
                     {"x_right", c.right_unbounded ? OJson(nullptr) : num(c.x_right)},
                     {"x_err", num(c.x_err)},
                     {"bottom", c.bottom},
                     {"top", c.top},
                     {"sample", pt(c.sample)},
                     {"component", c.component}});
  }
  out["free_cells"] = cells;
  OJson fa = OJson::array();
  for (const auto& a : s.free_adjacency) fa.push_back({{"a", a.a}, {"b", a.b}, {"wall", a.wall}});
  out["free_adjacency"] = fa;
  OJson ca = OJson::array();
  for (const auto& a : s.contact_adjacency) {
    ca.push_back({{"a", a.a}, {"b", a.b}, {"vertex", a.vertex}});
  }
  out["contact_adjacency"] = ca;
  out["free_components"] = s.free_components;
  out["contact_components"] = s.contact_components;
  return out;
}

namespace {

const char* axis_name(fast::AxisAngle a) {
  switch (a) {
    case fast::AxisAngle::zero:
      return "0";
    case fast::AxisAngle::half_pi:
      return "pi/2";
    case fast::AxisAngle::minus_half_pi:
      return "-pi/2";
    case fast::AxisAngle::pi:
      return "pi";
    case fast::AxisAngle::none:
      break;
  }
  return nullptr;
}

}  // namespace

OJson float_partition_json(const fast::Partition& p) {
  OJson out;
  out["uncertain"] = p.uncertain;
  out["uncertain_decisions"] = p.uncertain_decisions;
  OJson bps = OJson::array();
  for (const auto& b : p.breakpoints) {
    OJson ev = OJson::array();
    for (const auto e : b.events) ev.push_back(fast::to_string(e));
    const char* ax = axis_name(b.exact);
    bps.push_back({{"phi", b.phi},
                   {"lo", b.lo},
                   {"hi", b.hi},
                   {"exact", ax ? OJson(ax) : OJson(nullptr)},
                   {"events", ev},
                   {"critical", b.critical},
                   {"multiple", b.multiple},
                   {"uncertain", b.uncertain}});
  }
  out["breakpoints"] = bps;
  OJson samples = OJson::array();
  for (std::size_t k = 0; k < p.samples.size(); ++k) {
    samples.push_back(
        {{"phi", p.samples[k]}, {"uncertain", static_cast<bool>(p.sample_uncertain[k])}});
  }
  out["samples"] = samples;
  OJson items = OJson::array();
  for (const auto& it : p.items) {
    OJson j = {{"face", labels(it.face)},
               {"edge_from", labels(it.edge_from)},
               {"edge_to", labels(it.edge_to)},
               {"full_circle", it.full_circle}};
    if (!it.full_circle) {
      j["from"] = it.from;
      j["to"] = it.to;
      j["phi_from"] = p.breakpoints[it.from].phi;
      j["phi_to"] = p.breakpoints[it.to].phi;
    }
    j["sample_phi"] = it.sample_phi;
    j["uncertain"] = it.uncertain;
    items.push_back(std::move(j));
  }
  out["items"] = items;
  out["stats"] = {{"potential_candidates", p.stats.potential_candidates},
                  {"event_polynomials", p.stats.event_polynomials},
                  {"roots", p.stats.roots},
                  {"exact_tier_calls", p.stats.exact_tier_calls},
                  {"slices", p.stats.slices},
                  {"seconds", p.stats.seconds}};
  return out;
}

void print_float_partition(std::ostream& os, const fast::Partition& p) {
  const auto crit = p.critical();
  os << "float partition: " << p.breakpoints.size() << " breakpoints, " << crit.size()
     << " critical orientations, " << p.items.size() << " C-items of the generic orientations ("
     << (p.uncertain ? strf("uncertain: %zu decisions", p.uncertain_decisions)
                     : std::string("certified"))
     << ", " << strf("%.2f ms", p.stats.seconds * 1e3) << ")\n";
  os << "  critical orientations (phi, its enclosure, exact when proved, events):\n";
  for (std::uint32_t k : crit) {
    const auto& b = p.breakpoints[k];
    std::string ev;
    for (const auto e : b.events) ev += std::string(ev.empty() ? "" : ",") + fast::to_string(e);
    const char* ax = axis_name(b.exact);
    os << strf("    %-22.17g [%.17g, %.17g] %s %s%s\n", b.phi, b.lo, b.hi,
               ax ? (std::string("= ") + ax).c_str() : "", ev.c_str(),
               b.multiple ? " (may hold several)" : (b.uncertain ? " (uncertain)" : ""));
  }
  os << fast::citem_table(p);
}

}  // namespace gur::cli
