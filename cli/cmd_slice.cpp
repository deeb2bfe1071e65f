// gur slice [FILE] --phi PHI [--t T] [--svg OUT.svg] [--json] [--float]: the
// C-slice at one orientation — the candidate C-faces, C_contact (pieces and
// C-edges), the free cells — as text, JSON or an SVG drawing
// (docs/cell-partition.md §11). Exact builds compute the exact slice at the
// rational t = tan(φ/2) nearest φ and certify the float one against it; a
// GUR_BUILD_EXACT=OFF build gives the float slice.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "budget_option.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "eval_exact.hpp"
#include "gur/fast/slice.hpp"
#include "gur/io/format.hpp"
#include "gur/io/text.hpp"
#include "options.hpp"
#include "output.hpp"
#include "slice_view.hpp"

#ifdef GUR_HAVE_EXACT
#include "gur/compare/slice_check.hpp"
#include "gur/exact/slice.hpp"
#endif

namespace gur::cli {

using io::strf;

namespace {

struct SliceOptions {
  std::string file;
  double phi = std::numeric_limits<double>::quiet_NaN();
  std::string t;
  double tolerance = 1e-12;
  std::string svg;
  std::string view;
  std::string at;
  bool json = false;
  bool float_path = false;
  double max_seconds = kNoMaxSeconds;
};

#ifdef GUR_HAVE_EXACT
namespace ex = gur::exact;

std::string status_of(const gur::compare::SliceReport& r, const gur::fast::Slice& fl) {
  const auto& p = r[gur::compare::SliceQuantity::slice_pieces];
  const auto t = r.total();
  if (!r.ok()) {
    return strf("float slice: %llu VIOLATIONS against the exact slice: %s",
                static_cast<unsigned long long>(r.violation_count),
                r.violations.empty() ? "" : r.violations.front().c_str());
  }
  if (p.uncertain > 0 || fl.uncertain) {
    return strf(
        "float slice: uncertain (%zu decisions within their bounds of a tie, %zu of them about "
        "the free cells): %llu of %llu checks certified, the rest not decided by the float path, "
        "0 violations",
        fl.uncertain_decisions, fl.uncertain_cell_decisions,
        static_cast<unsigned long long>(t.certified), static_cast<unsigned long long>(t.checks));
  }
  return strf(
      "float slice: certified against the exact one (%llu checks: same pieces, contacts, C-edges "
      "and free cells, vertices within their bounds)",
      static_cast<unsigned long long>(t.checks));
}
#endif

// The drawing options from --view and --at; false (with a message) when
// either is malformed.
bool draw_options(const SliceOptions& o, DrawOptions& d) {
  std::vector<double> xs;
  if (!o.view.empty()) {
    if (!parse_number_list(o.view, 4, xs) || !(xs[2] > xs[0]) || !(xs[3] > xs[1])) {
      std::cerr << "gur slice: --view expects x0,y0,x1,y1 with x0 < x1 and y0 < y1, got \""
                << o.view << "\"\n";
      return false;
    }
    d.has_view = true;
    d.view_x0 = xs[0], d.view_y0 = xs[1], d.view_x1 = xs[2], d.view_y1 = xs[3];
  }
  if (!o.at.empty()) {
    if (!parse_number_list(o.at, 2, xs)) {
      std::cerr << "gur slice: --at expects x,y, got \"" << o.at << "\"\n";
      return false;
    }
    d.has_at = true;
    d.at = {xs[0], xs[1]};
  }
  return true;
}

int write_svg(const SliceOptions& o, const gur::fast::Task& task, const SliceView& v,
              const DrawOptions& d) {
  if (o.svg.empty()) return kExitOk;
  if (const std::string e = write_file_atomic(o.svg, slice_svg(task, v, d)); !e.empty()) {
    std::cerr << "gur slice: cannot write " << e << '\n';
    return kExitFailed;
  }
  if (!o.json) std::cout << "wrote " << o.svg << '\n';
  return kExitOk;
}

int run_budgeted(const SliceOptions& o, CommandBudget& cb);

int run_slice(const SliceOptions& o) {
  return run_with_budget("gur slice", o.max_seconds,
                         [&](CommandBudget& cb) { return run_budgeted(o, cb); });
}

int run_budgeted(const SliceOptions& o, CommandBudget& cb) {
  const bool have_phi = std::isfinite(o.phi);
  if (have_phi == !o.t.empty()) {
    std::cerr << "gur slice: give exactly one of --phi (radians) and --t (tan(phi/2), exact)\n";
    return kExitBadInput;
  }
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance)) {
    std::cerr << "gur slice: --tolerance must be a positive finite number\n";
    return kExitBadInput;
  }
  if (o.t.size() > kMaxTChars) {
    std::cerr << "gur slice: --t: " << o.t.size() << " characters; an exact t has at most "
              << kMaxTChars << '\n';
    return kExitBadInput;
  }
  DrawOptions draw;
  if (!draw_options(o, draw)) return kExitBadInput;
  if (!o.svg.empty()) {
    if (const std::string e = check_output_file(o.svg); !e.empty()) {
      std::cerr << "gur slice: --svg: " << e << '\n';
      return kExitBadInput;
    }
  }
  const auto loaded = load_task(o.file, std::cerr);
  if (!loaded) return kExitBadInput;
  const gur::fast::Task& task = loaded->task;

#ifdef GUR_HAVE_EXACT
  if (!o.float_path) {
    ex::HalfAngle t;
    try {
      t = have_phi ? ex::HalfAngle::near(o.phi, o.tolerance) : ex::HalfAngle::parse(o.t);
    } catch (const std::exception& e) {
      std::cerr << "gur slice: " << (have_phi ? "--phi" : "--t") << ": " << e.what() << '\n';
      return kExitBadInput;
    }
    cb.set_what("exact slice");
    const ex::Slice s = ex::compute_slice(task, t, cb.budget());
    const gur::compare::FloatRotation fr = gur::compare::float_rotation(s);
    cb.set_what("float slice");
    gur::fast::SliceOptions so;
    so.budget = &cb.budget();
    const gur::fast::Slice fl = gur::fast::compute_slice(task, fr.r, fr.err, so);
    cb.set_what("cross-check");
    cb.check("the certification of the float slice against the exact one");
    const gur::compare::SliceReport rep = gur::compare::check_slice(s, fl);
    SliceView v = view_of_exact(task, s);
    v.status = status_of(rep, fl);
    if (o.json) {
      gur::io::Json body = gur::io::Json::object();
      if (have_phi) body["phi"] = o.phi;
      std::cout << OJson{{"slice", slice_answer(task, s, body)}}.dump(2) << '\n';
    } else {
      print_slice(std::cout, v);
    }
    const int code = write_svg(o, task, v, draw);
    if (code != kExitOk) return code;
    return rep.ok() ? kExitOk : kExitFailed;
  }
#endif
  if (!o.t.empty()) {
    std::cerr << "gur slice: --t (an exact orientation) needs the exact reference; this gur was "
                 "built with GUR_BUILD_EXACT=OFF (use --phi for the float slice)\n";
    return kExitBadInput;
  }
  cb.set_what("float slice");
  gur::fast::SliceOptions so;
  so.budget = &cb.budget();
  const gur::fast::Slice fl = gur::fast::compute_slice(task, o.phi, so);
  const SliceView v = view_of(task, fl, o.phi);
  if (o.json) {
    std::cout << OJson{{"slice", {{"phi", o.phi}, {"float", float_slice_json(fl)}}}}.dump(2)
              << '\n';
  } else {
    print_slice(std::cout, v);
#ifndef GUR_HAVE_EXACT
    std::cout << "(float path only: this gur was built with GUR_BUILD_EXACT=OFF, so the float "
                 "slice is not certified against the exact one)\n";
#endif
  }
  return write_svg(o, task, v, draw);
}

}  // namespace

