#include "task_report.hpp"

#include "gur/io/json.hpp"

namespace gur::cli {

using gur::fast::Diagnostic;
using gur::fast::Severity;

namespace {

OJson polygon_json(const gur::fast::Polygon& p) {
  OJson vs = OJson::array();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const gur::fast::VertexFeature v = gur::fast::vertex_feature(p, i);
    vs.push_back({{"index", v.index},
                  {"position", {v.p.x, v.p.y}},
                  {"eps", v.eps},
                  {"eps_t", v.eps_t},
                  {"h", v.h},
                  {"gamma", v.gamma}});
  }
  OJson es = OJson::array();
  for (std::size_t j = 0; j < p.size(); ++j) {
    const gur::fast::EdgeFeature e = gur::fast::edge_feature(p, j);
    es.push_back({{"index", e.index},
                  {"from", e.index},
                  {"to", (e.index + 1) % p.size()},
                  {"length", e.length},
                  {"direction", {e.direction.x, e.direction.y}},
                  {"normal", {e.normal.x, e.normal.y}},
                  {"psi", e.psi},
                  {"d", e.d},
                  {"eps", e.eps},
                  {"eps_t", e.eps_t},
                  {"orientation_bounded", e.orientation_bounded}});
  }
  return {{"vertices", vs}, {"edges", es}};
}

}  // namespace

OJson diagnostics_json(std::span<const Diagnostic> ds) {
  OJson arr = OJson::array();
  for (const Diagnostic& d : ds) {
    arr.push_back({{"severity", d.severity == Severity::error ? "error" : "warning"},
                   {"path", d.path},
                   {"code", d.code},
                   {"message", d.message}});
  }
  return arr;
}

bool task_valid(const gur::io::TaskParse& parsed, bool strict) {
  const bool errors = !parsed.ok();
  const bool warnings = !parsed.diagnostics.empty() && !errors;
  return !errors && !(strict && warnings);
}

OJson validate_json(const gur::io::TaskParse& parsed, const std::string& source, bool strict) {
  OJson out = {{"file", source},
               {"valid", task_valid(parsed, strict)},
               {"diagnostics", diagnostics_json(parsed.diagnostics)}};
  if (parsed.ok()) {
    const gur::fast::Task& t = *parsed.task;
    std::size_t vertices = t.moving.size();
    for (const auto& b : t.statics) vertices += b.size();
    out["summary"] = {{"name", t.name},
                      {"vertices", vertices},
                      {"static_objects", t.statics.size()},
                      {"basic_contacts", gur::fast::enumerate_contacts(t).size()}};
  }
  return out;
}

OJson describe_json(const gur::fast::Task& t, const std::string& source) {
  OJson statics = OJson::array();
  for (const gur::fast::Polygon& b : t.statics) statics.push_back(polygon_json(b));
  OJson cs = OJson::array();
  for (const gur::fast::Contact& c : gur::fast::enumerate_contacts(t)) {
    // The label first, then the contact as the task format writes it.
    OJson cj = {{"label", gur::fast::label(c)}};
    const gur::io::Json as_written = gur::io::contact_to_json(c);
    for (auto it = as_written.begin(); it != as_written.end(); ++it) cj[it.key()] = *it;
    cs.push_back(std::move(cj));
  }
  return {{"source", source},  {"name", t.name},
          {"units", t.units},  {"moving", polygon_json(t.moving)},
          {"static", statics}, {"contacts", cs}};
}

}  // namespace gur::cli
