// The SVG drawing of a C-slice (docs/cell-partition.md §11): the free
// cells over CB, the static objects, the candidate C-faces, A at a contact
// configuration, the pieces of C_contact with their labels, a planned path,
// and the legend.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "gur/io/format.hpp"
#include "slice_view.hpp"

namespace gur::cli {

using io::join;
using io::strf;

namespace fast = gur::fast;

namespace {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// The default placement of A: the C-edge deepest inside the convex hull of
// the C-edges (the bottom of a slot of C_contact), the lowest one on ties.
fast::Vec2 default_at(const SliceView& v, bool& found) {
  std::vector<char> used(v.vertices.size(), 0);
  for (const auto& p : v.pieces) used[p.source] = used[p.target] = 1;
  std::vector<fast::Vec2> pts;
  for (std::size_t i = 0; i < v.vertices.size(); ++i) {
    if (used[i]) pts.push_back(v.vertices[i].p);
  }
  found = !pts.empty();
  if (!found) return {0, 0};
  // Andrew's monotone chain.
  std::vector<fast::Vec2> sorted = pts, hull;
  std::sort(sorted.begin(), sorted.end(),
            [](fast::Vec2 a, fast::Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (const fast::Vec2& p : sorted) {
      while (hull.size() >= base + 2 && fast::cross(hull[hull.size() - 1] - hull[hull.size() - 2],
                                                    p - hull[hull.size() - 2]) <= 0) {
        hull.pop_back();
      }
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(sorted.begin(), sorted.end());
  }
  fast::Vec2 best = pts.front();
  double best_depth = -1;
  for (const fast::Vec2& p : pts) {
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const fast::Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
      const double len = fast::norm(b - a);
      if (len > 0) depth = std::min(depth, std::fabs(fast::cross(b - a, p - a)) / len);
    }
    if (!std::isfinite(depth)) depth = 0;
    const double tol = 1e-9 * (std::fabs(p.x) + std::fabs(p.y) + 1);
    if (depth > best_depth + tol || (std::fabs(depth - best_depth) <= tol && p.y < best.y)) {
      best = p;
      best_depth = depth;
    }
  }
  return best;
}

// The status line shortened for the subtitle: its head and first clause
// ("float slice: certified against the exact one").
std::string short_status(const std::string& status) {
  const std::size_t colon = status.find(':');
  if (colon == std::string::npos) return status;
  std::size_t end = std::min(status.find('(', colon + 1), status.find(':', colon + 1));
  if (end == std::string::npos) end = status.size();
  while (end > 0 && status[end - 1] == ' ') --end;
  return status.substr(0, end);
}

bool inside(const std::vector<fast::Vec2>& poly, fast::Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const fast::Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      in = !in;
    }
  }
  return in;
}

// Where to write B_k's name: its vertex mean when inside it and away from
// A, else the first point inside it and away from A among the points
// between that mean and its vertices.
fast::Vec2 name_point(const std::vector<fast::Vec2>& b, const std::vector<fast::Vec2>& a) {
  fast::Vec2 c{0, 0};
  for (const auto& p : b) c = c + p;
  c = (1.0 / static_cast<double>(b.size())) * c;
  std::vector<fast::Vec2> tries = {c};
  for (const double f : {0.5, 0.7, 0.85}) {
    for (const auto& p : b) tries.push_back(c + f * (p - c));
  }
  for (const auto& p : tries) {
    if (inside(b, p) && (a.empty() || !inside(a, p))) return p;
  }
  return c;
}

// The drawing's frame: the world window [x0, x1] × [y0, y1] (padded), its
// scale to pixels, the page size, and which pieces are labelled by number.
struct SvgFrame {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, pad = 0;
  // Pixels: the drawing on the left, the legend on the right.
  double draw_w = 900.0, draw_h = 0, s = 0;
  double top = 70.0, left = 10.0, legend_w = 330.0;
  double W = 0, H = 0;
  std::vector<bool> short_label;
  std::size_t n_short = 0;

