#include "gur/io/query.hpp"

#include <cmath>

#include "gur/fast/estimator.hpp"
#include "gur/io/json.hpp"

namespace gur::io {

using gur::fast::Diagnostic;
using gur::fast::Severity;

namespace {

void error(std::vector<Diagnostic>& out, std::string path, std::string code, std::string message) {
  out.push_back({Severity::error, std::move(path), std::move(code), std::move(message)});
}

bool has_error(const std::vector<Diagnostic>& ds) { return gur::fast::has_errors(ds); }

// Checks that `j` is an object whose keys are all in `allowed`; reports the
// others at their path.
bool check_object(const Json& j, const std::string& path,
                  std::initializer_list<const char*> allowed, std::vector<Diagnostic>& out) {
  if (!j.is_object()) {
    error(out, path, "wrong_type", "expected an object, got " + describe_value(j));
    return false;
  }
  std::string list;
  for (const char* k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
  bool ok = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : allowed) known = known || it.key() == k;
    if (!known) {
      error(out, path_key(path, it.key()), "unknown_key",
            "unknown key \"" + sanitize_utf8(it.key()) + "\" (expected one of " + list + ")");
      ok = false;
    }
  }
  return ok;
}

// A double for an answer: JSON has no NaN or infinity; a value without a
// finite bound is written as null.
OrderedJson num(double v) { return std::isfinite(v) ? OrderedJson(v) : OrderedJson(nullptr); }
OrderedJson point(gur::fast::Vec2 p) { return OrderedJson::array({num(p.x), num(p.y)}); }

const char* to_string(QueryKind k) noexcept {
  switch (k) {
    case QueryKind::estimate:
      return "estimate";
    case QueryKind::slice:
      return "slice";
    case QueryKind::partition:
      return "partition";
  }
  return "unknown";
}

}  // namespace

std::optional<QueryEnvelope> parse_query(std::string_view text, std::vector<Diagnostic>& out) {
  const auto doc = parse_json(text, out, "");
  if (!doc || has_error(out)) return std::nullopt;
  if (!doc->is_object()) {
    error(out, "", "wrong_type", "a query is a JSON object, got " + describe_value(*doc));
    return std::nullopt;
  }
  if (doc->contains("format") && !doc->contains("task")) {
    error(out, "", "not_a_query",
          "this is a task file, not a query: wrap it as {\"task\": <the task>, \"estimate\": "
          "{\"contact\": {...}, \"observations\": [[x, y, phi], ...]}} (docs/eval.md)");
    return std::nullopt;
  }
  check_object(*doc, "", {"task", "estimate", "slice", "partition"}, out);
  QueryEnvelope env;
  std::vector<QueryKind> kinds;
  for (QueryKind k : {QueryKind::estimate, QueryKind::slice, QueryKind::partition}) {
    if (doc->contains(to_string(k))) kinds.push_back(k);
  }
  if (kinds.empty()) {
    error(out, "", "missing_key",
          "a query needs one of \"estimate\", \"slice\" or \"partition\" beside \"task\"");
  } else if (kinds.size() > 1) {
    error(out, "", "conflicting_keys",
          "a query holds exactly one of \"estimate\", \"slice\" and \"partition\"; this one has " +
              std::to_string(kinds.size()));
  }
  if (!doc->contains("task")) {
    error(out, "", "missing_key", "missing required key \"task\" (a gur-task/1 object)");
  } else if (auto task = task_from_json(doc->at("task"), out, "task")) {
    env.task = std::move(*task);
  }
  if (has_error(out)) return std::nullopt;
  env.kind = kinds.front();
  env.body_path = to_string(env.kind);
  env.body = doc->at(env.body_path);
  return env;
}

