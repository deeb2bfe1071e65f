// The report and the case files of a campaign as JSON (report_json.hpp).
#include "gur/compare/report_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>

#include "gur/io/json.hpp"
#include "gur/io/query.hpp"
#include "gur/io/task_io.hpp"

namespace gur::compare {

namespace {

using OJ = nlohmann::ordered_json;
using J = nlohmann::json;

constexpr const char* kFormat = "gur-certify-report/1";

OJ number(double v) { return std::isfinite(v) ? OJ(v) : OJ(nullptr); }

OJ tally_json(const Tally& t) {
  return OJ{{"checks", t.checks},
            {"certified", t.certified},
            {"uncertain", t.uncertain},
            {"violations", t.violations},
            {"unresolved", t.unresolved},
            {"soundness_failures", t.soundness_failures},
            {"worst_ratio", number(t.worst_ratio)},
            {"worst_case", t.worst_case},
            // Which tier decided the checks (docs/certification.md §10); a
            // report written before the tiers has neither and reads as all
            // exact.
            {"filter_tier", t.filtered},
            {"exact_tier", t.checks - std::min(t.filtered, t.checks)},
            // Of filter_tier, the checks the interval twin decided (a report
            // written before the twin reads as 0).
            {"interval_tier", t.interval}};
}

OJ generator_json(const GeneratorTally& g) {
  return OJ{{"cases", g.cases},
            {"uncertain_cases", g.uncertain_cases},
            {"uncertain_rate", g.uncertain_rate()},
            {"failed_cases", g.failed_cases},
            {"unresolved_cases", g.unresolved_cases},
            {"checks", g.checks},
            {"uncertain_checks", g.uncertain_checks},
            {"steps_compared", g.steps_compared},
            {"steps_skipped", g.steps_skipped},
            {"retried_cases", g.retried_cases}};
}

OJ slice_count_json(const SliceCount& c) {
  return OJ{{"checks", c.checks},
            {"certified", c.certified},
            {"uncertain", c.uncertain},
            {"violations", c.violations}};
}

OJ slices_json(const SliceCampaignPart& sp) {
  OJ q = OJ::object();
  for (std::size_t i = 0; i < kSliceQuantityCount; ++i) {
    q[std::string(to_string(static_cast<SliceQuantity>(i)))] = slice_count_json(sp.quantities[i]);
  }
  OJ f = OJ::object();
  for (std::size_t i = 0; i < kSliceFamilyCount; ++i) {
    const SliceFamilyTally& t = sp.families[i];
    f[std::string(to_string(static_cast<SliceFamily>(i)))] = {
        {"cases", t.cases},
        {"uncertain_cases", t.uncertain_cases},
        {"failed_cases", t.failed_cases},
        {"checks", t.checks},
        {"uncertain_checks", t.uncertain_checks}};
  }
  OJ failed = OJ::array();
  for (const FailedSliceCase& c : sp.failed) {
    failed.push_back({{"kind", to_string(c.kind)},
                      {"index", c.index},
                      {"family", to_string(c.family)},
                      {"t", c.t},
                      {"findings", c.findings}});
  }
  const std::uint64_t run = sp.slice_cases_run + sp.partition_cases_run;
  return OJ{
      {"slice_cases", sp.slice_cases},
      {"partition_cases", sp.partition_cases},
      {"slice_cases_run", sp.slice_cases_run},
      {"partition_cases_run", sp.partition_cases_run},
      {"result", sp.failed_any() ? "failed" : "ok"},
      {"total", slice_count_json(sp.total())},
      {"quantities", q},
      {"families", f},
      {"failed_cases", sp.failed_cases},
      {"failed", failed},
      {"timing",
       {{"wall_seconds", sp.wall_seconds},
        {"max_wall_seconds", sp.max_wall_seconds},
        {"cpu_seconds", sp.cpu_seconds},
        {"cpu_seconds_per_case", run > 0 ? sp.cpu_seconds / static_cast<double>(run) : 0.0}}}};
}

// Reading: every key is required, with the type written.
struct Reader {
  std::string& error;
  bool ok = true;

