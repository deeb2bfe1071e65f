// The gur-task/1 document as JSON values: reading with shape and type checks
// (then gur::fast::validate_polygon and validate_static_layout for the
// geometry and the values), and writing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "gur/io/json.hpp"
#include "json_reader.hpp"

namespace gur::io {

using gur::fast::Config;
using gur::fast::Contact;
using gur::fast::ContactType;
using gur::fast::Diagnostic;
using gur::fast::Polygon;
using gur::fast::RadiiForm;
using gur::fast::Severity;
using gur::fast::Task;
using gur::fast::Vec2;

namespace {

using detail::kNaN;
using detail::quoted_list;
using Reader = detail::JsonReader;

struct PolygonRead {
  Polygon poly;
  RadiiForm form;
};

// eps or eps_t: one number for every vertex, or an array of one per vertex.
// Unreadable entries become NaN (validate_polygon then skips them; its
// non-finite findings are dropped as repeats of ours).
void read_radii(Reader& r, const Json& obj, const char* key, const std::string& path, std::size_t n,
                bool n_known, std::vector<double>& radii, bool& scalar) {
  const std::string p = path_key(path, key);
  const auto it = obj.find(key);
  scalar = true;
  if (it == obj.end()) {
    radii.assign(n, kNaN);  // missing_key was reported
    return;
  }
  if (it->is_number()) {
    radii.assign(n, r.number(*it, p));
    return;
  }
  if (!it->is_array()) {
    r.wrong_type(p, "a number or an array of numbers (one per vertex)", *it);
    radii.assign(n, kNaN);
    return;
  }
  scalar = false;
  radii.clear();
  radii.reserve(it->size());
  for (std::size_t i = 0; i < it->size(); ++i)
    radii.push_back(r.number((*it)[i], path_index(p, i)));
  if (n_known && it->size() != n) {
    r.error(p, "wrong_length",
            "has " + std::to_string(it->size()) + " entries, expected " + std::to_string(n) +
                " (one per vertex)");
  }
}

PolygonRead read_polygon(Reader& r, const Json& j, const std::string& path) {
  PolygonRead out;
  if (!r.object(j, path, "an object with \"vertices\", \"eps\" and \"eps_t\"",
                {"vertices", "eps", "eps_t"}, {"vertices", "eps", "eps_t"})) {
    return out;
  }
  const std::string vpath = path_key(path, "vertices");
  bool n_known = false;
  if (const auto it = j.find("vertices"); it != j.end()) {
    if (!it->is_array()) {
      r.wrong_type(vpath, "an array of [x, y] pairs", *it);
    } else {
      n_known = true;
      out.poly.vertices.reserve(it->size());
      for (std::size_t i = 0; i < it->size(); ++i) {
        const Json& v = (*it)[i];
        const std::string p = path_index(vpath, i);
        Vec2 q{kNaN, kNaN};
        if (!v.is_array()) {
          r.wrong_type(p, "a pair [x, y]", v);
        } else if (v.size() != 2) {
          r.error(p, "wrong_length",
                  "expected a pair [x, y], got an array of " + std::to_string(v.size()));
        } else {
          q = {r.number(v[0], path_index(p, 0)), r.number(v[1], path_index(p, 1))};
        }
        out.poly.vertices.push_back(q);
      }
    }
  }
  // Without readable vertices, size the radii by the first array given, so
  // that their values are still checked.
  std::size_t n = out.poly.vertices.size();
  if (!n_known) {
    for (const char* k : {"eps", "eps_t"}) {
      if (const auto it = j.find(k); it != j.end() && it->is_array()) {
        n = it->size();
        break;
      }
    }
    out.poly.vertices.assign(n, Vec2{kNaN, kNaN});
  }
  read_radii(r, j, "eps", path, n, n_known, out.poly.eps, out.form.eps_scalar);
  read_radii(r, j, "eps_t", path, n, n_known, out.poly.eps_t, out.form.eps_t_scalar);
  return out;
}

// Whether `path` is `prefix` or lies inside it ("a.b[1]" inside "a.b").
bool within_path(std::string_view path, std::string_view prefix) {
  if (path.substr(0, prefix.size()) != prefix) return false;
  if (path.size() == prefix.size() || prefix.empty()) return true;
  return path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

// The component prefixes of a path, shortest first, the path itself last.
std::vector<std::string_view> prefixes(std::string_view p) {
  std::vector<std::string_view> out;
  bool quoted = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == '"' && (i == 0 || p[i - 1] != '\\')) quoted = !quoted;
    if (!quoted && i > 0 && (p[i] == '.' || p[i] == '[')) out.push_back(p.substr(0, i));
  }
  out.push_back(p);
  return out;
}

void append(std::vector<Diagnostic>& to, std::vector<Diagnostic>&& from) {
  to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

Json radii_json(const std::vector<double>& r, bool scalar) {
  if (scalar) return Json(r[0]);
  Json a = Json::array();
  for (const double x : r) a.push_back(x);
  return a;
}

Json polygon_json(const Polygon& p) {
  const RadiiForm form = gur::fast::radii_form(p);
  Json vs = Json::array();
  for (const Vec2 v : p.vertices) vs.push_back(Json::array({v.x, v.y}));
  return Json{{"vertices", std::move(vs)},
              {"eps", radii_json(p.eps, form.eps_scalar)},
              {"eps_t", radii_json(p.eps_t, form.eps_t_scalar)}};
}

}  // namespace

std::vector<Diagnostic> drop_repeats(std::vector<Diagnostic> findings,
                                     const std::vector<Diagnostic>& earlier) {
  std::set<std::string, std::less<>> paths;
  for (const Diagnostic& d : earlier) {
    if (d.severity == Severity::error) paths.insert(d.path);
  }
  if (paths.empty()) return findings;
  std::vector<Diagnostic> kept;
  kept.reserve(findings.size());
  for (Diagnostic& d : findings) {
    bool repeat = false;
    for (const std::string_view p : prefixes(d.path)) repeat = repeat || paths.contains(p);
    if (!repeat) kept.push_back(std::move(d));
  }
  return kept;
}

std::optional<Task> task_from_json(const Json& j, std::vector<Diagnostic>& out,
                                   const std::string& base) {
  std::vector<Diagnostic> io;
  Reader r{io};
  if (!r.object(j, base, "an object (a gur-task/1 document)",
                {"format", "name", "units", "moving", "static"}, {"format", "moving", "static"})) {
    append(out, std::move(io));
    return std::nullopt;
  }

  // Absurd sizes first, before building anything proportional to them.
  {
    std::size_t total = 0;
    auto count = [&](const Json& poly, const std::string& path) {
      if (!poly.is_object()) return false;
      const auto it = poly.find("vertices");
      if (it == poly.end() || !it->is_array()) return false;
      total += it->size();
      if (total <= gur::fast::kMaxTotalVertices) return false;
      r.error(path_key(path, "vertices"), "too_many_vertices",
              "the task has more than " + std::to_string(gur::fast::kMaxTotalVertices) +
                  " vertices (the limit, gur::fast::kMaxTotalVertices); gur refuses it");
      return true;
    };
    bool over = false;
    if (const auto m = j.find("moving"); m != j.end()) over = count(*m, path_key(base, "moving"));
    if (const auto s = j.find("static"); !over && s != j.end() && s->is_array()) {
      for (std::size_t k = 0; k < s->size() && !over; ++k) {
        over = count((*s)[k], path_index(path_key(base, "static"), k));
      }
    }
    if (over) {
      append(out, std::move(io));
      return std::nullopt;
    }
  }

  Task task;
  if (const auto it = j.find("format"); it != j.end()) {
    const std::string p = path_key(base, "format");
    if (!it->is_string()) {
      r.wrong_type(p, "the string \"gur-task/1\"", *it);
    } else if (it->get_ref<const std::string&>() != "gur-task/1") {
      r.error(p, "bad_format",
              "expected \"gur-task/1\", got " + describe_value(*it) +
                  " (this version of gur reads gur-task/1 only)");
    }
  }
  if (const auto it = j.find("name"); it != j.end()) {
    if (auto s = r.label(*it, path_key(base, "name"))) task.name = std::move(*s);
  }
  if (const auto it = j.find("units"); it != j.end()) {
    if (auto s = r.label(*it, path_key(base, "units"))) task.units = std::move(*s);
  }

  struct Read {
    std::string path;
    RadiiForm form;
    std::ptrdiff_t which;  // -1: the moving polygon, k: static object k
  };
  std::vector<Read> polys;
  if (const auto it = j.find("moving"); it != j.end()) {
    const std::string p = path_key(base, "moving");
    PolygonRead pr = read_polygon(r, *it, p);
    task.moving = std::move(pr.poly);
    polys.push_back({p, pr.form, -1});
  }
  const std::string spath = path_key(base, "static");
  if (const auto it = j.find("static"); it != j.end()) {
    if (!it->is_array()) {
      r.wrong_type(spath, "an array of static objects", *it);
    } else if (it->empty()) {
      r.error(spath, "no_static_objects",
              "expected at least one static object, got an empty array");
    } else {
      task.statics.reserve(it->size());
      for (std::size_t k = 0; k < it->size(); ++k) {
        const std::string p = path_index(spath, k);
        PolygonRead pr = read_polygon(r, (*it)[k], p);
        task.statics.push_back(std::move(pr.poly));
        polys.push_back({p, pr.form, static_cast<std::ptrdiff_t>(k)});
      }
    }
  }

  // The values and the geometry, where they could be read. Non-finite
  // values are placeholders for what was reported above.
  std::vector<Diagnostic> checks;
  for (const Read& pr : polys) {
    const Polygon& poly =
        pr.which < 0 ? task.moving : task.statics[static_cast<std::size_t>(pr.which)];
    std::vector<Diagnostic> ds = gur::fast::validate_polygon(poly, pr.path, pr.form);
    std::erase_if(ds, [](const Diagnostic& d) { return d.code == "non_finite"; });
    append(checks, std::move(ds));
  }
  checks = drop_repeats(std::move(checks), io);
  append(io, std::move(checks));
  const bool statics_ok =
      !task.statics.empty() && std::none_of(io.begin(), io.end(), [&](const Diagnostic& d) {
        return d.severity == Severity::error && within_path(d.path, spath);
      });
  if (statics_ok) {
    std::vector<Diagnostic> layout = gur::fast::validate_static_layout(task.statics);
    if (!base.empty()) {
      for (Diagnostic& d : layout) d.path = base + "." + d.path;
    }
    append(io, std::move(layout));
  }
  gur::fast::sort_by_path(io);
  const bool ok = !gur::fast::has_errors(io);
  append(out, std::move(io));
  if (!ok) return std::nullopt;
  return task;
}

Json task_to_json(const Task& task) {
  Json statics = Json::array();
  for (const Polygon& p : task.statics) statics.push_back(polygon_json(p));
  return Json{{"format", "gur-task/1"},
              {"name", task.name},
              {"units", task.units},
              {"moving", polygon_json(task.moving)},
              {"static", std::move(statics)}};
}

std::optional<Contact> contact_from_json(const Json& j, const Task& task,
                                         std::vector<Diagnostic>& out, const std::string& base) {
  std::vector<Diagnostic> ds;
  Reader r{ds};
  if (!r.object(j, base, "a contact {\"type\": \"A\" or \"B\", \"vertex\", \"object\", \"edge\"}",
                {"type", "vertex", "object", "edge"}, {"type", "vertex", "object", "edge"})) {
    append(out, std::move(ds));
    return std::nullopt;
  }
  Contact c;
  std::optional<ContactType> type;
  if (const auto it = j.find("type"); it != j.end()) {
    const std::string p = path_key(base, "type");
    const char* const expected =
        "\"B\" (a vertex of A against an edge of B) or \"A\" (an edge of A against a vertex of B)";
    if (!it->is_string()) {
      r.wrong_type(p, expected, *it);
    } else if (*it == "A") {
      type = ContactType::A;
    } else if (*it == "B") {
      type = ContactType::B;
    } else {
      r.error(p, "bad_contact_type",
              std::string("expected ") + expected + ", got " + describe_value(*it));
    }
  }
  auto read = [&](const char* key) -> std::optional<std::uint64_t> {
    const auto it = j.find(key);
    if (it == j.end()) return std::nullopt;
    return r.index(*it, path_key(base, key));
  };
  const auto vertex = read("vertex");
  const auto object = read("object");
  const auto edge = read("edge");
  auto range = [](std::size_t n) {
    return n == 0 ? std::string("there is none") : "valid range 0.." + std::to_string(n - 1);
  };
  bool object_ok = false;
  if (object) {
    if (*object >= task.statics.size()) {
      r.error(path_key(base, "object"), "index_out_of_range",
              "static object " + std::to_string(*object) + " does not exist: the task has " +
                  std::to_string(task.statics.size()) + " (" + range(task.statics.size()) + ")");
    } else {
      object_ok = true;
    }
  }
  if (type) {
    const std::size_t na = task.moving.size();
    // type B: vertex of A, edge of B_k; type A: edge of A, vertex of B_k.
    const bool b = *type == ContactType::B;
    const std::string a_what = b ? "vertex" : "edge";
    const std::string b_what = b ? "edge" : "vertex";
    const auto& a_index = b ? vertex : edge;
    const auto& b_index = b ? edge : vertex;
    auto plural = [](const std::string& what, std::size_t n) {
      if (n == 1) return what;
      return what == "vertex" ? std::string("vertices") : what + "s";
    };
    if (a_index && *a_index >= na) {
      r.error(path_key(base, a_what), "index_out_of_range",
              a_what + " " + std::to_string(*a_index) + " of A does not exist: A has " +
                  std::to_string(na) + " " + plural(a_what, na) + " (" + range(na) + ")");
    }
    if (b_index && object_ok) {
      const std::size_t nb = task.statics[*object].size();
      if (*b_index >= nb) {
        r.error(path_key(base, b_what), "index_out_of_range",
                b_what + " " + std::to_string(*b_index) + " of static[" + std::to_string(*object) +
                    "] does not exist: it has " + std::to_string(nb) + " " + plural(b_what, nb) +
                    " (" + range(nb) + ")");
      }
    }
  }
  const bool ok = ds.empty();
  append(out, std::move(ds));
  if (!ok || !type || !vertex || !object || !edge) return std::nullopt;
  c.type = *type;
  c.vertex = static_cast<std::uint32_t>(*vertex);
  c.object = static_cast<std::uint32_t>(*object);
  c.edge = static_cast<std::uint32_t>(*edge);
  return c;
}

Json contact_to_json(const Contact& c) {
  if (c.type == ContactType::B) {
    return Json{{"type", "B"}, {"vertex", c.vertex}, {"object", c.object}, {"edge", c.edge}};
  }
  return Json{{"type", "A"}, {"edge", c.edge}, {"object", c.object}, {"vertex", c.vertex}};
}

std::optional<Config> config_from_json(const Json& j, std::vector<Diagnostic>& out,
                                       const std::string& base) {
  std::vector<Diagnostic> ds;
  Reader r{ds};
  if (!j.is_array()) {
    r.wrong_type(base, "a configuration [x, y, phi]", j);
  } else if (j.size() != 3) {
    r.error(base, "wrong_length",
            "expected a configuration [x, y, phi] (3 numbers), got an array of " +
                std::to_string(j.size()));
  } else {
    const Config c{r.number(j[0], path_index(base, 0)), r.number(j[1], path_index(base, 1)),
                   r.number(j[2], path_index(base, 2))};
    if (ds.empty()) return c;
  }
  append(out, std::move(ds));
  return std::nullopt;
}

Json config_to_json(const Config& c) { return Json::array({c.x, c.y, c.phi}); }

}  // namespace gur::io
