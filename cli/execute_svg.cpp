// The picture of one execution (execute_svg.hpp).
#include "execute_svg.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "gur/fast/cspace.hpp"
#include "gur/fast/slice.hpp"

namespace gur::cli {

namespace {

constexpr const char* kWith = "#1f77b4";
constexpr const char* kWithout = "#ff7f0e";

struct Box {
  double x0, y0, x1, y1;  // data
  double px, py, pw, ph;  // pixels
  double sx(double x) const { return px + (x - x0) / (x1 - x0) * pw; }
  double sy(double y) const { return py + ph - (y - y0) / (y1 - y0) * ph; }
};

void frame(std::ostringstream& os, const Box& b, const std::string& title, const std::string& xl,
           const std::string& yl) {
  os << "<rect x='" << b.px << "' y='" << b.py << "' width='" << b.pw << "' height='" << b.ph
     << "' fill='none' stroke='#999'/>\n";
  os << "<text x='" << b.px << "' y='" << b.py - 8 << "' font-size='13'>" << title << "</text>\n";
  os << "<text x='" << b.px + b.pw / 2 << "' y='" << b.py + b.ph + 28
     << "' font-size='11' text-anchor='middle'>" << xl << "</text>\n";
  os << "<text x='" << b.px - 40 << "' y='" << b.py + b.ph / 2
     << "' font-size='11' text-anchor='middle' transform='rotate(-90 " << b.px - 40 << ' '
     << b.py + b.ph / 2 << ")'>" << yl << "</text>\n";
  for (int k = 0; k <= 4; ++k) {
    double x = b.x0 + (b.x1 - b.x0) * k / 4.0, y = b.y0 + (b.y1 - b.y0) * k / 4.0;
    if (std::abs(x) < 1e-9 * (b.x1 - b.x0)) x = 0.0;  // no "5e-10" for 0
    if (std::abs(y) < 1e-9 * (b.y1 - b.y0)) y = 0.0;
    os << "<text x='" << b.sx(x) << "' y='" << b.py + b.ph + 14
       << "' font-size='10' text-anchor='middle'>" << std::setprecision(3) << x << "</text>\n";
    os << "<text x='" << b.px - 4 << "' y='" << b.sy(y) + 3 << "' font-size='10' text-anchor='end'>"
       << std::setprecision(3) << y << "</text>\n";
  }
}

void polyline(std::ostringstream& os, const Box& b, const std::vector<fast::Vec2>& pts,
              const char* color, double width, const char* dash = nullptr) {
  if (pts.size() < 2) return;
  os << "<polyline fill='none' stroke='" << color << "' stroke-width='" << width << "'";
  if (dash) os << " stroke-dasharray='" << dash << "'";
  os << " points='";
  for (const auto& p : pts) os << b.sx(p.x) << ',' << b.sy(p.y) << ' ';
  os << "'/>\n";
}

/// The C-slice's pieces at φ, clipped to nothing (the box clips by viewport).
void slice(std::ostringstream& os, const Box& b, const fast::Task& t, double phi, const char* color,
           double width, const char* dash) {
  const fast::Slice s = fast::compute_slice(t, phi);
  for (const auto& piece : s.pieces) {
    polyline(os, b, {s.vertices[piece.source].p, s.vertices[piece.target].p}, color, width, dash);
  }
}

/// The distance from c to the actual C-arc of its segment (the nearest of
/// its contacts' actual C-faces), NaN in a free segment.
double arc_distance(const ExecutionPicture& p, const motion::TracePoint& q) {
  const motion::Segment& s = p.plan.segments[q.segment];
  if (s.kind != motion::SegmentKind::carc) return NAN;
  double d = INFINITY;
  for (const auto& c : s.contacts) {
    const auto g = fast::contact_geometry(fast::contact_features(p.actual, c));
    d = std::min(d, std::abs(fast::cface_residual(fast::cface(g, q.actual.phi), q.actual).value));
  }
  return d;
}

/// A time series, thinned to at most ~2000 points.
void series(std::ostringstream& os, const Box& b, const std::vector<motion::TracePoint>& tr,
            const char* color, double (*value)(const ExecutionPicture&, const motion::TracePoint&),
            const ExecutionPicture& p) {
  const std::size_t step = std::max<std::size_t>(1, tr.size() / 2000);
  std::vector<fast::Vec2> pts;
  for (std::size_t i = 0; i < tr.size(); i += step) {
    const double v = value(p, tr[i]);
    if (std::isfinite(v)) {
      pts.push_back({tr[i].t, std::clamp(v, b.y0, b.y1)});
    } else {
      polyline(os, b, pts, color, 1.0);
      pts.clear();
    }
  }
  polyline(os, b, pts, color, 1.0);
}

double force_error(const ExecutionPicture&, const motion::TracePoint& q) {
  return q.loaded ? q.force_error : NAN;
}

}  // namespace

std::string execution_svg(const ExecutionPicture& p) {
  std::ostringstream os;
  os << std::setprecision(6);
  const double W = 1100, H = 560;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
     << "' viewBox='0 0 " << W << ' ' << H
     << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  os << "<text x='20' y='24' font-size='15'>gur execute: " << p.nominal.name
     << ", actual geometry seed " << p.seed << " — <tspan fill='" << kWith
     << "'>with estimation</tspan>, <tspan fill='" << kWithout << "'>without</tspan></text>\n";

  // Panel 1: the C-slice at the plan's orientation, the plan, the trajectories.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& s : p.plan.segments) {
    for (const auto& c : {s.n_i, s.n_g}) {
      x0 = std::min(x0, c.x), x1 = std::max(x1, c.x), y0 = std::min(y0, c.y),
      y1 = std::max(y1, c.y);
    }
  }
  const double span = std::max(x1 - x0, y1 - y0) * 0.6 + 1e-9;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  Box a{cx - span, cy - span, cx + span, cy + span, 70, 50, 440, 440};
  frame(os, a, "C-slice at the plan's orientation: actual (grey), nominal (dashed), plan (black)",
        "x", "y");
  os << "<svg x='" << a.px << "' y='" << a.py << "' width='" << a.pw << "' height='" << a.ph
     << "' viewBox='" << a.px << ' ' << a.py << ' ' << a.pw << ' ' << a.ph
     << "' overflow='hidden'>\n";
  const double phi = p.plan.segments.front().n_i.phi;
  slice(os, a, p.actual, phi, "#888", 2.0, nullptr);
  slice(os, a, p.nominal, phi, "#444", 0.8, "4 3");
  std::vector<fast::Vec2> plan_pts;
  for (const auto& s : p.plan.segments) plan_pts.push_back(s.n_i.position());
  plan_pts.push_back(p.plan.segments.back().n_g.position());
  polyline(os, a, plan_pts, "black", 1.0, "2 2");
  for (const auto* tr : {&p.without, &p.with}) {
    std::vector<fast::Vec2> pts;
    const std::size_t step = std::max<std::size_t>(1, tr->size() / 3000);
    for (std::size_t i = 0; i < tr->size(); i += step) pts.push_back((*tr)[i].actual.position());
    polyline(os, a, pts, tr == &p.with ? kWith : kWithout, 1.5);
  }
  os << "</svg>\n";

  // Panels 2 and 3: the force error and the distance to the actual C-arc.
  double t_end = 1e-9, d_max = 1e-9;
  for (const auto* tr : {&p.with, &p.without}) {
    if (!tr->empty()) t_end = std::max(t_end, tr->back().t);
    for (const auto& q : *tr) {
      const double d = arc_distance(p, q);
      if (std::isfinite(d)) d_max = std::max(d_max, d);
    }
  }
  Box f{0, 0, t_end, 3.0 * p.force, 620, 50, 440, 180};
  frame(os, f, "force error |F_m - F_d| in contact", "t (s)", "force");
  Box d{0, 0, t_end, d_max * 1.05, 620, 310, 440, 180};
  frame(os, d, "distance from c_a to the actual C-arc", "t (s)", "length");
  for (const auto* tr : {&p.without, &p.with}) {
    const char* color = tr == &p.with ? kWith : kWithout;
    series(os, f, *tr, color, force_error, p);
    series(os, d, *tr, color, arc_distance, p);
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace gur::cli
