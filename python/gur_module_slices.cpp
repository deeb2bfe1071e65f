// The Python module's off-line part (docs/python.md): the float C-slice at
// one orientation (its pieces, C-edges and free cells as numpy arrays, its
// JSON and SVG as `gur slice` writes them), the float partition's C-item
// table (`gur partition --float --json`), and, in builds with gur::sim, the
// closed-loop execution of `gur execute --json`. The JSON and SVG come from
// the commands' own code (cli/slice_view.cpp, slice_svg.cpp,
// execute_run.cpp): they cannot drift from the program's.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gur/fast/slice.hpp"
#include "gur/fast/slice_partition.hpp"
#include "module.hpp"
#include "slice_view.hpp"

#ifdef GUR_HAVE_SIM
#include "execute_run.hpp"
#include "gur/io/plan_io.hpp"
#include "gur/motion/plan_check.hpp"
#endif

namespace gur::python {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct PySlice {
  fast::Task task;
  double phi = 0.0;
  fast::Slice slice;
  cli::SliceView view;
  /// Indices into the vertices of C_contact's C-edges (vertices of a piece
  /// holding two or more basic contacts), as `gur slice` lists them.
  std::vector<std::uint32_t> cedges;
};

std::vector<std::string> labels(const std::vector<fast::Contact>& cs) {
  std::vector<std::string> out;
  for (const auto& c : cs) out.push_back(fast::label(c));
  return out;
}

PySlice make_slice(const py::handle& task, double phi) {
  if (!std::isfinite(phi)) throw py::value_error("slice(): phi must be a finite angle (radians)");
  PySlice s;
  s.task = task_from(task).task;
  s.phi = phi;
  s.slice = fast::compute_slice(s.task, phi);
  s.view = cli::view_of(s.task, s.slice, phi);
  std::vector<char> used(s.slice.vertices.size(), 0);
  for (const auto& p : s.slice.pieces) used[p.source] = used[p.target] = 1;
  for (std::uint32_t i = 0; i < s.slice.vertices.size(); ++i) {
    if (used[i] && s.slice.vertices[i].contacts.size() >= 2) s.cedges.push_back(i);
  }
  return s;
}

template <typename T>
py::array_t<T> table(std::size_t rows, std::size_t cols) {
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}

py::array_t<double> vertices_array(const PySlice& s) {
  auto a = table<double>(s.slice.vertices.size(), 2);
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.slice.vertices.size(); ++i) {
    w(i, 0) = s.slice.vertices[i].p.x;
    w(i, 1) = s.slice.vertices[i].p.y;
  }
  return a;
}

py::dict cells_dict(const fast::Slice& s) {
  const std::size_t n = s.cells.size();
  py::array_t<double> x_left(n), x_right(n), x_err(n);
  py::array_t<std::int32_t> bottom(n), top(n);
  py::array_t<std::uint32_t> component(n);
  auto sample = table<double>(n, 2);
  auto y = table<double>(n, 4);
  auto xl = x_left.mutable_unchecked<1>();
  auto xr = x_right.mutable_unchecked<1>();
  auto xe = x_err.mutable_unchecked<1>();
  auto b = bottom.mutable_unchecked<1>();
  auto t = top.mutable_unchecked<1>();
  auto c = component.mutable_unchecked<1>();
  auto sp = sample.mutable_unchecked<2>();
  auto yy = y.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const fast::FreeCell& f = s.cells[i];
    xl(i) = f.left_unbounded ? -kInf : f.x_left;
    xr(i) = f.right_unbounded ? kInf : f.x_right;
    xe(i) = f.x_err;
    b(i) = f.bottom;
    t(i) = f.top;
    c(i) = f.component;
    sp(i, 0) = f.sample.x;
    sp(i, 1) = f.sample.y;
    yy(i, 0) = f.y_bottom_left;
    yy(i, 1) = f.y_bottom_right;
    yy(i, 2) = f.y_top_left;
    yy(i, 3) = f.y_top_right;
  }
  py::dict d;
  d["x_left"] = x_left;
  d["x_right"] = x_right;
  d["x_err"] = x_err;
  d["bottom"] = bottom;
  d["top"] = top;
  d["sample"] = sample;
  d["y"] = y;
  d["component"] = component;
  return d;
}