  const J* member(const J& j, const char* key, const std::string& path) {
    if (!ok) return nullptr;
    if (!j.is_object() || !j.contains(key)) {
      fail(path + "." + key + ": missing");
      return nullptr;
    }
    return &j.at(key);
  }
  void fail(const std::string& what) {
    if (ok) error = what;
    ok = false;
  }
  std::uint64_t count(const J& j, const char* key, const std::string& path) {
    const J* m = member(j, key, path);
    if (m == nullptr) return 0;
    if (!m->is_number_unsigned()) {
      fail(path + "." + key + ": expected a non-negative integer");
      return 0;
    }
    return m->get<std::uint64_t>();
  }
  double real(const J& j, const char* key, const std::string& path) {
    const J* m = member(j, key, path);
    if (m == nullptr) return 0.0;
    if (m->is_null()) return std::numeric_limits<double>::infinity();
    if (!m->is_number()) {
      fail(path + "." + key + ": expected a number");
      return 0.0;
    }
    return m->get<double>();
  }
  std::string text(const J& j, const char* key, const std::string& path) {
    const J* m = member(j, key, path);
    if (m == nullptr) return {};
    if (!m->is_string()) {
      fail(path + "." + key + ": expected a string");
      return {};
    }
    return m->get<std::string>();
  }
};

void read_slices(Reader& rd, const J& j, SliceCampaignPart& sp) {
  const std::string p = "slices";
  sp.slice_cases = rd.count(j, "slice_cases", p);
  sp.partition_cases = rd.count(j, "partition_cases", p);
  sp.slice_cases_run = rd.count(j, "slice_cases_run", p);
  sp.partition_cases_run = rd.count(j, "partition_cases_run", p);
  const auto read_count = [&](const J& t, const std::string& path, SliceCount& c) {
    c.checks = rd.count(t, "checks", path);
    c.certified = rd.count(t, "certified", path);
    c.uncertain = rd.count(t, "uncertain", path);
    c.violations = rd.count(t, "violations", path);
  };
  if (const J* q = rd.member(j, "quantities", p); q != nullptr) {
    for (std::size_t i = 0; i < kSliceQuantityCount && rd.ok; ++i) {
      const std::string name(to_string(static_cast<SliceQuantity>(i)));
      const J* t = rd.member(*q, name.c_str(), p + ".quantities");
      if (t == nullptr) break;
      std::string qp = p;
      qp += ".quantities.";
      qp += name;
      read_count(*t, qp, sp.quantities[i]);
    }
  }
  if (const J* f = rd.member(j, "families", p); f != nullptr) {
    for (std::size_t i = 0; i < kSliceFamilyCount && rd.ok; ++i) {
      const std::string name(to_string(static_cast<SliceFamily>(i)));
      const J* t = rd.member(*f, name.c_str(), p + ".families");
      if (t == nullptr) break;
      std::string fp = p;
      fp += ".families.";
      fp += name;
      SliceFamilyTally& x = sp.families[i];
      x.cases = rd.count(*t, "cases", fp);
      x.uncertain_cases = rd.count(*t, "uncertain_cases", fp);
      x.failed_cases = rd.count(*t, "failed_cases", fp);
      x.checks = rd.count(*t, "checks", fp);
      x.uncertain_checks = rd.count(*t, "uncertain_checks", fp);
    }
  }
  sp.failed_cases = rd.count(j, "failed_cases", p);
  if (const J* fs = rd.member(j, "failed", p); fs != nullptr) {
    if (!fs->is_array()) {
      rd.fail(p + ".failed: expected an array");
      return;
    }
    const std::string fp = p + ".failed[]";
    for (const J& f : *fs) {
      FailedSliceCase c;
      const std::string kind = rd.text(f, "kind", fp);
      if (kind == "slice") {
        c.kind = SliceCaseKind::slice;
      } else if (kind == "partition") {
        c.kind = SliceCaseKind::partition;
      } else if (rd.ok) {
        rd.fail(fp + ".kind: expected \"slice\" or \"partition\"");
      }
      c.index = rd.count(f, "index", fp);
      const std::string family = rd.text(f, "family", fp);
      bool known = false;
      for (std::size_t i = 0; i < kSliceFamilyCount; ++i) {
        if (to_string(static_cast<SliceFamily>(i)) == family) {
          c.family = static_cast<SliceFamily>(i);
          known = true;
        }
      }
      if (!known && rd.ok) rd.fail(fp + ".family: unknown family");
      c.t = rd.text(f, "t", fp);
      if (const J* xs = rd.member(f, "findings", fp); xs != nullptr) {
        if (!xs->is_array()) rd.fail(fp + ".findings: expected an array");
        for (const J& x : *xs) {
          if (!x.is_string()) {
            rd.fail(fp + ".findings[]: expected a string");
            break;
          }
          c.findings.push_back(x.get<std::string>());
        }
      }
      if (!rd.ok) return;
      sp.failed.push_back(std::move(c));
    }
  }
  if (const J* t = rd.member(j, "timing", p); t != nullptr) {
    sp.wall_seconds = rd.real(*t, "wall_seconds", p + ".timing");
    sp.max_wall_seconds = rd.real(*t, "max_wall_seconds", p + ".timing");
    sp.cpu_seconds = rd.real(*t, "cpu_seconds", p + ".timing");
  }
}

// One quantity's tally, at `p`.
Tally read_tally(Reader& rd, const J& t, const std::string& p) {
  Tally x;
  x.checks = rd.count(t, "checks", p);
  x.certified = rd.count(t, "certified", p);
  x.uncertain = rd.count(t, "uncertain", p);
  x.violations = rd.count(t, "violations", p);
  x.unresolved = rd.count(t, "unresolved", p);
  x.soundness_failures = rd.count(t, "soundness_failures", p);
  x.worst_ratio = rd.real(t, "worst_ratio", p);
  x.worst_case = rd.count(t, "worst_case", p);
  if (t.is_object() && t.contains("filter_tier")) {
    x.filtered = rd.count(t, "filter_tier", p);
    if (x.filtered > x.checks) rd.fail(p + ".filter_tier: more than checks");
  }
  if (t.is_object() && t.contains("interval_tier")) {
    x.interval = rd.count(t, "interval_tier", p);
    if (x.interval > x.filtered) rd.fail(p + ".interval_tier: more than filter_tier");
  }
  return x;
}

}  // namespace

std::string report_to_json(const Report& r, int indent) {
  OJ q = OJ::object();
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    q[std::string(to_string(static_cast<Quantity>(i)))] = tally_json(r.quantities[i]);
  }
  OJ g = OJ::object();
  for (std::size_t i = 0; i < kGeneratorCount; ++i) {
    g[std::string(to_string(static_cast<Generator>(i)))] = generator_json(r.generators[i]);
  }
  auto cases_json = [](const std::vector<FailedCase>& cases) {
    OJ out = OJ::array();
    for (const FailedCase& f : cases) {
      OJ findings = OJ::array();
      for (const Failure& x : f.failures) {
        findings.push_back(
            {{"quantity", to_string(x.quantity)}, {"step", x.step}, {"detail", x.detail}});
      }
      out.push_back({{"index", f.index}, {"generator", f.generator}, {"findings", findings}});
    }
    return out;
  };
  const double rate = r.cpu_seconds > 0 ? static_cast<double>(r.cases_run) / r.cpu_seconds : 0.0;
  const OJ doc = {{"format", kFormat},
                  {"seed", r.seed},
                  {"cases", r.cases},
                  {"shard_count", r.shard_count},
                  {"shards", r.shards},
                  {"cases_run", r.cases_run},
                  {"result", r.failed_any() ? "failed" : "ok"},
                  {"total", tally_json(r.total())},
                  {"quantities", q},
                  {"generators", g},
                  {"failed_cases", r.failed_cases},
                  {"failed", cases_json(r.failed)},
                  {"unresolved_cases", r.unresolved_cases},
                  {"unresolved", cases_json(r.unresolved)},
                  {"slices", slices_json(r.slices)},
                  {"timing",
                   {{"wall_seconds", r.wall_seconds},
                    {"max_wall_seconds", r.max_wall_seconds},
                    {"cpu_seconds", r.cpu_seconds},
                    {"cases_per_cpu_second", rate}}}};
  return doc.dump(indent);
}