std::optional<EstimateQuery> estimate_query_from_json(const Json& body, const gur::fast::Task& task,
                                                      std::vector<Diagnostic>& out,
                                                      const std::string& base) {
  const std::size_t before = out.size();
  if (!body.is_object()) {
    error(
        out, base, "wrong_type",
        "expected an object {\"contact\": …, \"observations\": […]}, got " + describe_value(body));
    return std::nullopt;
  }
  check_object(body, base, {"contact", "observations", "sensing"}, out);
  EstimateQuery q;
  if (body.contains("sensing")) {
    if (const auto s = sensing_from_json(body.at("sensing"), out, path_key(base, "sensing"))) {
      q.sensing = *s;
    }
  }
  if (!body.contains("contact")) {
    error(out, base, "missing_key", "missing required key \"contact\"");
  } else {
    const Json& cj = body.at("contact");
    const std::string cpath = path_key(base, "contact");
    if (cj.is_string()) {
      // Extension: the stable label of gur describe ("B:A.v0-B0.e3").
      const auto c = gur::fast::parse_label(cj.get<std::string>());
      if (!c) {
        error(out, cpath, "invalid_label",
              "expected a contact object or a label like \"B:A.v0-B0.e3\", got " +
                  describe_value(cj));
      } else if (!gur::fast::in_range(task, *c)) {
        error(out, cpath, "index_out_of_range",
              "contact " + gur::fast::label(*c) + " does not exist in this task");
      } else {
        q.contact = *c;
      }
    } else if (const auto c = contact_from_json(cj, task, out, cpath)) {
      q.contact = *c;
    }
  }
  if (!body.contains("observations")) {
    error(out, base, "missing_key",
          "missing required key \"observations\" (an array of [x, y, phi])");
  } else {
    const Json& obs = body.at("observations");
    const std::string opath = path_key(base, "observations");
    if (!obs.is_array()) {
      error(out, opath, "wrong_type",
            "expected an array of configurations [x, y, phi], got " + describe_value(obs));
    } else if (obs.size() > kMaxObservations) {
      error(out, opath, "too_large",
            std::to_string(obs.size()) + " observations; at most " +
                std::to_string(kMaxObservations) + " per query");
    } else {
      q.observations.reserve(obs.size());
      for (std::size_t i = 0; i < obs.size(); ++i) {
        if (const auto c = config_from_json(obs[i], out, path_index(opath, i))) {
          q.observations.push_back(*c);
        }
      }
    }
  }
  for (std::size_t i = before; i < out.size(); ++i) {
    if (out[i].severity == Severity::error) return std::nullopt;
  }
  return q;
}

std::string sensing_refusal(const gur::fast::SensingTolerance& s, std::string& key) {
  using gur::fast::SensingStatus;
  const SensingStatus st = gur::fast::validate(s);
  const bool p_bad =
      !std::isfinite(s.delta_p) || s.delta_p < 0.0 || !gur::fast::in_observation_range(s.delta_p);
  key = p_bad ? "delta_p" : "delta_phi";
  switch (st) {
    case SensingStatus::ok:
      return {};
    case SensingStatus::not_finite:
      return "not a finite number";
    case SensingStatus::negative:
      return "negative: a sensing tolerance is a distance or an angle >= 0";
    case SensingStatus::angle_too_large:
      key = "delta_phi";
      return "delta_phi must be below pi/2 (SPEC 6)";
    case SensingStatus::out_of_range:
      return "a non-zero value outside the observation range [2^-400, 2^500]";
  }
  return "refused";
}