std::string slice_svg(const PySlice& s, const py::object& view, const py::object& at) {
  cli::DrawOptions d;
  if (!view.is_none()) {
    const auto v = view.cast<std::vector<double>>();
    if (v.size() != 4 || !(v[2] > v[0]) || !(v[3] > v[1])) {
      throw py::value_error("svg(): view is (x0, y0, x1, y1) with x0 < x1 and y0 < y1");
    }
    d.has_view = true;
    d.view_x0 = v[0], d.view_y0 = v[1], d.view_x1 = v[2], d.view_y1 = v[3];
  }
  if (!at.is_none()) {
    const auto v = at.cast<std::vector<double>>();
    if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1])) {
      throw py::value_error("svg(): at is (x, y), finite");
    }
    d.has_at = true;
    d.at = {v[0], v[1]};
  }
  return cli::slice_svg(s.task, s.view, d);
}

void bind_slice(py::module_& m) {
  py::class_<PySlice>(m, "Slice",
                      R"(The float C-slice of a task at one orientation (docs/cell-partition.md).

Made by gur.slice(task, phi). Arrays: vertices (k, 2) with vertex_err and
vertex_contacts; pieces (m, 2) indices into vertices (source, target; CB on
the left) with piece_contacts and piece_uncertain; cedges, the indices of the
C-edges (vertices of C_contact where two or more basic contacts hold) with
cedge_points and cedge_contacts; candidates (labels) with candidate_segments
(c, 2, 2); cells, the free cells of the vertical decomposition, a dict of
arrays; free_adjacency and contact_adjacency (a, 3). svg() draws it,
to_dict() is `gur slice --float --json`'s "float" object.)")
      .def_property_readonly(
          "phi", [](const PySlice& s) { return s.phi; }, "The orientation, radians.")
      .def_property_readonly(
          "uncertain", [](const PySlice& s) { return s.slice.uncertain; },
          "Whether some decision was within its error bound of a tie.")
      .def_property_readonly(
          "uncertain_decisions", [](const PySlice& s) { return s.slice.uncertain_decisions; },
          "How many decisions were.")
      .def_property_readonly("vertices", &vertices_array,
                             "The vertices of C_contact, an (k, 2) array of (x, y).")
      .def_property_readonly(
          "vertex_err",
          [](const PySlice& s) {
            py::array_t<double> a(s.slice.vertices.size());
            auto w = a.mutable_unchecked<1>();
            for (std::size_t i = 0; i < s.slice.vertices.size(); ++i)
              w(i) = s.slice.vertices[i].err;
            return a;
          },
          "The bound of each vertex's coordinates.")
      .def_property_readonly(
          "vertex_contacts",
          [](const PySlice& s) {
            py::list l;
            for (const auto& v : s.slice.vertices) l.append(labels(v.contacts));
            return l;
          },
          "The basic contacts holding at each vertex.")
      .def_property_readonly(
          "pieces",
          [](const PySlice& s) {
            auto a = table<std::uint32_t>(s.slice.pieces.size(), 2);
            auto w = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < s.slice.pieces.size(); ++i) {
              w(i, 0) = s.slice.pieces[i].source;
              w(i, 1) = s.slice.pieces[i].target;
            }
            return a;
          },
          "The pieces of C_contact: (m, 2) indices (source, target) into vertices.")
      .def_property_readonly(
          "piece_contacts",
          [](const PySlice& s) {
            py::list l;
            for (const auto& p : s.slice.pieces) l.append(fast::label(p.contact));
            return l;
          },
          "The basic contact of each piece.")
      .def_property_readonly(
          "piece_uncertain",
          [](const PySlice& s) {
            py::array_t<bool> a(s.slice.pieces.size());
            auto w = a.mutable_unchecked<1>();
            for (std::size_t i = 0; i < s.slice.pieces.size(); ++i)
              w(i) = s.slice.pieces[i].uncertain;
            return a;
          },
          "Whether each piece is uncertain.")
      .def_property_readonly(
          "cedges",
          [](const PySlice& s) {
            py::array_t<std::uint32_t> a(s.cedges.size());
            auto w = a.mutable_unchecked<1>();
            for (std::size_t i = 0; i < s.cedges.size(); ++i) w(i) = s.cedges[i];
            return a;
          },
          "The C-edges: indices into vertices of the vertices of C_contact where two or more "
          "basic contacts hold.")
      .def_property_readonly(
          "cedge_points",
          [](const PySlice& s) {
            auto a = table<double>(s.cedges.size(), 2);
            auto w = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < s.cedges.size(); ++i) {
              w(i, 0) = s.slice.vertices[s.cedges[i]].p.x;
              w(i, 1) = s.slice.vertices[s.cedges[i]].p.y;
            }
            return a;
          },
          "The C-edges' positions, a (c, 2) array.")
      .def_property_readonly(
          "cedge_contacts",
          [](const PySlice& s) {
            py::list l;
            for (auto i : s.cedges) l.append(labels(s.slice.vertices[i].contacts));
            return l;
          },
          "The basic contacts holding at each C-edge.")
      .def_property_readonly(
          "candidates",
          [](const PySlice& s) {
            py::list l;
            for (const auto& c : s.slice.candidates) l.append(fast::label(c.contact));
            return l;
          },
          "The candidate C-face segments' labels.")
      .def_property_readonly(
          "candidate_segments",
          [](const PySlice& s) {
            const std::size_t n = s.slice.candidates.size();
            py::array_t<double> a({static_cast<py::ssize_t>(n), py::ssize_t{2}, py::ssize_t{2}});
            auto w = a.mutable_unchecked<3>();
            for (std::size_t i = 0; i < n; ++i) {
              const auto& c = s.slice.candidates[i];
              w(i, 0, 0) = c.source.x, w(i, 0, 1) = c.source.y;
              w(i, 1, 0) = c.target.x, w(i, 1, 1) = c.target.y;
            }
            return a;
          },
          "Each candidate's (source, target) points, a (c, 2, 2) array.")
      .def_property_readonly(
          "cells", [](const PySlice& s) { return cells_dict(s.slice); },
          "The free cells: x_left, x_right (-inf/inf when unbounded), x_err, bottom, top (piece "
          "indices, -1 for none), sample (n, 2), y (n, 4) (bottom-left, bottom-right, top-left, "
          "top-right), component.")
      .def_property_readonly(
          "free_adjacency",
          [](const PySlice& s) {
            auto a = table<std::uint32_t>(s.slice.free_adjacency.size(), 3);
            auto w = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < s.slice.free_adjacency.size(); ++i) {
              const auto& x = s.slice.free_adjacency[i];
              w(i, 0) = x.a, w(i, 1) = x.b, w(i, 2) = x.wall;
            }
            return a;
          },
          "G_free's arcs: (cell a, cell b, wall).")
      .def_property_readonly(
          "contact_adjacency",
          [](const PySlice& s) {
            auto a = table<std::uint32_t>(s.slice.contact_adjacency.size(), 3);
            auto w = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < s.slice.contact_adjacency.size(); ++i) {
              const auto& x = s.slice.contact_adjacency[i];
              w(i, 0) = x.a, w(i, 1) = x.b, w(i, 2) = x.vertex;
            }
            return a;
          },
          "G_contact's arcs: (piece a, piece b, vertex).")
      .def_property_readonly(
          "free_components", [](const PySlice& s) { return s.slice.free_components; },
          "Connected components of G_free.")
      .def_property_readonly(
          "contact_components", [](const PySlice& s) { return s.slice.contact_components; },
          "Connected components of G_contact.")
      .def("svg", &slice_svg, py::kw_only(), py::arg("view") = py::none(),
           py::arg("at") = py::none(),
           R"(The slice drawn as `gur slice --float --svg` draws it: an SVG document (str).

view: the window (x0, y0, x1, y1) of {W} (default: all of it); at: where A's
reference point is drawn (default: the C-edge deepest in a slot).)")
      .def(
          "to_dict", [](const PySlice& s) { return to_python(cli::float_slice_json(s.slice)); },
          "The slice as `gur slice --float --json` writes it (its \"float\" object).")
      .def("__repr__", [](const PySlice& s) {
        return "<gur.Slice at phi=" + py::repr(py::float_(s.phi)).cast<std::string>() + ": " +
               std::to_string(s.slice.pieces.size()) + " pieces, " +
               std::to_string(s.cedges.size()) + " C-edges, " +
               std::to_string(s.slice.cells.size()) + " free cells>";
      });

  m.def("slice", &make_slice, py::arg("task"), py::arg("phi"),
        R"(The float C-slice of a task (None: the built-in one) at orientation phi (radians).)");
  m.def(
      "partition",
      [](const py::handle& task) {
        const fast::Task t = task_from(task).task;
        fast::Partition p;
        {
          py::gil_scoped_release nogil;
          p = fast::compute_partition(t);
        }
        return to_python(cli::float_partition_json(p));
      },
      py::arg("task") = py::none(),
      R"(The float partition of the circle of orientations and its C-item table, as `gur partition --float --json` writes it (its "float" object).

{"uncertain", "uncertain_decisions", "breakpoints", "samples", "items":
[{"face", "edge_from", "edge_to", "full_circle", "from", "to", "phi_from",
"phi_to", "sample_phi", "uncertain"}], "stats"}.)");
}