Command add_slice(CLI::App& parent) {
  auto o = std::make_shared<SliceOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "slice",
      "The C-slice of a task at one orientation: the candidate C-faces with their labels, "
      "C_contact (pieces and C-edges), the free cells (vertical decomposition of C_free) and "
      "G_free, as text, JSON (--json) or an SVG drawing (--svg). Exact builds compute the exact "
      "slice at the rational t = tan(phi/2) nearest phi and certify the float slice against it "
      "(exit 1 on a violation); otherwise the float slice (docs/cell-partition.md).");
  cmd->add_option("FILE", o->file,
                  "Task file (gur-task/1), - for standard input; default: the built-in "
                  "peg-in-hole");
  cmd->add_option("--phi", o->phi, "Orientation of A, radians");
  cmd->add_option("--t", o->t,
                  "Orientation as t = tan(phi/2), exactly: p/q, a decimal, or inf (exact builds)");
  cmd->add_option("--tolerance", o->tolerance,
                  "With --phi: relative distance allowed between tan(phi/2) and the rational t")
      ->capture_default_str();
  cmd->add_option("--svg", o->svg, "Also draw the slice into this SVG file");
  cmd->add_option("--view", o->view,
                  "With --svg: the window of {W} to draw, x0,y0,x1,y1 (default: all of it)");
  cmd->add_option("--at", o->at,
                  "With --svg: draw A with its reference point at x,y (default: at the C-edge "
                  "deepest in a slot of C_contact)");
  cmd->add_flag("--float", o->float_path,
                "Use the float path only (no exact slice, no certification)");
  add_max_seconds_option(*cmd, o->max_seconds);
  add_json_flag(*cmd, o->json);
  return {cmd, [o] { return run_slice(*o); }};
}

}  // namespace gur::cli