std::optional<gur::fast::SensingTolerance> sensing_from_json(const Json& j,
                                                             std::vector<Diagnostic>& out,
                                                             const std::string& base) {
  if (!j.is_object()) {
    error(out, base, "wrong_type",
          "expected {\"delta_p\": length, \"delta_phi\": radians}, got " + describe_value(j));
    return std::nullopt;
  }
  const std::size_t before = out.size();
  check_object(j, base, {"delta_p", "delta_phi"}, out);
  gur::fast::SensingTolerance s;
  for (const char* key : {"delta_p", "delta_phi"}) {
    const std::string path = path_key(base, key);
    if (!j.contains(key)) {
      error(out, base, "missing_key", std::string("missing required key \"") + key + "\"");
      continue;
    }
    const Json& v = j.at(key);
    if (!v.is_number()) {
      error(out, path, "wrong_type", "expected a number, got " + describe_value(v));
      continue;
    }
    (std::string_view(key) == "delta_p" ? s.delta_p : s.delta_phi) = v.get<double>();
  }
  if (out.size() != before) return std::nullopt;
  std::string key;
  if (const std::string why = sensing_refusal(s, key); !why.empty()) {
    error(out, path_key(base, key), "invalid_sensing", why);
    return std::nullopt;
  }
  return s;
}

OrderedJson estimate_query_to_json(const gur::fast::Task& task, const EstimateQuery& q) {
  OrderedJson obs = OrderedJson::array();
  for (const gur::fast::Config& c : q.observations) obs.push_back({c.x, c.y, c.phi});
  OrderedJson contact = OrderedJson::parse(contact_to_json(q.contact).dump());
  // Keep the contact's keys in the order the issue writes them.
  OrderedJson ordered = {{"type", contact["type"]}};
  if (q.contact.type == gur::fast::ContactType::B) {
    ordered["vertex"] = q.contact.vertex;
    ordered["object"] = q.contact.object;
    ordered["edge"] = q.contact.edge;
  } else {
    ordered["edge"] = q.contact.edge;
    ordered["object"] = q.contact.object;
    ordered["vertex"] = q.contact.vertex;
  }
  OrderedJson body = {{"contact", ordered}, {"observations", obs}};
  if (!gur::fast::is_zero(q.sensing)) {
    body["sensing"] = {{"delta_p", q.sensing.delta_p}, {"delta_phi", q.sensing.delta_phi}};
  }
  return {{"task", OrderedJson::parse(task_to_json(task).dump())}, {"estimate", body}};
}

