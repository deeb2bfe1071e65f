// gur plan [FILE] --from X,Y,PHI --to X,Y,PHI [--length L] [--out PLAN.json]
// [--json] [--svg OUT.svg]: a compliant C-path within the exact C-slice of
// one orientation (gur::exact::plan_path), written as gur-plan/1;
// gur plan --check PLAN.json [FILE]: whether a plan fits a task
// (gur::motion::check_plan). docs/plan.md.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "budget_option.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/io/format.hpp"
#include "gur/io/plan_io.hpp"
#include "gur/motion/plan_check.hpp"
#include "options.hpp"
#include "output.hpp"
#include "slice_view.hpp"

#ifdef GUR_HAVE_EXACT
#include "gur/exact/plan.hpp"
#include "gur/exact/slice.hpp"
#endif

namespace gur::cli {

using io::strf;

namespace {

/// The default task's insertion: from above the left top surface to the
/// bottom of the hole (A's reference point is the middle of the peg's
/// bottom edge; the top surface is at y = 0, the hole's bottom at y = -15).
constexpr const char* kDefaultFrom = "-15,10,0";
constexpr const char* kDefaultTo = "0,-15,0";

struct PlanOptions {
  std::string file;
  std::string from;
  std::string to;
  double length = 0.0;
  std::string out;
  std::string svg;
  std::string check;
  bool json = false;
  double max_seconds = kNoMaxSeconds;
};

// (labels and config_text serve the planner's report: unused in a build
// without the exact reference.)
[[maybe_unused]] std::string labels(const std::vector<gur::fast::Contact>& cs) {
  std::string s;
  for (const auto& c : cs) {
    if (!s.empty()) s += " + ";
    s += gur::fast::label(c);
  }
  return s;
}

[[maybe_unused]] std::string config_text(const gur::fast::Config& c) {
  return strf("(%g, %g, %g)", c.x, c.y, c.phi);
}

int run_check(const PlanOptions& o) {
  if (!o.from.empty() || !o.to.empty() || !o.out.empty() || !o.svg.empty() || o.length != 0.0) {
    std::cerr << "gur plan: --check takes a plan and a task only (no --from, --to, --length, "
                 "--out or --svg)\n";
    return kExitBadInput;
  }
  const auto loaded = load_task(o.file, std::cerr);
  if (!loaded) return kExitBadInput;
  gur::io::PlanParse parsed;
  std::string source = o.check;
  if (o.check == "-") {
    source = "<stdin>";
    std::vector<gur::fast::Diagnostic> ds;
    if (const auto text = read_stdin(ds)) {
      parsed = gur::io::parse_plan(*text);
    } else {
      parsed.diagnostics = std::move(ds);
    }
  } else {
    parsed = gur::io::read_plan_file(o.check);
  }
  std::vector<gur::motion::PlanIssue> issues;
  if (parsed.ok()) issues = gur::motion::check_plan(*parsed.plan, loaded->task);
  const bool valid = parsed.ok() && issues.empty();
  if (o.json) {
    OJson list = OJson::array();
    for (const auto& d : parsed.diagnostics) {
      list.push_back({{"path", d.path}, {"message", gur::io::sanitize_utf8(d.message)}});
    }
    for (const auto& i : issues) {
      list.push_back({{"path", i.path}, {"message", gur::io::sanitize_utf8(i.message)}});
    }
    OJson answer = {{"plan", gur::io::sanitize_utf8(source)},
                    {"task", gur::io::sanitize_utf8(loaded->task.name)},
                    {"valid", valid},
                    {"issues", std::move(list)}};
    if (parsed.ok()) answer["segments"] = parsed.plan->segments.size();
    std::cout << answer.dump(2) << '\n';
    return valid ? kExitOk : kExitBadInput;
  }
  if (!parsed.ok()) {
    print_diagnostics(std::cerr, source, parsed.diagnostics);
    std::cerr << source << ": not a valid gur-plan/1 document\n";
    return kExitBadInput;
  }
  for (const auto& i : issues) {
    std::cerr << gur::io::sanitize_utf8(source) << ": " << i.path << ": "
              << gur::io::sanitize_utf8(i.message) << '\n';
  }
  if (!valid) {
    std::cerr << source << ": the plan does not fit task \"" << loaded->task.name << "\" ("
              << loaded->source << "): " << issues.size() << " issue"
              << (issues.size() == 1 ? "" : "s") << '\n';
    return kExitBadInput;
  }
  std::size_t carcs = 0;
  for (const auto& s : parsed.plan->segments) carcs += s.kind == gur::motion::SegmentKind::carc;
  std::cout << source << ": a valid plan for task \"" << loaded->task.name << "\" ("
            << loaded->source << "): " << parsed.plan->segments.size() << " segments ("
            << parsed.plan->segments.size() - carcs << " free, " << carcs << " C-arcs)\n";
  return kExitOk;
}

#ifdef GUR_HAVE_EXACT
const char* place_text(gur::exact::Place p) {
  switch (p) {
    case gur::exact::Place::free:
      return "free";
    case gur::exact::Place::contact:
      return "in contact";
    case gur::exact::Place::inside:
      return "inside the C-obstacle";
  }
  return "free";
}
#endif

int run_plan_budgeted(const PlanOptions& o, CommandBudget& cb) {
  if (!o.check.empty()) return run_check(o);
  if (!o.file.empty() && (o.from.empty() || o.to.empty())) {
    std::cerr << "gur plan: with a task FILE, give --from and --to (the defaults " << kDefaultFrom
              << " and " << kDefaultTo << " are for the built-in peg-in-hole)\n";
    return kExitBadInput;
  }
  std::vector<double> from, to;
  const std::string from_text = o.from.empty() ? kDefaultFrom : o.from;
  const std::string to_text = o.to.empty() ? kDefaultTo : o.to;
  if (!parse_number_list(from_text, 3, from)) {
    std::cerr << "gur plan: --from expects X,Y,PHI (three numbers), got \"" << from_text << "\"\n";
    return kExitBadInput;
  }
  if (!parse_number_list(to_text, 3, to)) {
    std::cerr << "gur plan: --to expects X,Y,PHI (three numbers), got \"" << to_text << "\"\n";
    return kExitBadInput;
  }
  for (const std::string* path : {&o.out, &o.svg}) {
    if (path->empty()) continue;
    if (const std::string e = check_output_file(*path); !e.empty()) {
      std::cerr << "gur plan: " << (path == &o.out ? "--out" : "--svg") << ": " << e << '\n';
      return kExitBadInput;
    }
  }
  const auto loaded = load_task(o.file, std::cerr);
  if (!loaded) return kExitBadInput;
  const gur::fast::Task& task = loaded->task;
#ifdef GUR_HAVE_EXACT
  gur::exact::PlanRequest req;
  req.from = {from[0], from[1], from[2]};
  req.to = {to[0], to[1], to[2]};
  req.length = o.length;
  cb.set_what("exact slice");
  const gur::exact::PlanResult r = gur::exact::plan_path(task, req, cb.budget());
  if (r.status != gur::exact::PlanStatus::ok) {
    std::cerr << "gur plan: " << r.message << '\n';
    return kExitBadInput;
  }
  // The planner's plan must pass the check `gur execute` applies.
  const auto issues = gur::motion::check_plan(r.plan, task);
  if (!issues.empty()) {
    std::cerr << "gur plan: the plan found does not pass its own check (a bug):\n";
    for (const auto& i : issues) std::cerr << "  " << i.path << ": " << i.message << '\n';
    return kExitFailed;
  }
  const std::string doc = gur::io::serialize_plan(r.plan);
  if (!o.out.empty()) {
    if (const std::string e = write_file_atomic(o.out, doc); !e.empty()) {
      std::cerr << "gur plan: cannot write " << e << '\n';
      return kExitFailed;
    }
  }
  if (!o.svg.empty()) {
    SliceView v = view_of_exact(task, r.slice);
    v.status =
        "plan: " + std::to_string(r.plan.segments.size()) + " segments, cost " + strf("%g", r.cost);
    DrawOptions d;
    d.has_at = true;
    d.at = r.plan.segments.back().n_g.position();
    d.path.push_back(r.plan.segments.front().n_i.position());
    for (const auto& s : r.plan.segments) {
      d.path.push_back(s.n_g.position());
      d.path_free.push_back(s.kind == gur::motion::SegmentKind::free);
    }
    if (const std::string e = write_file_atomic(o.svg, slice_svg(task, v, d)); !e.empty()) {
      std::cerr << "gur plan: cannot write " << e << '\n';
      return kExitFailed;
    }
  }
  if (o.json) {
    std::cout << doc;
    return kExitOk;
  }
  std::cout << "gur plan: " << task.name << " (" << loaded->source << "), from "
            << config_text(req.from) << " (" << place_text(r.start) << ") to "
            << config_text(req.to) << " (" << place_text(r.goal)
            << "), in the exact C-slice at t = tan(phi/2) = " << r.slice.t.str() << '\n';
  std::cout << strf("L = %g%s; cost %g (path length in (x, y, L*phi)); %zu segments\n",
                    r.plan.length, o.length == 0.0 ? " (the task's characteristic length)" : "",
                    r.cost, r.plan.segments.size());
  for (std::size_t k = 0; k < r.plan.segments.size(); ++k) {
    const auto& s = r.plan.segments[k];
    std::cout << strf("  %2zu  %-4s  %s -> %s", k, gur::motion::to_string(s.kind),
                      config_text(s.n_i).c_str(), config_text(s.n_g).c_str());
    if (s.kind == gur::motion::SegmentKind::carc) {
      std::cout << "  on " << labels(s.contacts) << "  (C-item from {" << labels(s.edge_from)
                << "} to {" << labels(s.edge_to) << "})";
    }
    std::cout << '\n';
  }
  if (!o.out.empty()) std::cout << "wrote " << o.out << '\n';
  if (!o.svg.empty()) std::cout << "wrote " << o.svg << '\n';
  return kExitOk;
#else
  (void)task;
  (void)cb;
  std::cerr << "gur plan: planning needs the exact reference; this gur was built with "
               "GUR_BUILD_EXACT=OFF (gur plan --check works without it)\n";
  return kExitBadInput;
#endif
}

int run_plan(const PlanOptions& o) {
  return run_with_budget("gur plan", o.max_seconds,
                         [&](CommandBudget& cb) { return run_plan_budgeted(o, cb); });
}

}  // namespace

Command add_plan(CLI::App& parent) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "plan",
      "A compliant C-path (gur-plan/1) from --from to --to within the exact C-slice of one "
      "orientation: a free approach to the nearest contact, then C-arcs over C-items along "
      "the shortest path of G_contact (Boost.Graph Dijkstra). With --check PLAN.json: whether "
      "a plan fits the task (exit 0, or 2 with the JSON path and message of every issue). "
      "docs/plan.md.");
  cmd->add_option("FILE", o->file,
                  "Task file (gur-task/1), - for standard input; default: the built-in "
                  "peg-in-hole");
  cmd->add_option("--from", o->from,
                  std::string("Start configuration X,Y,PHI (PHI in radians); default for the "
                              "built-in task: ") +
                      kDefaultFrom);
  cmd->add_option("--to", o->to,
                  std::string("Goal configuration X,Y,PHI, with the start's PHI (one C-slice); "
                              "default for the built-in task: ") +
                      kDefaultTo);
  cmd->add_option("--length", o->length,
                  "The length L one radian counts as in path lengths (default: the task's "
                  "characteristic length)")
      ->check(positive_at_most(1e300));
  cmd->add_option("--out", o->out, "Write the plan (gur-plan/1) to this file");
  cmd->add_option("--svg", o->svg, "Draw the C-slice with the plan into this SVG file");
  cmd->add_option("--check", o->check,
                  "Check this plan file (gur-plan/1, - for standard input) against the task "
                  "instead of planning");
  add_max_seconds_option(*cmd, o->max_seconds);
  cmd->add_flag("--json", o->json,
                "Write the plan document (as --out writes it) on standard output; with "
                "--check: {plan, task, valid, issues: [{path, message}], segments}");
  return {cmd, [o] { return run_plan(*o); }};
}

}  // namespace gur::cli
