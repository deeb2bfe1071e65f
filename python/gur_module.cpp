// The Python module `gur` (docs/python.md): tasks (from a dict, a JSON
// string or a file; validate, describe, the default task), the on-line
// estimator of one basic contact, one configuration or an (n, 3) array of
// them per call, and contact identification. Slices, the partition and
// execution are gur_module_slices.cpp. Bad tasks, contacts and tolerances
// raise gur.TaskError, a ValueError carrying the JSON path of the error.
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gur/fast.hpp"
#include "gur/io/json.hpp"
#include "gur/io/query.hpp"
#include "gur/io/task_io.hpp"
#include "module.hpp"
#include "task_report.hpp"

namespace gur::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kBuiltInSource = "<built-in peg-in-hole>";

/// The class gur.TaskError (created when the module is initialized; the
/// module keeps it alive).
PyObject* g_task_error = nullptr;

/// The status names as interned Python strings, indexed by EstimatorStatus.
constexpr std::size_t kStatusCount = 5;
std::array<PyObject*, kStatusCount> g_status_names{};

const char* const kTaskErrorCode = R"(
class TaskError(ValueError):
    """A task, contact, plan or tolerance gur refuses.

    ``path`` is the JSON path of the first error ("static[0].vertices[3][1]",
    "contact", "sensing.delta_p"; "" for the document as a whole, e.g. a file
    that cannot be read), ``message`` what is wrong, ``code`` the diagnostic's
    code ("not_finite", "invalid_label", ...), and ``errors`` every error as
    (path, code, message) tuples, in document order. ``str(e)`` is
    "path: message".
    """

    def __init__(self, path, message, code="", errors=()):
        super().__init__(f"{path}: {message}" if path else message)
        self.path = path
        self.message = message
        self.code = code
        self.errors = list(errors)
)";

void translate_task_error(const TaskError& e) {
  py::list errors;
  for (const fast::Diagnostic& d : e.diagnostics) {
    if (d.severity == fast::Severity::error)
      errors.append(py::make_tuple(d.path, d.code, d.message));
  }
  const fast::Diagnostic* first = nullptr;
  for (const fast::Diagnostic& d : e.diagnostics) {
    if (d.severity == fast::Severity::error) {
      first = &d;
      break;
    }
  }
  const fast::Diagnostic fallback{fast::Severity::error, "", "invalid", "invalid input"};
  if (!first) first = &fallback;
  py::object cls = py::reinterpret_borrow<py::object>(g_task_error);
  py::object inst = cls(first->path, first->message, first->code, errors);
  PyErr_SetObject(g_task_error, inst.ptr());
}

std::string type_name(const py::handle& obj) {
  return py::str(py::type::handle_of(obj).attr("__name__"));
}

/// The text of a Python dict as JSON (json.dumps; a value JSON cannot hold
/// is a TaskError at the document).
std::string dict_json(const py::handle& d) {
  static const py::handle dumps = json_function("dumps");
  try {
    return py::str(dumps(d, py::arg("allow_nan") = false));
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError)) throw;
    throw_task_error("", "not_json", std::string("not representable as JSON: ") + e.what());
  }
}

nlohmann::json json_of(const py::handle& obj) {
  std::vector<fast::Diagnostic> ds;
  auto j = io::parse_json(dict_json(obj), ds);
  if (!j) throw TaskError{std::move(ds)};
  return std::move(*j);
}

