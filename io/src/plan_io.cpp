// Reading and writing gur-plan/1 documents (docs/plan.md).
#include "gur/io/plan_io.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>

#include "file_text.hpp"
#include "gur/io/task_io.hpp"
#include "json_reader.hpp"

namespace gur::io {

using gur::fast::Config;
using gur::fast::Contact;
using gur::fast::Diagnostic;
using gur::fast::Severity;
using gur::motion::Plan;
using gur::motion::Segment;
using gur::motion::SegmentKind;

namespace {

/// The plan's own values on top of the checks the task reader makes too.
struct PlanReader : detail::JsonReader {
  std::optional<Config> config(const Json& j, const std::string& path) {
    return config_from_json(j, out, path);
  }

  // An array of contact labels.
  std::optional<std::vector<Contact>> labels(const Json& j, const std::string& path) {
    if (!j.is_array()) {
      error(path, "wrong_type",
            "expected an array of contact labels (\"B:A.v0-B0.e5\"), got " + describe_value(j));
      return std::nullopt;
    }
    if (j.size() > kMaxSegmentContacts) {
      error(path, "too_large",
            std::to_string(j.size()) + " contacts; at most " + std::to_string(kMaxSegmentContacts));
      return std::nullopt;
    }
    std::vector<Contact> cs;
    bool ok = true;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string p = path_index(path, i);
      const Json& v = j[i];
      if (!v.is_string()) {
        error(p, "wrong_type", "expected a contact label (a string), got " + describe_value(v));
        ok = false;
        continue;
      }
      const auto c = gur::fast::parse_label(v.get_ref<const std::string&>());
      if (!c) {
        error(p, "bad_label",
              "not a contact label: expected \"B:A.v<i>-B<k>.e<j>\" (vertex i of A against edge j "
              "of static object k) or \"A:A.e<i>-B<k>.v<j>\", got " +
                  describe_value(v));
        ok = false;
        continue;
      }
      for (const Contact& seen : cs) {
        if (seen == *c) {
          error(p, "duplicate_contact",
                "contact " + gur::fast::label(*c) + " is listed twice in this list");
          ok = false;
        }
      }
      cs.push_back(*c);
    }
    if (!ok) return std::nullopt;
    return cs;
  }

  std::optional<Segment> segment(const Json& j, const std::string& path) {
    const std::size_t before = out.size();
    if (!object(j, path, "a segment object",
                {"kind", "contacts", "edge_from", "edge_to", "n_i", "n_g"},
                {"kind", "n_i", "n_g"})) {
      return std::nullopt;
    }
    Segment s;
    if (const auto it = j.find("kind"); it != j.end()) {
      const std::string p = path_key(path, "kind");
      if (*it == "free") {
        s.kind = SegmentKind::free;
      } else if (*it == "carc") {
        s.kind = SegmentKind::carc;
      } else {
        error(p, it->is_string() ? "bad_kind" : "wrong_type",
              "expected \"free\" (a motion through C_free) or \"carc\" (a C-arc over a C-item), "
              "got " +
                  describe_value(*it));
      }
    }
    const auto read_labels = [&](const char* key, std::vector<Contact>& to) {
      if (const auto it = j.find(key); it != j.end()) {
        if (auto cs = labels(*it, path_key(path, key))) to = std::move(*cs);
      }
    };
    read_labels("contacts", s.contacts);
    read_labels("edge_from", s.edge_from);
    read_labels("edge_to", s.edge_to);
    if (out.size() == before) {
      if (s.kind == SegmentKind::carc && s.contacts.empty()) {
        error(path_key(path, "contacts"), j.contains("contacts") ? "no_contacts" : "missing_key",
              "a \"carc\" segment needs the contacts of its C-item (at least one label)");
      }
      if (s.kind == SegmentKind::free) {
        for (const char* key : {"contacts", "edge_from", "edge_to"}) {
          const auto it = j.find(key);
          if (it != j.end() && !it->empty()) {
            error(path_key(path, key), "contacts_on_free",
                  std::string("a \"free\" segment has no contacts; \"") + key +
                      "\" must be empty or absent");
          }
        }
      }
    }
    if (const auto it = j.find("n_i"); it != j.end()) {
      if (auto c = config(*it, path_key(path, "n_i"))) s.n_i = *c;
    }
    if (const auto it = j.find("n_g"); it != j.end()) {
      if (auto c = config(*it, path_key(path, "n_g"))) s.n_g = *c;
    }
    if (out.size() != before) return std::nullopt;
    return s;
  }
};

// Bitwise equality of configurations (0.0 and -0.0 differ, as they would in
// the file).
bool same(const Config& a, const Config& b) {
  return std::signbit(a.x) == std::signbit(b.x) && std::signbit(a.y) == std::signbit(b.y) &&
         std::signbit(a.phi) == std::signbit(b.phi) && a == b;
}

std::string config_text(const Config& c) { return config_to_json(c).dump(); }

}  // namespace

