#include "eval_exact.hpp"

#include <cmath>
#include <exception>
#include <string>

#include "gur/io/json.hpp"

#ifdef GUR_HAVE_EXACT
#include "gur/compare/slice_check.hpp"
#include "gur/exact/slice.hpp"
#include "gur/exact/slice_partition.hpp"
#include "gur/fast/slice.hpp"
#include "gur/fast/slice_partition.hpp"
#include "slice_view.hpp"
#endif

namespace gur::cli {

using gur::fast::Diagnostic;
using gur::fast::Severity;
using gur::io::OrderedJson;

namespace {

OrderedJson refuse(std::string path, std::string code, std::string message, int& exit_code) {
  exit_code = 2;
  return gur::io::error_answer(
      {{Severity::error, std::move(path), std::move(code), std::move(message)}});
}

}  // namespace

#ifndef GUR_HAVE_EXACT

OrderedJson answer_exact_query(const gur::io::QueryEnvelope& env, int& exit_code,
                               const gur::fast::Budget&) {
  return refuse(env.body_path, "exact_unavailable",
                "\"" + env.body_path +
                    "\" queries need the exact reference, and this gur was built with "
                    "GUR_BUILD_EXACT=OFF",
                exit_code);
}

#else

namespace {

namespace ex = gur::exact;

OrderedJson num(double v) { return std::isfinite(v) ? OrderedJson(v) : OrderedJson(nullptr); }

OrderedJson rational(const ex::Rational& r) { return r.str(); }

OrderedJson point(const ex::Point& p) {
  return {{"approx", {num(p.x.value), num(p.y.value)}}, {"exact", {rational(p.x), rational(p.y)}}};
}

OrderedJson labels(const std::vector<gur::fast::Contact>& cs) {
  OrderedJson a = OrderedJson::array();
  for (const auto& c : cs) a.push_back(gur::fast::label(c));
  return a;
}

OrderedJson algebraic(const ex::AlgebraicT& t) {
  return {{"t", num(t.t)}, {"phi", num(t.phi)}, {"exact", t.str()}};
}

// The orientation of a slice query: {"phi": double} (the slice is taken at
// the rational t = tan(φ/2) nearest φ within `tolerance`, default 1e-12),
// or {"t": "p/q" | "inf"} exactly.
bool half_angle_of(const gur::io::Json& body, const std::string& base, ex::HalfAngle& out,
                   std::vector<Diagnostic>& ds) {
  if (!body.is_object()) {
    ds.push_back({Severity::error, base, "wrong_type",
                  "expected an object {\"phi\": radians} or {\"t\": \"p/q\"}, got " +
                      gur::io::describe_value(body)});
    return false;
  }
  for (auto it = body.begin(); it != body.end(); ++it) {
    if (it.key() != "phi" && it.key() != "t" && it.key() != "tolerance") {
      ds.push_back({Severity::error, gur::io::path_key(base, it.key()), "unknown_key",
                    "unknown key \"" + gur::io::sanitize_utf8(it.key()) +
                        "\" (expected one of phi, t, tolerance)"});
    }
  }
  if (gur::fast::has_errors(ds)) return false;
  const bool has_phi = body.contains("phi");
  const bool has_t = body.contains("t");
  if (has_phi == has_t) {
    ds.push_back({Severity::error, base, has_phi ? "conflicting_keys" : "missing_key",
                  "give exactly one of \"phi\" (radians) and \"t\" (tan(phi/2), exact)"});
    return false;
  }
  double tol = 1e-12;
  if (body.contains("tolerance")) {
    const auto& tj = body.at("tolerance");
    if (!tj.is_number() || !(tj.get<double>() > 0.0) || !std::isfinite(tj.get<double>())) {
      ds.push_back({Severity::error, gur::io::path_key(base, "tolerance"), "wrong_type",
                    "expected a positive finite number, got " + gur::io::describe_value(tj)});
      return false;
    }
    tol = tj.get<double>();
  }
  try {
    if (has_phi) {
      const auto& pj = body.at("phi");
      if (!pj.is_number() || !std::isfinite(pj.get<double>())) {
        ds.push_back({Severity::error, gur::io::path_key(base, "phi"), "wrong_type",
                      "expected a finite number (radians), got " + gur::io::describe_value(pj)});
        return false;
      }
      out = ex::HalfAngle::near(pj.get<double>(), tol);
    } else {
      const auto& tj = body.at("t");
      if (!tj.is_string()) {
        ds.push_back({Severity::error, gur::io::path_key(base, "t"), "wrong_type",
                      "expected a string \"p/q\", a decimal or \"inf\", got " +
                          gur::io::describe_value(tj)});
        return false;
      }
      const auto& text = tj.get_ref<const std::string&>();
      if (text.size() > kMaxTChars) {
        ds.push_back({Severity::error, gur::io::path_key(base, "t"), "too_large",
                      std::to_string(text.size()) + " characters; an exact t has at most " +
                          std::to_string(kMaxTChars)});
        return false;
      }
      out = ex::HalfAngle::parse(text);
    }
  } catch (const std::exception& e) {
    ds.push_back({Severity::error, gur::io::path_key(base, has_phi ? "phi" : "t"), "invalid_value",
                  e.what()});
    return false;
  }
  return true;
}

OrderedJson slice_json(const ex::Slice& s, const gur::io::Json& body) {
  OrderedJson out;
  if (body.contains("phi")) out["phi"] = body.at("phi");
  out["t"] = s.t.str();
  out["phi_exact_t"] = num(s.t.phi());
  out["cos"] = rational(s.cos);
  out["sin"] = rational(s.sin);
  OrderedJson cands = OrderedJson::array();
  for (const auto& c : s.candidates) {
    cands.push_back({{"contact", gur::fast::label(c.contact)},
                     {"source", point(c.source)},
                     {"target", point(c.target)}});
  }
  out["candidates"] = cands;
  OrderedJson vs = OrderedJson::array();
  for (const auto& v : s.vertices) {
    vs.push_back({{"point", point(v.p)},
                  {"contacts", labels(v.contacts)},
                  {"cedge", v.contacts.size() >= 2},
                  {"isolated", v.isolated}});
  }
  out["vertices"] = vs;
  OrderedJson ps = OrderedJson::array();
  for (const auto& p : s.pieces) {
    ps.push_back({{"source", p.source},
                  {"target", p.target},
                  {"contacts", labels(p.contacts)},
                  {"kind", p.kind == ex::PieceKind::boundary ? "boundary" : "channel"}});
  }
  out["pieces"] = ps;
  OrderedJson cells = OrderedJson::array();
  for (const auto& c : s.cells) {
    cells.push_back({{"x_left", c.left_unbounded ? OrderedJson(nullptr) : rational(c.x_left)},
                     {"x_right", c.right_unbounded ? OrderedJson(nullptr) : rational(c.x_right)},
                     {"bottom", c.bottom},
                     {"top", c.top},
                     {"sample", point(c.sample)},
                     {"component", c.component}});
  }
  out["free_cells"] = cells;
  OrderedJson fa = OrderedJson::array();
  for (const auto& a : s.free_adjacency)
    fa.push_back({{"a", a.a}, {"b", a.b}, {"x", rational(a.x)}});
  out["free_adjacency"] = fa;
  OrderedJson ca = OrderedJson::array();
  for (const auto& a : s.contact_adjacency) {
    ca.push_back({{"a", a.a}, {"b", a.b}, {"vertex", a.vertex}});
  }
  out["contact_adjacency"] = ca;
  out["free_components"] = s.free_components;
  out["contact_components"] = s.contact_components;
  return out;
}

OrderedJson partition_json(const ex::Partition& p) {
  OrderedJson crit = OrderedJson::array();
  for (const auto& c : p.critical) {
    OrderedJson ev = OrderedJson::array();
    for (const auto e : c.events) ev.push_back(gur::fast::to_string(e));
    OrderedJson j = algebraic(c.t);
    j["events"] = ev;
    crit.push_back(std::move(j));
  }
  OrderedJson items = OrderedJson::array();
  for (const auto& it : p.items) {
    OrderedJson j = {{"face", labels(it.face)},
                     {"edge_from", labels(it.edge_from)},
                     {"edge_to", labels(it.edge_to)},
                     {"full_circle", it.full_circle}};
    if (!it.full_circle) {
      j["from"] = algebraic(it.from);
      j["to"] = algebraic(it.to);
      j["from_closed"] = it.from_closed;
      j["to_closed"] = it.to_closed;
    }
    j["sample_t"] = it.sample.str();
    items.push_back(std::move(j));
  }
  return {{"critical", crit}, {"items", items}};
}

OrderedJson check_json(const gur::compare::SliceReport& r) {
  OrderedJson out;
  for (std::size_t q = 0; q < gur::compare::kSliceQuantityCount; ++q) {
    const auto& c = r.counts[q];
    if (c.checks == 0) continue;
    out[std::string(gur::compare::to_string(static_cast<gur::compare::SliceQuantity>(q)))] = {
        {"checks", c.checks},
        {"certified", c.certified},
        {"uncertain", c.uncertain},
        {"violations", c.violations}};
  }
  out["violations"] = r.violations;
  return out;
}

}  // namespace

OrderedJson slice_answer(const gur::fast::Task& task, const ex::Slice& s,
                         const gur::io::Json& body) {
  OrderedJson out = slice_json(s, body);
  const gur::compare::FloatRotation fr = gur::compare::float_rotation(s);
  const gur::fast::Slice fl = gur::fast::compute_slice(task, fr.r, fr.err);
  out["float"] = float_slice_json(fl);
  out["check"] = check_json(gur::compare::check_slice(s, fl));
  return out;
}

OrderedJson partition_answer(const gur::fast::Task& task, const ex::Partition& p,
                             const gur::fast::Budget& budget) {
  OrderedJson out = partition_json(p);
  const gur::fast::Partition fl = gur::fast::compute_partition(task, budget);
  out["float"] = float_partition_json(fl);
  out["check"] = check_json(gur::compare::check_partition(task, p, fl));
  return out;
}

OrderedJson answer_exact_query(const gur::io::QueryEnvelope& env, int& exit_code,
                               const gur::fast::Budget& budget) {
  std::vector<Diagnostic> ds;
  exit_code = 0;
  try {
    if (env.kind == gur::io::QueryKind::slice) {
      ex::HalfAngle t;
      if (!half_angle_of(env.body, env.body_path, t, ds)) {
        exit_code = 2;
        return gur::io::error_answer(ds);
      }
      return {{"slice", slice_answer(env.task, ex::compute_slice(env.task, t, budget), env.body)}};
    }
    if (!env.body.is_object() || !env.body.empty()) {
      return refuse(
          env.body_path, "wrong_type",
          "a partition query is {\"partition\": {}}, got " + gur::io::describe_value(env.body),
          exit_code);
    }
    return {
        {"partition", partition_answer(env.task, ex::compute_partition(env.task, budget), budget)}};
  } catch (const gur::fast::BudgetExceeded& e) {
    OrderedJson a = refuse(env.body_path, "budget_exceeded",
                           std::string("stopped by --max-seconds: ") + e.what() +
                               "; nothing was answered (raise --max-seconds)",
                           exit_code);
    exit_code = 1;
    return a;
  } catch (const std::invalid_argument& e) {
    return refuse(env.body_path, "invalid_task", e.what(), exit_code);
  }
}

#endif

}  // namespace gur::cli