std::optional<Report> report_from_json(std::string_view text, std::string& error) {
  // The same JSON reader as every gur input: no trailing bytes, no NUL, no
  // repeated key, no number beyond a double.
  std::vector<gur::fast::Diagnostic> ds;
  const std::optional<J> parsed = gur::io::parse_json(text, ds, "");
  if (!parsed || gur::fast::has_errors(ds)) {
    const gur::fast::Diagnostic* d = ds.empty() ? nullptr : &ds.front();
    error = "not JSON: " + (d == nullptr ? std::string("unreadable")
                                         : (d->path.empty() ? "" : d->path + ": ") + d->message);
    return std::nullopt;
  }
  const J& doc = *parsed;
  Reader rd{error};
  if (rd.text(doc, "format", "") != kFormat) {
    if (rd.ok) rd.fail(std::string("not a gur certify report (format is not ") + kFormat + ")");
    return std::nullopt;
  }
  Report r;
  r.seed = rd.count(doc, "seed", "");
  r.cases = rd.count(doc, "cases", "");
  r.shard_count = static_cast<std::uint32_t>(rd.count(doc, "shard_count", ""));
  if (const J* s = rd.member(doc, "shards", ""); s != nullptr) {
    if (!s->is_array()) rd.fail("shards: expected an array");
    for (const J& k : *s) {
      if (!k.is_number_unsigned() || k.get<std::uint64_t>() >= r.shard_count) {
        rd.fail("shards: expected shard numbers below shard_count");
        break;
      }
      r.shards.push_back(k.get<std::uint32_t>());
    }
  }
  r.cases_run = rd.count(doc, "cases_run", "");
  if (const J* q = rd.member(doc, "quantities", ""); q != nullptr) {
    for (std::size_t i = 0; i < kQuantityCount && rd.ok; ++i) {
      const std::string name(to_string(static_cast<Quantity>(i)));
      const J* t = rd.member(*q, name.c_str(), "quantities");
      if (t == nullptr) break;
      r.quantities[i] = read_tally(rd, *t, "quantities." + name);
    }
  }
  if (const J* g = rd.member(doc, "generators", ""); g != nullptr) {
    for (std::size_t i = 0; i < kGeneratorCount && rd.ok; ++i) {
      const std::string name(to_string(static_cast<Generator>(i)));
      const J* t = rd.member(*g, name.c_str(), "generators");
      if (t == nullptr) break;
      const std::string p = "generators." + name;
      GeneratorTally& x = r.generators[i];
      x.cases = rd.count(*t, "cases", p);
      x.uncertain_cases = rd.count(*t, "uncertain_cases", p);
      x.failed_cases = rd.count(*t, "failed_cases", p);
      x.unresolved_cases = rd.count(*t, "unresolved_cases", p);
      x.checks = rd.count(*t, "checks", p);
      x.uncertain_checks = rd.count(*t, "uncertain_checks", p);
      x.steps_compared = rd.count(*t, "steps_compared", p);
      x.steps_skipped = rd.count(*t, "steps_skipped", p);
      x.retried_cases = rd.count(*t, "retried_cases", p);
    }
  }
  auto read_cases = [&](const char* key, std::vector<FailedCase>& into) {
    const J* fs = rd.member(doc, key, "");
    if (fs == nullptr || !fs->is_array()) {
      if (fs != nullptr) rd.fail(std::string(key) + ": expected an array");
      return;
    }
    const std::string path = std::string(key) + "[]";
    for (const J& f : *fs) {
      FailedCase fc;
      fc.index = rd.count(f, "index", path);
      fc.generator = rd.text(f, "generator", path);
      if (const J* xs = rd.member(f, "findings", path); xs != nullptr && xs->is_array()) {
        for (const J& x : *xs) {
          Failure fl;
          const auto q = quantity_from_name(rd.text(x, "quantity", path + ".findings[]"));
          if (!q) {
            rd.fail(path + ".findings[].quantity: unknown quantity");
            break;
          }
          fl.quantity = *q;
          const J* st = rd.member(x, "step", path + ".findings[]");
          fl.step = st != nullptr && st->is_number_integer() ? st->get<int>() : -1;
          fl.detail = rd.text(x, "detail", path + ".findings[]");
          fc.failures.push_back(std::move(fl));
        }
      }
      into.push_back(std::move(fc));
    }
  };
  r.failed_cases = rd.count(doc, "failed_cases", "");
  read_cases("failed", r.failed);
  r.unresolved_cases = rd.count(doc, "unresolved_cases", "");
  read_cases("unresolved", r.unresolved);
  if (const J* t = rd.member(doc, "timing", ""); t != nullptr) {
    r.wall_seconds = rd.real(*t, "wall_seconds", "timing");
    r.max_wall_seconds = rd.real(*t, "max_wall_seconds", "timing");
    r.cpu_seconds = rd.real(*t, "cpu_seconds", "timing");
  }
  // "slices" (the slice and partition cross-check) is absent from the
  // reports of campaigns that predate it: then no such case was run.
  if (rd.ok && doc.contains("slices")) read_slices(rd, doc.at("slices"), r.slices);
  if (!rd.ok) return std::nullopt;
  if (auto e = r.inconsistency()) {
    error = "not a consistent report: " + *e;
    return std::nullopt;
  }
  return r;
}