std::optional<Plan> plan_from_json(const Json& j, std::vector<Diagnostic>& out,
                                   const std::string& base) {
  const std::size_t before = out.size();
  PlanReader r{{out}};
  if (!r.object(j, base, "an object (a gur-plan/1 document)",
                {"format", "task", "length", "start", "goal", "segments"},
                {"format", "task", "length", "start", "goal", "segments"})) {
    return std::nullopt;
  }
  Plan plan;
  if (const auto it = j.find("format"); it != j.end()) {
    const std::string p = path_key(base, "format");
    if (!it->is_string()) {
      r.error(p, "wrong_type", "expected the string \"gur-plan/1\", got " + describe_value(*it));
    } else if (*it != "gur-plan/1") {
      r.error(p, "bad_format",
              "expected \"gur-plan/1\", got " + describe_value(*it) +
                  " (this version of gur reads gur-plan/1 only)");
    }
  }
  if (const auto it = j.find("task"); it != j.end()) {
    const std::string p = path_key(base, "task");
    if (!it->is_string()) {
      r.error(p, "wrong_type", "expected the task's name (a string), got " + describe_value(*it));
    } else if (it->get_ref<const std::string&>().size() > kMaxLabelBytes) {
      r.error(p, "too_large",
              std::to_string(it->get_ref<const std::string&>().size()) + " bytes; at most " +
                  std::to_string(kMaxLabelBytes));
    } else {
      plan.task = it->get<std::string>();
    }
  }
  if (const auto it = j.find("length"); it != j.end()) {
    const std::string p = path_key(base, "length");
    if (!it->is_number()) {
      r.error(p, "wrong_type", "expected a positive finite number, got " + describe_value(*it));
    } else {
      const double v = it->get<double>();
      if (!std::isfinite(v) || !(v > 0)) {
        r.error(p, std::isfinite(v) ? "out_of_range" : "non_finite",
                "expected a positive finite number (the length one radian counts as), got " +
                    describe_value(*it));
      } else {
        plan.length = v;
      }
    }
  }
  std::optional<Config> start, goal;
  if (const auto it = j.find("start"); it != j.end())
    start = r.config(*it, path_key(base, "start"));
  if (const auto it = j.find("goal"); it != j.end()) goal = r.config(*it, path_key(base, "goal"));

  bool segments_ok = false;
  const std::string sp = path_key(base, "segments");
  if (const auto it = j.find("segments"); it != j.end()) {
    if (!it->is_array()) {
      r.error(sp, "wrong_type", "expected an array of segments, got " + describe_value(*it));
    } else if (it->empty()) {
      r.error(sp, "no_segments", "a plan has at least one segment; got an empty array");
    } else if (it->size() > kMaxPlanSegments) {
      r.error(
          sp, "too_large",
          std::to_string(it->size()) + " segments; at most " + std::to_string(kMaxPlanSegments));
    } else {
      segments_ok = true;
      plan.segments.reserve(it->size());
      for (std::size_t k = 0; k < it->size(); ++k) {
        auto s = r.segment((*it)[k], path_index(sp, k));
        if (!s) {
          segments_ok = false;
          continue;
        }
        plan.segments.push_back(std::move(*s));
      }
    }
  }
  if (segments_ok) {
    for (std::size_t k = 0; k + 1 < plan.segments.size(); ++k) {
      if (!same(plan.segments[k].n_g, plan.segments[k + 1].n_i)) {
        r.error(path_key(path_index(sp, k + 1), "n_i"), "discontinuous",
                "segment " + std::to_string(k + 1) + " starts at " +
                    config_text(plan.segments[k + 1].n_i) + ", not where segment " +
                    std::to_string(k) + " ends (n_g = " + config_text(plan.segments[k].n_g) + ")");
      }
    }
    if (start && !same(*start, plan.segments.front().n_i)) {
      r.error(path_key(base, "start"), "start_mismatch",
              "start " + config_text(*start) + " is not the first segment's n_i " +
                  config_text(plan.segments.front().n_i));
    }
    if (goal && !same(*goal, plan.segments.back().n_g)) {
      r.error(path_key(base, "goal"), "goal_mismatch",
              "goal " + config_text(*goal) + " is not the last segment's n_g " +
                  config_text(plan.segments.back().n_g));
    }
  }
  if (out.size() != before) return std::nullopt;
  return plan;
}