py::array_t<double> points_array(const std::vector<fast::Vec2>& ps) {
  py::array_t<double> a({static_cast<py::ssize_t>(ps.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = ps[i].x;
    w(static_cast<py::ssize_t>(i), 1) = ps[i].y;
  }
  return a;
}

py::object point_or_none(bool has, fast::Vec2 p) {
  if (!has) return py::none();
  return py::make_tuple(p.x, p.y);
}

// ---------------------------------------------------------------------------
// The estimator

struct PyEstimator {
  fast::ContactEstimator est;
  fast::SensingTolerance sensing;
};

fast::Contact contact_from(const py::handle& obj, const fast::Task& task) {
  if (py::isinstance<py::str>(obj)) {
    const std::string text = py::str(obj);
    const auto c = fast::parse_label(text);
    if (!c) {
      throw_task_error("contact", "invalid_label",
                       "\"" + text +
                           "\" is not a contact label (\"B:A.v<i>-B<k>.e<j>\" or "
                           "\"A:A.e<i>-B<k>.v<j>\")");
    }
    if (!fast::in_range(task, *c)) {
      throw_task_error(
          "contact", "contact_out_of_range",
          "contact " + text + " names a vertex, edge or object the task does not have");
    }
    return *c;
  }
  if (py::isinstance<py::dict>(obj)) {
    std::vector<fast::Diagnostic> ds;
    const auto c = io::contact_from_json(json_of(obj), task, ds, "contact");
    if (!c) throw TaskError{std::move(ds)};
    return *c;
  }
  throw py::type_error("a contact is a label (\"B:A.v0-B0.e5\") or a dict, not " + type_name(obj));
}

const char* error_path(fast::EstimatorError e) {
  switch (e) {
    case fast::EstimatorError::invalid_sensing:
      return "sensing";
    case fast::EstimatorError::invalid_task:
    case fast::EstimatorError::none:
      return "";
    case fast::EstimatorError::contact_out_of_range:
    case fast::EstimatorError::invalid_label:
    case fast::EstimatorError::invalid_features:
      break;
  }
  return "contact";
}

PyEstimator make_estimator(const py::handle& task_obj, const py::handle& contact,
                           const py::handle& sensing) {
  const PyTask t = task_from(task_obj);
  const fast::Contact c = contact_from(contact, t.task);
  const fast::SensingTolerance s = sensing_from(sensing, "sensing");
  auto made = fast::ContactEstimator::create(t.task, c, fast::EstimatorOptions{s});
  if (!made) throw_task_error(error_path(made.error), fast::to_string(made.error), made.message);
  return PyEstimator{std::move(*made.estimator), s};
}

/// x, y, phi of a 3-sequence; false when `obj` is not a tuple of 3.
bool tuple_config(const py::handle& obj, fast::Config& c) {
  if (!PyTuple_Check(obj.ptr()) || PyTuple_GET_SIZE(obj.ptr()) != 3) return false;
  double v[3];
  for (Py_ssize_t i = 0; i < 3; ++i) {
    v[i] = PyFloat_AsDouble(PyTuple_GET_ITEM(obj.ptr(), i));
    if (v[i] == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  }
  c = {v[0], v[1], v[2]};
  return true;
}

py::handle status_name(fast::EstimatorStatus s) {
  return py::handle(g_status_names[static_cast<std::size_t>(s)]).inc_ref();
}

/// The columns of the batch result, each written per step.
struct Columns {
  explicit Columns(py::ssize_t n)
      : status(n),
        accepted(n),
        beta_range({n, py::ssize_t{2}}),
        beta_range_err({n, py::ssize_t{2}}),
        beta_e(n),
        beta_e_err(n),
        vertex_estimate({n, py::ssize_t{2}}),
        vertex_estimate_err(n),
        vertex_radius(n),
        vertex_radius_err(n),
        vertex_estimate_t({n, py::ssize_t{2}}),
        vertex_estimate_t_err(n),
        edge_psi(n),
        edge_psi_err(n),
        edge_d(n),
        edge_d_err(n),
        d_f(n),
        d_f_err(n) {}
  py::array_t<std::uint8_t> status;
  py::array_t<std::uint32_t> accepted;
  py::array_t<double> beta_range, beta_range_err, beta_e, beta_e_err;
  py::array_t<double> vertex_estimate, vertex_estimate_err, vertex_radius, vertex_radius_err;
  py::array_t<double> vertex_estimate_t, vertex_estimate_t_err;
  py::array_t<double> edge_psi, edge_psi_err, edge_d, edge_d_err, d_f, d_f_err;

  py::dict dict() const {
    py::dict d;
    d["status"] = status;
    d["accepted"] = accepted;
    d["beta_range"] = beta_range;
    d["beta_range_err"] = beta_range_err;
    d["beta_e"] = beta_e;
    d["beta_e_err"] = beta_e_err;
    d["vertex_estimate"] = vertex_estimate;
    d["vertex_estimate_err"] = vertex_estimate_err;
    d["vertex_radius"] = vertex_radius;
    d["vertex_radius_err"] = vertex_radius_err;
    d["vertex_estimate_T"] = vertex_estimate_t;
    d["vertex_estimate_T_err"] = vertex_estimate_t_err;
    d["edge_psi"] = edge_psi;
    d["edge_psi_err"] = edge_psi_err;
    d["edge_d"] = edge_d;
    d["edge_d_err"] = edge_d_err;
    d["d_f"] = d_f;
    d["d_f_err"] = d_f_err;
    return d;
  }
};

/// Every row of `cs` observed in order; after each, the state's estimates
/// (what `gur eval` reports per step; NaN where it writes null because
/// nothing has been accepted yet, or for vertex_estimate_T of type-A).
py::dict observe_rows(fast::ContactEstimator& est, const py::array_t<double>& cs) {
  const auto in = cs.unchecked<2>();
  const py::ssize_t n = in.shape(0);
  Columns out(n);
  auto status = out.status.mutable_unchecked<1>();
  auto accepted = out.accepted.mutable_unchecked<1>();
  auto br = out.beta_range.mutable_unchecked<2>();
  auto br_err = out.beta_range_err.mutable_unchecked<2>();
  auto be = out.beta_e.mutable_unchecked<1>();
  auto be_err = out.beta_e_err.mutable_unchecked<1>();
  auto ve = out.vertex_estimate.mutable_unchecked<2>();
  auto ve_err = out.vertex_estimate_err.mutable_unchecked<1>();
  auto vr = out.vertex_radius.mutable_unchecked<1>();
  auto vr_err = out.vertex_radius_err.mutable_unchecked<1>();
  auto vt = out.vertex_estimate_t.mutable_unchecked<2>();
  auto vt_err = out.vertex_estimate_t_err.mutable_unchecked<1>();
  auto psi = out.edge_psi.mutable_unchecked<1>();
  auto psi_err = out.edge_psi_err.mutable_unchecked<1>();
  auto d = out.edge_d.mutable_unchecked<1>();
  auto d_err = out.edge_d_err.mutable_unchecked<1>();
  auto df = out.d_f.mutable_unchecked<1>();
  auto df_err = out.d_f_err.mutable_unchecked<1>();
  const bool type_b = est.type() == fast::ContactType::B;
  for (py::ssize_t i = 0; i < n; ++i) {
    status(i) = static_cast<std::uint8_t>(est.observe({in(i, 0), in(i, 1), in(i, 2)}));
    accepted(i) = est.observations();
    const bool empty = est.beta_range().outer.empty();
    const fast::Bounded lo = est.beta_m(), hi = est.beta_M(), e = est.beta_e();
    br(i, 0) = empty ? kNaN : lo.value;
    br(i, 1) = empty ? kNaN : hi.value;
    br_err(i, 0) = lo.err;
    br_err(i, 1) = hi.err;
    be(i) = e.value;
    be_err(i) = e.err;
    if (est.has_estimate()) {
      const fast::ContactVertex& cv = est.vertex();
      ve(i, 0) = cv.estimate.p.x;
      ve(i, 1) = cv.estimate.p.y;
      ve_err(i) = cv.estimate.err;
      vr(i) = cv.radius.value;
      vr_err(i) = cv.radius.err;
      if (type_b) {
        const fast::PointInT t = est.vertex_estimate_T();
        vt(i, 0) = t.p.p.x;
        vt(i, 1) = t.p.p.y;
        vt_err(i) = t.p.err;
      } else {
        vt(i, 0) = vt(i, 1) = vt_err(i) = kNaN;
      }
      const fast::Bounded p = est.edge_psi(), dd = est.edge_d(), f = est.d_f();
      psi(i) = p.value;
      psi_err(i) = p.err;
      d(i) = dd.value;
      d_err(i) = dd.err;
      df(i) = f.value;
      df_err(i) = f.err;
    } else {
      ve(i, 0) = ve(i, 1) = ve_err(i) = vr(i) = vr_err(i) = kNaN;
      vt(i, 0) = vt(i, 1) = vt_err(i) = kNaN;
      psi(i) = psi_err(i) = d(i) = d_err(i) = df(i) = df_err(i) = kNaN;
    }
  }
  return out.dict();
}

py::object observe(PyEstimator& self, const py::handle& c) {
  fast::Config one;
  if (tuple_config(c, one))
    return py::reinterpret_steal<py::object>(status_name(self.est.observe(one)));
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(c);
  if (!a) {
    PyErr_Clear();
    throw py::type_error("observe() takes (x, y, phi) or an (n, 3) array, not " + type_name(c));
  }
  if (a.ndim() == 1 && a.shape(0) == 3) {
    const double* p = a.data();
    return py::reinterpret_steal<py::object>(status_name(self.est.observe({p[0], p[1], p[2]})));
  }
  if (a.ndim() == 2 && a.shape(1) == 3) return observe_rows(self.est, a);
  std::string shape = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
  throw py::value_error("observe() takes (x, y, phi) or an (n, 3) array, not an array of shape " +
                        shape + (a.ndim() == 1 ? ",)" : ")"));
}

void bind_estimator(py::module_& m) {
  py::class_<PyEstimator>(m, "ContactEstimator",
                          R"(The on-line estimator of one basic contact (docs/estimator.md).

ContactEstimator(task, contact, *, sensing=(0.0, 0.0))

task: a gur.Task, or anything gur.Task() reads (dict, JSON string, path); None
is the built-in task. contact: a label ("B:A.v0-B0.e5") or a dict as the task
format writes it ({"type": "B", "vertex": 0, "object": 0, "edge": 5}).
sensing: the sensing tolerance (delta_p, delta_phi) of docs/spec.md section 6,
or a dict {"delta_p": ..., "delta_phi": ...}; (0, 0) is the paper's exact
readings. Raises gur.TaskError (path "contact", "sensing.delta_p", ...) when
refused.

observe(c) takes one configuration and returns its status; observe(array of
shape (n, 3)) observes every row in order and returns a dict of numpy arrays.
The state is read through read-only properties; every estimate has an a
priori error bound in the property of the same name ending in _err.)")
      .def(py::init(&make_estimator), py::arg("task"), py::arg("contact"), py::kw_only(),
           py::arg("sensing") = py::none())
      .def("observe", &observe, py::arg("c"), R"(Observe contact configurations.

observe((x, y, phi)) -> str: one observed configuration c_o (a tuple, list or
array of three floats; phi in radians); returns the status ("ok",
"inconsistent_vertex", "inconsistent_beta", "invalid_input", "uncertain").
Anything but "ok" leaves the state unchanged.

observe(cs) -> dict: cs an array of shape (n, 3), observed row by row. Returns
numpy arrays of length n, each row the state after that step (what `gur eval`
reports per step): "status" (uint8 codes, names in gur.STATUS_NAMES),
"accepted" (observations accepted so far), "beta_range" (n, 2) [beta_m,
beta_M], "beta_e", "vertex_estimate" (n, 2) in {W}, "vertex_radius",
"vertex_estimate_T" (n, 2) in {T} (type-B; NaN for type-A), "edge_psi",
"edge_d", "d_f", and for each its bound under the key + "_err". Values that
do not exist yet (no observation accepted) are NaN.)")
      .def(
          "reset", [](PyEstimator& self) { self.est.reset(); },
          "Forget every observation: back to the state after construction.")
      .def_property_readonly(
          "contact", [](const PyEstimator& s) { return fast::label(s.est.contact()); },
          "The contact's label.")
      .def_property_readonly(
          "type",
          [](const PyEstimator& s) { return s.est.type() == fast::ContactType::B ? "B" : "A"; },
          "\"A\" (edge of A against a vertex of B) or \"B\" (vertex of A against an edge of B).")
      .def_property_readonly(
          "sensing",
          [](const PyEstimator& s) {
            return py::make_tuple(s.sensing.delta_p, s.sensing.delta_phi);
          },
          "The sensing tolerance (delta_p, delta_phi) it was built with.")
      .def_property_readonly(
          "beta_max", [](const PyEstimator& s) { return s.est.beta_max().value.value; },
          "beta_max (10)-(11) of the contact edge, radians.")
      .def_property_readonly(
          "beta_max_err", [](const PyEstimator& s) { return s.est.beta_max().value.err; },
          "The bound of beta_max.")
      .def_property_readonly(
          "observations", [](const PyEstimator& s) { return s.est.observations(); },
          "Observations accepted since construction or reset().")
      .def_property_readonly(
          "has_estimate", [](const PyEstimator& s) { return s.est.has_estimate(); },
          "Whether an observation has been accepted.")
      .def_property_readonly(
          "last_observation",
          [](const PyEstimator& s) -> py::object {
            if (!s.est.has_estimate()) return py::none();
            const fast::Config& c = s.est.last_observation();
            return py::make_tuple(c.x, c.y, c.phi);
          },
          "The latest accepted configuration (x, y, phi), or None.")
      .def_property_readonly(
          "beta_range",
          [](const PyEstimator& s) -> py::object {
            if (s.est.beta_range().outer.empty()) return py::none();
            return py::make_tuple(s.est.beta_m().value, s.est.beta_M().value);
          },
          "The hull [beta_m, beta_M] of R_beta accumulated so far (radians).")
      .def_property_readonly(
          "beta_range_err",
          [](const PyEstimator& s) {
            return py::make_tuple(s.est.beta_m().err, s.est.beta_M().err);
          },
          "The bounds of beta_m and beta_M.")
      .def_property_readonly(
          "beta_set",
          [](const PyEstimator& s) {
            py::list l;
            const fast::BetaSet& o = s.est.beta_range().outer;
            for (std::size_t i = 0; i < o.n; ++i) l.append(py::make_tuple(o.iv[i].lo, o.iv[i].hi));
            return l;
          },
          "R_beta's outer enclosure as a list of disjoint intervals (lo, hi).")
      .def_property_readonly(
          "beta_e", [](const PyEstimator& s) { return s.est.beta_e().value; },
          "beta_e (28): the estimated orientation deviation of the contact edge.")
      .def_property_readonly(
          "beta_e_err", [](const PyEstimator& s) { return s.est.beta_e().err; },
          "The bound of beta_e.")
      .def_property_readonly(
          "vertex_estimate",
          [](const PyEstimator& s) {
            return point_or_none(s.est.has_estimate(), s.est.vertex_estimate().p);
          },
          "The contact vertex estimate V_e in {W} (15), or None before any observation.")
      .def_property_readonly(
          "vertex_estimate_err", [](const PyEstimator& s) { return s.est.vertex_estimate().err; },
          "The Euclidean bound of vertex_estimate.")
      .def_property_readonly(
          "vertex_radius", [](const PyEstimator& s) { return s.est.vertex_radius().value; },
          "The inscribed radius r* of V_v and E(0) of the latest observation.")
      .def_property_readonly(
          "vertex_radius_err", [](const PyEstimator& s) { return s.est.vertex_radius().err; },
          "The bound of vertex_radius.")
      .def_property_readonly(
          "vertex_estimate_T",
          [](const PyEstimator& s) {
            return point_or_none(s.est.has_estimate() && s.est.type() == fast::ContactType::B,
                                 s.est.vertex_estimate_T().p.p);
          },
          "V_e in {T} (16), type-B only (None otherwise).")
      .def_property_readonly(
          "vertex_estimate_T_err",
          [](const PyEstimator& s) { return s.est.vertex_estimate_T().p.err; },
          "The bound of vertex_estimate_T.")
      .def_property_readonly(
          "edge_psi", [](const PyEstimator& s) { return s.est.edge_psi().value; },
          "The estimated edge's normal angle psi + beta_e ({W} for type-B, {T} for type-A).")
      .def_property_readonly(
          "edge_psi_err", [](const PyEstimator& s) { return s.est.edge_psi().err; },
          "The bound of edge_psi.")
      .def_property_readonly(
          "edge_d", [](const PyEstimator& s) { return s.est.edge_d().value; },
          "The estimated edge's distance d_e (29)-(30).")
      .def_property_readonly(
          "edge_d_err", [](const PyEstimator& s) { return s.est.edge_d().err; },
          "The bound of edge_d.")
      .def_property_readonly(
          "d_f", [](const PyEstimator& s) { return s.est.d_f().value; },
          "d_fe(phi_o) of the modified C-face at the latest observation (31)-(33).")
      .def_property_readonly(
          "d_f_err", [](const PyEstimator& s) { return s.est.d_f().err; }, "The bound of d_f.")
      .def("__repr__", [](const PyEstimator& s) {
        return "<gur.ContactEstimator " + fast::label(s.est.contact()) + ", " +
               std::to_string(s.est.observations()) + " observations>";
      });
}

// ---------------------------------------------------------------------------
// Identification

struct PyIdentifier {
  fast::ContactIdentifier id;
};

PyIdentifier make_identifier(const py::handle& task_obj, const py::handle& sensing) {
  const PyTask t = task_from(task_obj);
  const fast::SensingTolerance s = sensing_from(sensing, "sensing");
  auto made = fast::ContactIdentifier::create(t.task, fast::EstimatorOptions{s});
  if (!made) throw_task_error(error_path(made.error), fast::to_string(made.error), made.message);
  return PyIdentifier{std::move(*made.identifier)};
}

py::dict verdict_dict(const fast::ContactVerdict& v) {
  py::dict d;
  d["contact"] = fast::label(v.contact);
  d["verdict"] = fast::to_string(v.verdict);
  d["test"] = fast::to_string(v.test);
  d["amount"] = v.amount;
  d["threshold"] = v.threshold;
  d["region"] = fast::to_string(v.region);
  d["distance"] = v.distance.value;
  d["distance_err"] = v.distance.err;
  d["radius_sum"] = v.radius_sum;
  d["range"] = fast::to_string(v.range);
  d["range_hull"] = py::make_tuple(v.range_hull.lo, v.range_hull.hi);
  d["beta_max"] = v.beta_max;
  d["free_side"] = fast::to_string(v.free_side);
  d["interior_angle"] = v.interior_angle;
  d["explanation"] = fast::explain(v);
  return d;
}

py::list identify(const PyIdentifier& self, const py::handle& c) {
  fast::Config cfg;
  if (!tuple_config(c, cfg)) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(c);
    if (!a || a.ndim() != 1 || a.shape(0) != 3) {
      PyErr_Clear();
      throw py::type_error("identify() takes one configuration (x, y, phi)");
    }
    cfg = {a.data()[0], a.data()[1], a.data()[2]};
  }
  std::vector<fast::ContactVerdict> out(self.id.size());
  const fast::IdentifySummary s = self.id.identify(cfg, out);
  if (s.status != fast::IdentifyStatus::ok) {
    throw py::value_error(std::string("identify(): the configuration is refused: ") +
                          fast::to_string(s.input));
  }
  py::list l;
  for (const auto& v : out) l.append(verdict_dict(v));
  return l;
}

void bind_identifier(py::module_& m) {
  py::class_<PyIdentifier>(m, "ContactIdentifier",
                           R"(Contact identification (docs/estimator.md, "Contact identification").

ContactIdentifier(task, *, sensing=(0.0, 0.0)): every basic contact of the
task prepared once. identify((x, y, phi)) classifies each of them at one
observed configuration: a list of dicts, in the order of `contacts`, with
"contact" (label), "verdict" ("compatible", "excluded", "uncertain"), "test"
(the deciding test), "amount", "threshold", "region", "distance",
"distance_err", "radius_sum", "range", "range_hull", "beta_max", "free_side",
"interior_angle" and "explanation" (a sentence).)")
      .def(py::init(&make_identifier), py::arg("task"), py::kw_only(),
           py::arg("sensing") = py::none())
      .def("identify", &identify, py::arg("c"), "The verdict on every basic contact at c.")
      .def_property_readonly(
          "contacts",
          [](const PyIdentifier& s) {
            py::list l;
            for (const auto& c : s.id.contacts()) l.append(fast::label(c));
            return l;
          },
          "The basic contacts' labels, in the order identify() reports them.")
      .def_property_readonly(
          "sensing",
          [](const PyIdentifier& s) {
            return py::make_tuple(s.id.sensing().delta_p, s.id.sensing().delta_phi);
          },
          "The sensing tolerance (delta_p, delta_phi).");
}

// ---------------------------------------------------------------------------
// Tasks

py::object diagnostics_list(const std::vector<fast::Diagnostic>& ds) {
  return to_python(cli::diagnostics_json(ds));
}

void bind_task(py::module_& m) {
  py::class_<PyTask>(m, "Task", R"(A gur-task/1 task (docs/task-format.md), parsed and validated.

Task(source): source is a dict (the JSON document as Python objects), a JSON
string (its first non-blank character is "{"), a file path (str or
os.PathLike) or another Task. Raises gur.TaskError, with the JSON path of the
first error in .path and every error in .errors, when the task is not usable;
warnings are kept in .warnings.)")
      .def(py::init([](const py::handle& source) {
             if (source.is_none()) throw py::type_error("Task(None): use gur.default_task()");
             return task_from(source);
           }),
           py::arg("source"))
      .def_static(
          "from_json",
          [](const std::string& text) {
            io::TaskParse p = io::parse_task(text);
            if (!p.ok()) throw TaskError{std::move(p.diagnostics)};
            return PyTask{std::move(*p.task), "<json>", std::move(p.diagnostics)};
          },
          py::arg("text"), "The task of a JSON text.")
      .def_static(
          "from_file",
          [](const py::object& path) {
            return task_from(py::module_::import("os").attr("fspath")(path));
          },
          py::arg("path"), "The task in a file.")
      .def_static(
          "from_dict", [](const py::dict& d) { return task_from(d); }, py::arg("d"),
          "The task of a dict (the JSON document as Python objects).")
      .def_property_readonly(
          "name", [](const PyTask& t) { return t.task.name; }, "The task's name.")
      .def_property_readonly(
          "units", [](const PyTask& t) { return t.task.units; }, "The length unit.")
      .def_property_readonly(
          "source", [](const PyTask& t) { return t.source; },
          "Where it came from: a path, \"<dict>\", \"<json>\" or \"<built-in peg-in-hole>\".")
      .def_property_readonly(
          "warnings", [](const PyTask& t) { return diagnostics_list(t.warnings); },
          "The validation's warnings: dicts of severity, path, code, message.")
      .def_property_readonly(
          "moving", [](const PyTask& t) { return points_array(t.task.moving.vertices); },
          "The moving object A's vertices in {T}, an (n, 2) array.")
      .def_property_readonly(
          "statics",
          [](const PyTask& t) {
            py::list l;
            for (const auto& b : t.task.statics) {
              l.append(points_array(b.vertices));
            }
            return l;
          },
          "The static objects B_k's vertices in {W}, one (n, 2) array each.")
      .def_property_readonly(
          "contacts",
          [](const PyTask& t) {
            py::list l;
            for (const auto& c : fast::enumerate_contacts(t.task)) l.append(fast::label(c));
            return l;
          },
          "Every basic contact's label.")
      .def(
          "to_json", [](const PyTask& t, int indent) { return io::serialize_task(t.task, indent); },
          py::kw_only(), py::arg("indent") = 2, "The task as gur-task/1 JSON text.")
      .def(
          "to_dict",
          [](const PyTask& t) {
            static const py::handle loads = json_function("loads");
            return loads(io::serialize_task(t.task, -1));
          },
          "The task as a dict (Task(task.to_dict()) == task).")
      .def("__eq__",
           [](const PyTask& a, const py::object& b) {
             return py::isinstance<PyTask>(b) && a.task == b.cast<const PyTask&>().task;
           })
      .def("__repr__", [](const PyTask& t) {
        return "<gur.Task \"" + t.task.name + "\" from " + t.source + ">";
      });
}

}  // namespace

[[noreturn]] void throw_task_error(std::string path, std::string code, std::string message) {
  throw TaskError{{{fast::Severity::error, std::move(path), std::move(code), std::move(message)}}};
}

io::TaskParse parse_task_source(const py::handle& obj, std::string& source) {
  if (py::isinstance<PyTask>(obj)) {
    const PyTask& t = obj.cast<const PyTask&>();
    source = t.source;
    return io::parse_task(io::serialize_task(t.task));
  }
  if (py::isinstance<py::dict>(obj)) {
    source = "<dict>";
    return io::parse_task(dict_json(obj));
  }
  py::object text = py::reinterpret_borrow<py::object>(obj);
  const bool is_str = py::isinstance<py::str>(obj);
  if (!is_str) {
    if (!py::hasattr(obj, "__fspath__")) {
      throw py::type_error("a task is a dict, a JSON string, a file path or a gur.Task, not " +
                           type_name(obj));
    }
    text = py::module_::import("os").attr("fspath")(obj);
    if (!py::isinstance<py::str>(text)) throw py::type_error("a task's path must be a str path");
  }
  const std::string s = py::str(text);
  const std::size_t first = s.find_first_not_of(" \t\r\n");
  if (is_str && first != std::string::npos && s[first] == '{') {
    source = "<json>";
    return io::parse_task(s);
  }
  source = s;
  return io::read_task_file(s);
}

PyTask task_from(const py::handle& obj) {
  if (obj.is_none()) {
    auto p = io::parse_task(cli::kDefaultTaskJson);
    return PyTask{std::move(*p.task), kBuiltInSource, std::move(p.diagnostics)};
  }
  if (py::isinstance<PyTask>(obj)) return obj.cast<PyTask>();
  std::string source;
  io::TaskParse p = parse_task_source(obj, source);
  if (!p.ok()) throw TaskError{std::move(p.diagnostics)};
  return PyTask{std::move(*p.task), std::move(source), std::move(p.diagnostics)};
}

fast::SensingTolerance sensing_from(const py::handle& obj, const char* name) {
  if (obj.is_none()) return {};
  fast::SensingTolerance s;
  if (py::isinstance<py::dict>(obj)) {
    std::vector<fast::Diagnostic> ds;
    const auto t = io::sensing_from_json(json_of(obj), ds, name);
    if (!t) throw TaskError{std::move(ds)};
    return *t;
  }
  try {
    const auto v = obj.cast<std::vector<double>>();
    if (v.size() != 2) throw py::cast_error();
    s = {v[0], v[1]};
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(name) +
                         " is (delta_p, delta_phi) or {\"delta_p\": ..., \"delta_phi\": ...}");
  }
  std::string key;
  if (const std::string why = io::sensing_refusal(s, key); !why.empty()) {
    throw_task_error(std::string(name) + "." + key, "invalid_sensing", why);
  }
  return s;
}