#ifdef GUR_HAVE_SIM

/// The plan: a dict, a JSON string, a file path, or None for the built-in
/// task's plan; checked against the task (TaskError with every issue's path).
motion::Plan plan_from(const py::handle& obj, bool builtin_task, const fast::Task& task) {
  io::PlanParse parsed;
  if (obj.is_none()) {
    if (!builtin_task) {
      throw py::value_error(
          "execute(): plan is needed for a task other than the built-in one (`gur plan` finds "
          "one)");
    }
    parsed = io::parse_plan(cli::kDefaultPlanJson);
  } else if (py::isinstance<py::dict>(obj)) {
    static const py::handle dumps = json_function("dumps");
    parsed = io::parse_plan(py::str(dumps(obj)).cast<std::string>());
  } else {
    py::object text = py::reinterpret_borrow<py::object>(obj);
    const bool is_str = py::isinstance<py::str>(obj);
    if (!is_str) text = py::module_::import("os").attr("fspath")(obj);
    const std::string s = py::str(text);
    const std::size_t first = s.find_first_not_of(" \t\r\n");
    parsed = is_str && first != std::string::npos && s[first] == '{' ? io::parse_plan(s)
                                                                     : io::read_plan_file(s);
  }
  if (!parsed.ok()) throw TaskError{std::move(parsed.diagnostics)};
  const auto issues = motion::check_plan(*parsed.plan, task);
  if (!issues.empty()) {
    TaskError e;
    for (const auto& i : issues)
      e.diagnostics.push_back({fast::Severity::error, i.path, "plan", i.message});
    throw e;
  }
  return *parsed.plan;
}