PlanParse parse_plan(std::string_view json_text) {
  PlanParse result;
  const std::optional<Json> doc = parse_json(json_text, result.diagnostics, "");
  if (!doc) return result;
  std::vector<Diagnostic> read;
  std::optional<Plan> plan = plan_from_json(*doc, read, "");
  // Overflowing numbers were read as null: what the reader says about
  // those nulls repeats the parser's finding.
  std::vector<Diagnostic> rest = drop_repeats(std::move(read), result.diagnostics);
  const bool parse_errors = gur::fast::has_errors(result.diagnostics);
  result.diagnostics.insert(result.diagnostics.end(), std::make_move_iterator(rest.begin()),
                            std::make_move_iterator(rest.end()));
  if (plan && !parse_errors) result.plan = std::move(plan);
  return result;
}

PlanParse read_plan_file(const std::string& path) {
  PlanParse r;
  const std::optional<std::string> text = detail::read_file_text(path, r.diagnostics);
  if (!text) return r;
  return parse_plan(*text);
}

namespace {

std::string number(double v) { return Json(v).dump(); }

std::string config_json(const Config& c, std::string_view sep) {
  std::string s = "[";
  s += number(c.x);
  s += sep;
  s += number(c.y);
  s += sep;
  s += number(c.phi);
  s += "]";
  return s;
}

std::string labels_json(const std::vector<Contact>& cs, std::string_view sep) {
  std::string s = "[";
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (i > 0) s += sep;
    s += '"';
    s += gur::fast::label(cs[i]);
    s += '"';
  }
  s += "]";
  return s;
}

}  // namespace

std::string serialize_plan(const Plan& plan, int indent) {
  const bool one_line = indent < 0;
  const std::string sep = one_line ? "," : ", ";
  const std::string colon = one_line ? ":" : ": ";
  std::string o;
  const auto nl = [&](int level) {
    if (one_line) return;
    o += '\n';
    o.append(static_cast<std::size_t>(level) * static_cast<std::size_t>(indent), ' ');
  };
  const auto member = [&](int level, std::string_view key, const std::string& value, bool last) {
    nl(level);
    o += '"';
    o += key;
    o += '"';
    o += colon;
    o += value;
    if (!last) o += ',';
  };
  const Config start = plan.segments.empty() ? Config{} : plan.segments.front().n_i;
  const Config goal = plan.segments.empty() ? Config{} : plan.segments.back().n_g;
  o += "{";
  member(1, "format", "\"gur-plan/1\"", false);
  member(1, "task", Json(plan.task).dump(-1, ' ', false, Json::error_handler_t::replace), false);
  member(1, "length", number(plan.length), false);
  member(1, "start", config_json(start, sep), false);
  member(1, "goal", config_json(goal, sep), false);
  nl(1);
  o += "\"segments\"" + colon + "[";
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& s = plan.segments[k];
    if (k > 0) o += ',';
    nl(2);
    o += '{';
    member(3, "kind", std::string("\"") + gur::motion::to_string(s.kind) + "\"", false);
    member(3, "contacts", labels_json(s.contacts, sep), false);
    member(3, "edge_from", labels_json(s.edge_from, sep), false);
    member(3, "edge_to", labels_json(s.edge_to, sep), false);
    member(3, "n_i", config_json(s.n_i, sep), false);
    member(3, "n_g", config_json(s.n_g, sep), true);
    nl(2);
    o += '}';
  }
  if (!plan.segments.empty()) nl(1);
  o += "]";
  nl(0);
  o += "}";
  if (!one_line) o += '\n';
  return o;
}

}  // namespace gur::io