OrderedJson answer_estimate(const gur::fast::Task& task, const EstimateQuery& q) {
  using gur::fast::ContactEstimator;
  using gur::fast::ContactType;
  auto created = ContactEstimator::create(task, q.contact, {q.sensing});
  if (!created) {
    return error_answer({{Severity::error, "estimate.contact", gur::fast::to_string(created.error),
                          created.message}});
  }
  ContactEstimator& est = *created.estimator;
  const bool type_b = est.type() == ContactType::B;
  const gur::fast::BetaMax& bm = est.beta_max();

  OrderedJson steps = OrderedJson::array();
  // Whether some observation reduced anything: R_β below [−β_max, β_max],
  // or the contact vertex region below its disk (the estimate off the
  // nominal vertex: E(0) cut the disk).
  bool reduced = false;
  bool accepted = false;
  for (const gur::fast::Config& c : q.observations) {
    const auto status = est.observe(c);
    if (status == gur::fast::EstimatorStatus::ok) {
      accepted = true;
      const auto& r = est.beta_range().outer;
      const double bmax = bm.value.value;
      const bool beta_full = !r.empty() && r.lo() <= -bmax && r.hi() >= bmax;
      const bool vertex_full =
          est.has_estimate() && est.vertex().estimate_case == gur::fast::EstimateCase::at_vertex;
      reduced = reduced || !beta_full || !vertex_full;
    }
    OrderedJson s;
    s["status"] = gur::fast::to_string(status);
    s["observation"] = {c.x, c.y, c.phi};
    s["accepted"] = est.observations();
    const auto& range = est.beta_range();
    const gur::fast::Bounded bm_lo = est.beta_m();
    const gur::fast::Bounded bm_hi = est.beta_M();
    const gur::fast::Bounded be = est.beta_e();
    s["beta_range"] = range.outer.empty()
                          ? OrderedJson(nullptr)
                          : OrderedJson::array({num(bm_lo.value), num(bm_hi.value)});
    OrderedJson set = OrderedJson::array();
    for (std::size_t i = 0; i < range.outer.n; ++i) {
      set.push_back({num(range.outer.iv[i].lo), num(range.outer.iv[i].hi)});
    }
    s["beta_set"] = set;
    s["beta_e"] = num(be.value);
    OrderedJson bounds;
    bounds["beta_range"] = {num(bm_lo.err), num(bm_hi.err)};
    bounds["beta_e"] = num(be.err);
    if (est.has_estimate()) {
      const auto& cv = est.vertex();
      s["vertex_estimate"] = point(cv.estimate.p);
      s["vertex_radius"] = num(cv.radius.value);
      if (type_b) s["vertex_estimate_T"] = point(est.vertex_estimate_T().p.p);
      const gur::fast::Bounded psi = est.edge_psi();
      const gur::fast::Bounded d = est.edge_d();
      s["edge"] = {{"psi", num(psi.value)}, {"d", num(d.value)}};
      s["d_f"] = num(est.d_f().value);
      s["region"] = {{"kind", gur::fast::to_string(cv.kind)},
                     {"case", gur::fast::to_string(cv.estimate_case)},
                     {"distance", num(cv.distance.value)},
                     {"normal_width", num(cv.normal_width.value)}};
      bounds["vertex_estimate"] = num(cv.estimate.err);
      bounds["vertex_radius"] = num(cv.radius.err);
      if (type_b) bounds["vertex_estimate_T"] = num(est.vertex_estimate_T().p.err);
      bounds["edge"] = {{"psi", num(psi.err)}, {"d", num(d.err)}};
      bounds["d_f"] = num(est.d_f().err);
    } else {
      s["vertex_estimate"] = nullptr;
      s["vertex_radius"] = nullptr;
      if (type_b) s["vertex_estimate_T"] = nullptr;
      s["edge"] = nullptr;
      s["d_f"] = nullptr;
    }
    s["bounds"] = bounds;
    steps.push_back(std::move(s));
  }
  OrderedJson answer;
  answer["contact"] = gur::fast::label(q.contact);
  answer["type"] = type_b ? "B" : "A";
  answer["beta_max"] = num(bm.value.value);
  answer["beta_max_case"] = gur::fast::to_string(bm.kind);
  answer["beta_max_err"] = num(bm.value.err);
  answer["steps"] = std::move(steps);
  const gur::fast::SensedRadii& sr = est.sensed_radii();
  OrderedJson sensing = {{"delta_p", num(q.sensing.delta_p)},
                         {"delta_phi", num(q.sensing.delta_phi)},
                         {"vertex_eps", num(sr.active ? sr.eps_v : est.features().vertex.eps)},
                         {"endpoint_eps",
                          {num(sr.active ? sr.eps_a : est.features().edge.eps),
                           num(sr.active ? sr.eps_b : est.features().edge.eps)}},
                         {"nothing_shrinks", accepted && !reduced}};
  if (accepted && !reduced) {
    sensing["note"] = gur::fast::is_zero(q.sensing)
                          ? "no accepted observation reduced R_beta or the contact vertex region"
                          : "no accepted observation reduced R_beta or the contact vertex region: "
                            "under this sensing tolerance the grown disks cover the whole "
                            "manufacturing tolerance, so the readings are consistent but tell "
                            "nothing new";
  }
  answer["sensing"] = std::move(sensing);
  return answer;
}

OrderedJson error_answer(const std::vector<Diagnostic>& diagnostics) {
  OrderedJson all = OrderedJson::array();
  OrderedJson first;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != Severity::error) continue;
    OrderedJson e = {{"path", d.path}, {"message", sanitize_utf8(d.message)}, {"code", d.code}};
    if (first.is_null()) first = e;
    all.push_back(std::move(e));
  }
  if (first.is_null()) {
    first = {{"path", ""}, {"message", "the query was refused"}, {"code", "refused"}};
    all.push_back(first);
  }
  return {{"error", first}, {"errors", all}};
}

}  // namespace gur::io