  double X(double x) const { return left + (x - x0) * s; }
  double Y(double y) const { return top + (y1 - y) * s; }
  std::string P(fast::Vec2 p) const { return strf("%.2f,%.2f", X(p.x), Y(p.y)); }
};

// The frame around B, the candidates and the placed A (or the --view window).
SvgFrame svg_frame(const fast::Task& task, const SliceView& v, const DrawOptions& d,
                   const std::vector<fast::Vec2>& placed) {
  SvgFrame f;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  const auto grow = [&](fast::Vec2 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  };
  for (const auto& b : task.statics) {
    for (const auto& p : b.vertices) grow(p);
  }
  for (const auto& c : v.candidates) {
    grow(c.a);
    grow(c.b);
  }
  for (const auto& p : placed) grow(p);
  if (!(x1 > x0)) x0 -= 1, x1 += 1;
  if (!(y1 > y0)) y0 -= 1, y1 += 1;
  double pad = 0.06 * std::max(x1 - x0, y1 - y0);
  x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;
  if (d.has_view) {
    x0 = d.view_x0, y0 = d.view_y0, x1 = d.view_x1, y1 = d.view_y1;
    pad = 0.06 * std::max(x1 - x0, y1 - y0);
  }
  f.x0 = x0, f.y0 = y0, f.x1 = x1, f.y1 = y1, f.pad = pad;

  f.s = f.draw_w / (x1 - x0);
  f.draw_h = (y1 - y0) * f.s;
  f.W = f.left + f.draw_w + f.legend_w + 10.0;
  // A piece whose label does not fit along it (≈ 6.6 px per character at
  // 11 px) is marked by its number only, and its label listed under the
  // legend.
  f.short_label.assign(v.pieces.size(), false);
  for (std::size_t i = 0; i < v.pieces.size(); ++i) {
    const auto& p = v.pieces[i];
    const fast::Vec2 a = v.vertices[p.source].p, b = v.vertices[p.target].p;
    const double len = std::hypot(f.X(b.x) - f.X(a.x), f.Y(b.y) - f.Y(a.y));
    const std::string text = strf("p%zu ", i) + join(p.contacts, " + ");
    f.short_label[i] = 6.6 * static_cast<double>(text.size()) > len - 8.0;
    f.n_short += f.short_label[i] ? 1 : 0;
  }
  const double legend_end = f.top + 10 + 22 + 11 * 24 + 8 + 7 * 17;
  f.H = std::max(
      {f.top + f.draw_h + 40.0, 640.0, f.n_short > 0 ? legend_end + 30.0 + 16.0 * f.n_short : 0.0});
  return f;
}

// A piece's colour: by type, or for a piece with several contacts.
std::string piece_colour(const SliceView::Piece& p) {
  if (p.contacts.size() >= 2) return std::string("#8e24aa");
  return p.contacts.front().rfind("A:", 0) == 0 ? std::string("#1f5fbf") : std::string("#d35400");
}

// The document's head, the title and the subtitle.
void svg_title(std::ostringstream& o, const SvgFrame& f, const SliceView& v, bool have_at,
               fast::Vec2 at) {
  const double W = f.W, H = f.H, left = f.left, top = f.top, draw_w = f.draw_w;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << strf(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 %.0f %.0f\" width=\"%.0f\" "
      "height=\"%.0f\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\">\n",
      W, H, W, H);
  o << strf("<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", W, H);
  // Title.
  std::string title = "C-slice of " + xml_escape(v.task_name.empty() ? "the task" : v.task_name) +
                      strf(" at φ = %.6g rad", v.phi);
  if (!v.t.empty()) title += " (t = tan(φ/2) = " + xml_escape(v.t) + ")";
  o << strf("<text x=\"%.0f\" y=\"28\" font-size=\"20\" font-weight=\"bold\">%s</text>\n", left,
            title.c_str());
  o << strf(
      "<text x=\"%.0f\" y=\"52\" font-size=\"14\" fill=\"#333\">%s path: %zu pieces of C_contact, "
      "%zu free cells, %zu component%s of C_free. %s</text>\n",
      left, v.path.c_str(), v.pieces.size(), v.cells.size(), v.free_components,
      v.free_components == 1 ? "" : "s", xml_escape(short_status(v.status)).c_str());

  if (have_at) {
    o << strf(
        "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\" fill=\"#1c3f8a\">A drawn at (x, y, "
        "φ) = (%.6g, %.6g, %.6g)</text>\n",
        left + draw_w - 330, top - 6.0, at.x, at.y, v.phi);
  }
}

// The drawing area: CB (forbidden) everywhere, free cells on top, B, the
// candidate C-faces, A and C_contact, clipped to the frame.
void svg_scene(std::ostringstream& o, const SvgFrame& f, const fast::Task& task, const SliceView& v,
               const std::vector<fast::Vec2>& placed, bool have_at, fast::Vec2 at) {
  const double left = f.left, top = f.top, draw_w = f.draw_w, draw_h = f.draw_h;
  const double x0 = f.x0, y0 = f.y0, x1 = f.x1, y1 = f.y1, pad = f.pad;
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  const auto P = [&](fast::Vec2 p) { return f.P(p); };
  o << "<clipPath id=\"area\">"
    << strf("<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/>", left, top, draw_w,
            draw_h)
    << "</clipPath>\n";
  o << "<g clip-path=\"url(#area)\">\n";
  o << strf("<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#f4cccc\"/>\n", left,
            top, draw_w, draw_h);
  static const char* fills[] = {"#d9f2d9", "#cfe2ff", "#fff2b3", "#e6d5f5"};
  for (const auto& c : v.cells) {
    const double xl = c.left_unbounded ? x0 - pad : c.x_left;
    const double xr = c.right_unbounded ? x1 + pad : c.x_right;
    const auto yb = [&](double y) { return c.bottom < 0 || !std::isfinite(y) ? y0 - pad : y; };
    const auto yt = [&](double y) { return c.top < 0 || !std::isfinite(y) ? y1 + pad : y; };
    const double ybl = yb(c.y_bottom_left), ybr = yb(c.y_bottom_right);
    const double ytl = yt(c.y_top_left), ytr = yt(c.y_top_right);
    o << "<polygon points=\"" << P({xl, ybl}) << ' ' << P({xr, ybr}) << ' ' << P({xr, ytr}) << ' '
      << P({xl, ytl}) << "\" fill=\"" << fills[std::min<std::size_t>(c.component, 3)]
      << "\" stroke=\"#7fb77f\" stroke-width=\"0.6\"/>\n";
  }
  // B.
  for (std::size_t k = 0; k < task.statics.size(); ++k) {
    o << "<polygon points=\"";
    for (const auto& p : task.statics[k].vertices) o << P(p) << ' ';
    o << "\" fill=\"#8c8c8c\" fill-opacity=\"0.55\" stroke=\"#404040\" stroke-width=\"1.2\"/>\n";
  }
  // Candidate C-faces (thin dashes).
  for (const auto& c : v.candidates) {
    o << strf(
        "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#777\" "
        "stroke-width=\"0.7\" stroke-dasharray=\"4 3\"/>\n",
        X(c.a.x), Y(c.a.y), X(c.b.x), Y(c.b.y));
  }
  // A at the contact configuration, and its reference point.
  if (have_at) {
    o << "<polygon points=\"";
    for (const auto& p : placed) o << P(p) << ' ';
    o << "\" fill=\"#3b6fd1\" fill-opacity=\"0.30\" stroke=\"#1c3f8a\" stroke-width=\"1.4\"/>\n";
    o << strf(
        "<path d=\"M %.2f %.2f h 12 M %.2f %.2f v -12\" stroke=\"#1c3f8a\" "
        "stroke-width=\"1.6\"/>\n",
        X(at.x), Y(at.y), X(at.x), Y(at.y));
  }
  // C_contact: pieces by type, vertices, labels.
  for (const auto& p : v.pieces) {
    const fast::Vec2 a = v.vertices[p.source].p, b = v.vertices[p.target].p;
    o << strf(
        "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" "
        "stroke-width=\"3\" stroke-linecap=\"round\"%s/>\n",
        X(a.x), Y(a.y), X(b.x), Y(b.y), piece_colour(p).c_str(),
        p.channel || p.uncertain ? " stroke-dasharray=\"8 4\"" : "");
  }
  for (std::size_t i = 0; i < v.vertices.size(); ++i) {
    bool used = v.vertices[i].isolated;
    for (const auto& p : v.pieces) used = used || p.source == i || p.target == i;
    if (!used) continue;
    o << strf("<circle cx=\"%.2f\" cy=\"%.2f\" r=\"3.2\" fill=\"black\"/>\n", X(v.vertices[i].p.x),
              Y(v.vertices[i].p.y));
  }
  o << "</g>\n";
}

// Piece labels, on the free side (the right of source → target), drawn
// unclipped above everything, with a white halo for legibility.
void svg_piece_labels(std::ostringstream& o, const SvgFrame& f, const SliceView& v) {
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  const std::vector<bool>& short_label = f.short_label;
  for (std::size_t i = 0; i < v.pieces.size(); ++i) {
    const auto& p = v.pieces[i];
    const fast::Vec2 a = v.vertices[p.source].p, b = v.vertices[p.target].p;
    const double ax = X(a.x), ay = Y(a.y), bx = X(b.x), by = Y(b.y);
    const double dx = bx - ax, dy = by - ay, len = std::hypot(dx, dy);
    if (!(len > 0)) continue;
    // The free side is the right of source → target in {W}; with pixel y
    // pointing down that is (−dy, dx)/len in pixels.
    const double nx = -dy / len, ny = dx / len;
    double ang = std::atan2(dy, dx) * 180.0 / 3.141592653589793;
    if (ang > 90) ang -= 180;
    if (ang < -90) ang += 180;
    // Staggered along the piece so that labels of nearby pieces (the two
    // walls of a slot) do not overlap; a number alone is written level.
    const double golden = std::fmod(0.6180339887498949 * static_cast<double>(i), 1.0);
    double f = short_label[i] ? 0.2 + 0.6 * golden : 0.3 + 0.4 * golden;
    const double off = short_label[i] ? 9.0 : 11.0;
    if (short_label[i]) ang = 0;
    const std::string text =
        short_label[i] ? strf("p%zu", i) : strf("p%zu ", i) + join(p.contacts, " + ");
    // A full label stays within its piece (the next piece's label starts
    // where this one ends).
    const double half = 3.3 * static_cast<double>(text.size()) + 2.0;
    if (!short_label[i] && len > 2 * half) f = std::clamp(f, half / len, 1.0 - half / len);
    const double mx = ax + f * dx + off * nx, my = ay + f * dy + off * ny;
    o << strf(
        "<text x=\"%.2f\" y=\"%.2f\" font-size=\"11\" text-anchor=\"middle\" "
        "dominant-baseline=\"middle\" transform=\"rotate(%.1f %.2f %.2f)\" fill=\"%s\" "
        "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">%s</text>\n",
        mx, my, ang, mx, my, piece_colour(p).c_str(), xml_escape(text).c_str());
  }
}

// B's names, a planned path of the reference point, the frame and a scale
// bar.
void svg_overlays(std::ostringstream& o, const SvgFrame& f, const fast::Task& task,
                  const DrawOptions& d, const std::vector<fast::Vec2>& placed, bool have_at) {
  const double left = f.left, top = f.top, draw_w = f.draw_w, draw_h = f.draw_h;
  const double x0 = f.x0, x1 = f.x1, s = f.s;
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  for (std::size_t k = 0; k < task.statics.size(); ++k) {
    const fast::Vec2 c =
        name_point(task.statics[k].vertices, have_at ? placed : std::vector<fast::Vec2>{});
    o << strf(
        "<text x=\"%.2f\" y=\"%.2f\" font-size=\"13\" fill=\"#202020\" "
        "text-anchor=\"middle\">B%zu</text>\n",
        X(c.x), Y(c.y), k);
  }
  // A planned path of the reference point: free motions dashed, C-arcs solid.
  for (std::size_t i = 0; i + 1 < d.path.size(); ++i) {
    const bool free = i < d.path_free.size() && d.path_free[i];
    o << strf(
        "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#0a8a3a\" "
        "stroke-width=\"3.5\" stroke-linecap=\"round\"%s/>\n",
        X(d.path[i].x), Y(d.path[i].y), X(d.path[i + 1].x), Y(d.path[i + 1].y),
        free ? " stroke-dasharray=\"7 5\"" : "");
  }
  for (std::size_t i = 0; i < d.path.size(); ++i) {
    o << strf(
        "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.1f\" fill=\"#0a8a3a\" stroke=\"white\"/>\n"
        "<text x=\"%.2f\" y=\"%.2f\" font-size=\"12\" fill=\"#0a5a2a\">n%zu</text>\n",
        X(d.path[i].x), Y(d.path[i].y), i == 0 || i + 1 == d.path.size() ? 5.0 : 3.5,
        X(d.path[i].x) + 6, Y(d.path[i].y) - 6, i);
  }
  // Frame and a scale bar.
  o << strf(
      "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#444\" "
      "stroke-width=\"1\"/>\n",
      left, top, draw_w, draw_h);
  {
    double unit = std::pow(10.0, std::floor(std::log10((x1 - x0) / 5.0)));
    if ((x1 - x0) / unit > 25) unit *= 5;
    const double sx = left + 20, sy = top + draw_h - 18;
    o << strf("<path d=\"M %.2f %.2f h %.2f\" stroke=\"black\" stroke-width=\"2\"/>\n", sx, sy,
              unit * s);
    o << strf("<text x=\"%.2f\" y=\"%.2f\" font-size=\"12\">%g %s</text>\n", sx, sy - 6, unit,
              xml_escape(task.units).c_str());
  }
}

// The legend, and the labels of the pieces marked by number.
void svg_legend(std::ostringstream& o, const SvgFrame& f, const SliceView& v,
                const DrawOptions& d) {
  const double left = f.left, top = f.top, draw_w = f.draw_w;
  const std::vector<bool>& short_label = f.short_label;
  const std::size_t n_short = f.n_short;
  const double lx = left + draw_w + 20;
  double ly = top + 10;
  o << strf("<text x=\"%.0f\" y=\"%.0f\" font-size=\"15\" font-weight=\"bold\">Legend</text>\n", lx,
            ly);
  ly += 22;
  const auto swatch = [&](const std::string& shape, const std::string& text) {
    o << shape;
    o << strf(
        "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\" dominant-baseline=\"middle\">%s</text>\n",
        lx + 42, ly, text.c_str());
    ly += 24;
  };
  const auto box = [&](const char* fill, const char* stroke, double opacity) {
    return strf(
        "<rect x=\"%.0f\" y=\"%.0f\" width=\"32\" height=\"14\" fill=\"%s\" fill-opacity=\"%.2f\" "
        "stroke=\"%s\"/>\n",
        lx, ly - 7, fill, opacity, stroke);
  };
  const auto line = [&](const char* stroke, double width, const char* dash) {
    return strf(
        "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" "
        "stroke-width=\"%.1f\"%s/>\n",
        lx, ly, lx + 32, ly, stroke, width, dash);
  };
  swatch(box("#f4cccc", "#c99", 1.0), "C-obstacle CB(φ) (forbidden)");
  swatch(box("#d9f2d9", "#7fb77f", 1.0), "free cell (trapezoid of C_free)");
  swatch(box("#cfe2ff", "#7fb77f", 1.0), "free cell of another component");
  swatch(box("#8c8c8c", "#404040", 0.55), "static object B_k");
  swatch(box("#3b6fd1", "#1c3f8a", 0.30),
         d.has_at ? "A at (x, y) = --at (+ = {T})" : "A at a C-edge (+ = {T})");
  swatch(line("#d35400", 3, ""), "piece, type-B (vertex of A on edge of B)");
  swatch(line("#1f5fbf", 3, ""), "piece, type-A (edge of A on vertex of B)");
  swatch(line("#8e24aa", 3, ""), "piece with two or more contacts");
  swatch(line("#555", 3, " stroke-dasharray=\"8 4\""), "channel or uncertain piece");
  swatch(line("#777", 0.7, " stroke-dasharray=\"4 3\""), "candidate C-face (inside CB)");
  swatch(strf("<circle cx=\"%.0f\" cy=\"%.0f\" r=\"3.2\" fill=\"black\"/>\n", lx + 16, ly),
         "C-edge (vertex of C_contact)");
  ly += 8;
  const std::vector<std::string> notes = {"Positions are of the reference point",
                                          "of A ({T}'s origin) in {W}; CB lies on",
                                          "the left of each piece, labels on its",
                                          "free side. Labels: B:A.v<i>-B<k>.e<j> =",
                                          "vertex i of A on edge j of B_k;",
                                          "A:A.e<i>-B<k>.v<j> = edge i of A on",
                                          "vertex j of B_k."};
  for (const auto& n : notes) {
    o << strf("<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\" fill=\"#333\">%s</text>\n", lx, ly,
              xml_escape(n).c_str());
    ly += 17;
  }
  if (n_short > 0) {
    ly += 13;
    o << strf(
        "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\" font-weight=\"bold\">Pieces marked by "
        "number</text>\n",
        lx, ly);
    ly += 17;
    for (std::size_t i = 0; i < v.pieces.size(); ++i) {
      if (!short_label[i]) continue;
      o << strf("<text x=\"%.0f\" y=\"%.0f\" font-size=\"11\" fill=\"%s\">%s</text>\n", lx, ly,
                piece_colour(v.pieces[i]).c_str(),
                xml_escape(strf("p%zu ", i) + join(v.pieces[i].contacts, " + ")).c_str());
      ly += 16;
    }
  }
}

}  // namespace

std::string slice_svg(const fast::Task& task, const SliceView& v, const DrawOptions& d) {
  const fast::Rotation r = fast::Rotation::of(v.phi);
  bool have_at = d.has_at;
  fast::Vec2 at = d.at;
  if (!have_at) at = default_at(v, have_at);
  std::vector<fast::Vec2> placed;
  for (const fast::Vec2& a : task.moving.vertices) placed.push_back(at + r.apply(a));

  const SvgFrame f = svg_frame(task, v, d, placed);
  std::ostringstream o;
  svg_title(o, f, v, have_at, at);
  svg_scene(o, f, task, v, placed, have_at, at);
  svg_piece_labels(o, f, v);
  svg_overlays(o, f, task, d, placed, have_at);
  svg_legend(o, f, v, d);
  o << "</svg>\n";
  return o.str();
}

}  // namespace gur::cli