py::object to_python(const cli::OJson& j) {
  static const py::handle loads = json_function("loads");
  return loads(j.dump());
}

}  // namespace gur::python

namespace py = pybind11;
using namespace gur;

PYBIND11_MODULE(gur, m) {
  m.doc() =
      "gur: certified on-line geometric uncertainty reduction for planar compliant motion "
      "(docs/python.md).";
  m.attr("__version__") = GUR_VERSION;
  py::exec(python::kTaskErrorCode, m.attr("__dict__"));
  python::g_task_error = m.attr("TaskError").ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const python::TaskError& e) {
      python::translate_task_error(e);
    }
  });
  py::tuple names(python::kStatusCount);
  for (std::size_t i = 0; i < python::kStatusCount; ++i) {
    PyObject* s = PyUnicode_FromString(fast::to_string(static_cast<fast::EstimatorStatus>(i)));
    if (!s) throw py::error_already_set();
    PyUnicode_InternInPlace(&s);
    python::g_status_names[i] = s;  // the module's for its lifetime
    names[i] = py::reinterpret_borrow<py::object>(s);
  }
  m.attr("STATUS_NAMES") = names;

  python::bind_task(m);
  python::bind_estimator(m);
  python::bind_identifier(m);
  python::bind_slices(m);

  m.def(
      "default_task", [] { return python::task_from(py::none()); },
      "The built-in peg-in-hole task (examples/peg-in-hole.json).");
  m.def(
      "validate",
      [](const py::handle& source, bool strict) {
        std::string name;
        const io::TaskParse p = source.is_none() ? io::parse_task(cli::kDefaultTaskJson)
                                                 : python::parse_task_source(source, name);
        if (source.is_none()) name = "<built-in peg-in-hole>";
        return python::to_python(cli::validate_json(p, name, strict));
      },
      py::arg("source"), py::kw_only(), py::arg("strict") = false,
      R"(Check a task: the report `gur validate --json` writes, as a dict.

{"file", "valid", "diagnostics": [{"severity", "path", "code", "message"}],
"summary" (when the task is usable)}. Never raises for a bad task (that is
what the report is for); strict=True makes warnings errors.)");
  m.def(
      "describe",
      [](const py::handle& task) {
        const python::PyTask t = python::task_from(task);
        return python::to_python(cli::describe_json(t.task, t.source));
      },
      py::arg("task") = py::none(),
      R"(A task's features and basic contacts: what `gur describe --json` writes, as a dict.

{"source", "name", "units", "moving", "static", "contacts"}; None describes
the built-in task. Raises gur.TaskError for a bad task.)");
}