std::string case_to_query(const Case& c, int indent) {
  return gur::io::estimate_query_to_json(c.task, {c.contact, c.observations, c.sensing})
      .dump(indent);
}

std::string slice_case_to_query(const SliceCampaignCase& c, int indent) {
  OJ body = OJ::object();
  if (c.kind == SliceCaseKind::slice) body["t"] = c.t.str();
  return OJ{{"task", OJ::parse(gur::io::task_to_json(c.task).dump())},
            {std::string(to_string(c.kind)), body}}
      .dump(indent);
}

std::optional<SliceCampaignCase> slice_case_from_query(std::string_view text, std::string& error) {
  std::vector<fast::Diagnostic> ds;
  const auto env = gur::io::parse_query(text, ds);
  if (!env || fast::has_errors(ds)) {
    error = "the query was refused";
    for (const fast::Diagnostic& d : ds) {
      if (d.severity == fast::Severity::error) {
        error = d.path + ": " + d.message;
        break;
      }
    }
    return std::nullopt;
  }
  SliceCampaignCase c;
  c.task = env->task;
  if (env->kind == gur::io::QueryKind::partition) {
    c.kind = SliceCaseKind::partition;
    if (!env->body.is_object() || !env->body.empty()) {
      error = env->body_path + ": a partition query is {\"partition\": {}}";
      return std::nullopt;
    }
    return c;
  }
  if (env->kind != gur::io::QueryKind::slice) {
    error = "not a slice or partition query";
    return std::nullopt;
  }
  c.kind = SliceCaseKind::slice;
  c.minkowski = true;
  const J& b = env->body;
  const std::string& p = env->body_path;
  if (!b.is_object() || b.contains("phi") == b.contains("t")) {
    error = p + ": expected {\"t\": \"p/q\"} or {\"phi\": radians}";
    return std::nullopt;
  }
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (it.key() != "phi" && it.key() != "t" && it.key() != "tolerance") {
      error = p + "." + it.key() + ": unknown key (expected one of phi, t, tolerance)";
      return std::nullopt;
    }
  }
  try {
    if (b.contains("t")) {
      if (!b.at("t").is_string()) {
        error = p + ".t: expected a string \"p/q\", a decimal or \"inf\"";
        return std::nullopt;
      }
      c.t = exact::HalfAngle::parse(b.at("t").get<std::string>());
    } else {
      const J& phi = b.at("phi");
      const J tol = b.value("tolerance", J(1e-12));
      if (!phi.is_number() || !std::isfinite(phi.get<double>()) || !tol.is_number() ||
          !(tol.get<double>() > 0) || !std::isfinite(tol.get<double>())) {
        error = p + ": expected a finite phi and a positive finite tolerance";
        return std::nullopt;
      }
      c.t = exact::HalfAngle::near(phi.get<double>(), tol.get<double>());
    }
  } catch (const std::exception& e) {
    error = p + ": " + e.what();
    return std::nullopt;
  }
  return c;
}

std::optional<Case> case_from_query(std::string_view text, std::string& error) {
  std::vector<fast::Diagnostic> ds;
  auto first_error = [&] {
    for (const fast::Diagnostic& d : ds) {
      if (d.severity == fast::Severity::error) return d.path + ": " + d.message;
    }
    return std::string("the query was refused");
  };
  const auto env = gur::io::parse_query(text, ds);
  if (!env || fast::has_errors(ds)) {
    error = first_error();
    return std::nullopt;
  }
  if (env->kind != gur::io::QueryKind::estimate) {
    error = "only estimate queries are cross-checked";
    return std::nullopt;
  }
  const auto q = gur::io::estimate_query_from_json(env->body, env->task, ds, env->body_path);
  if (!q || fast::has_errors(ds)) {
    error = first_error();
    return std::nullopt;
  }
  Case c;
  c.task = env->task;
  c.contact = q->contact;
  c.observations = q->observations;
  c.sensing = q->sensing;
  return c;
}

}  // namespace gur::compare