py::object execute(const py::handle& task, const py::handle& plan, std::uint64_t runs,
                   std::uint64_t seed, const std::string& estimation, double mu,
                   const py::handle& sensing, const py::handle& reading, std::uint64_t jobs) {
  if (runs < 1 || runs > 100000) throw py::value_error("execute(): runs is 1 to 100000");
  if (estimation != "on" && estimation != "off" && estimation != "both") {
    throw py::value_error("execute(): estimation is \"on\", \"off\" or \"both\"");
  }
  if (!(mu >= 0.0 && mu <= 2.0)) throw py::value_error("execute(): mu is within [0, 2]");
  if (jobs > 1024) throw py::value_error("execute(): jobs is at most 1024");
  const PyTask t = task_from(task);
  cli::ExecuteRequest r;
  r.runs = runs;
  r.seed = seed;
  r.with = estimation != "off";
  r.without = estimation != "on";
  r.mu = mu;
  r.jobs = jobs;
  if (!sensing.is_none()) r.sensing = sensing_from(sensing, "sensing");
  if (!reading.is_none()) r.reading = sensing_from(reading, "reading");
  cli::ExecuteSetup s;
  s.nominal = t.task;
  s.task_source = t.source;
  s.plan = plan_from(plan, task.is_none(), t.task);
  if (const std::string why = cli::make_setup(r, s); !why.empty()) {
    throw py::value_error("execute(): " + why);
  }
  std::vector<cli::RunResult> results;
  {
    py::gil_scoped_release nogil;
    results = cli::run_all(r, s);
  }
  for (const cli::RunResult& x : results) {
    if (!x.error.empty()) {
      throw std::runtime_error("execute(): run with seed " + std::to_string(x.seed) + ": " +
                               x.error);
    }
  }
  return to_python(cli::execute_json(r, s, results, cli::outcome_of(s, results)));
}

#endif

}  // namespace

void bind_slices(py::module_& m) {
  bind_slice(m);
#ifdef GUR_HAVE_SIM
  m.def(
      "execute", &execute, py::arg("task") = py::none(), py::kw_only(),
      py::arg("plan") = py::none(), py::arg("runs") = 8, py::arg("seed") = 1,
      py::arg("estimation") = "both", py::arg("mu") = 0.3, py::arg("sensing") = py::none(),
      py::arg("reading") = py::none(), py::arg("jobs") = 0,
      R"(Execute a plan in closed loop in the MuJoCo world (docs/execution.md): what `gur execute --json` writes, as a dict.

task None with plan None is the built-in peg-in-hole and its plan; another
task needs its plan (a dict, JSON string or path, gur-plan/1). runs actual
geometries from seed, estimation "on", "off" or "both", friction mu, the
controller's sensing tolerance and the readings' error bound as (delta_p,
delta_phi) (None: the defaults scaled with A's size), jobs threads (0: one
per core of the affinity mask). Returns {"task", "runs": [{"seed", "with": {metrics}, "without":
{metrics}}], "summary", "penetration_max", "settings"}.)");
#endif
}

}  // namespace gur::python
