// gur partition [FILE] [--json] [--float]: the cell partition of C_contact
// over all orientations — the critical orientations and the C-item table
// (docs/cell-partition.md §6, §10, §11). Exact builds compute the exact
// partition (critical orientations as algebraic numbers) and the float one,
// and cross-check them; a GUR_BUILD_EXACT=OFF build gives the float one.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "budget_option.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "gur/fast/slice_partition.hpp"
#include "gur/io/format.hpp"
#include "slice_view.hpp"

#ifdef GUR_HAVE_EXACT
#include "eval_exact.hpp"
#include "gur/compare/slice_check.hpp"
#include "gur/exact/slice_partition.hpp"
#endif

namespace gur::cli {

using io::strf;

namespace {

struct PartitionOptions {
  std::string file;
  bool json = false;
  bool float_path = false;
  double max_seconds = kNoMaxSeconds;
};

int run_budgeted(const PartitionOptions& o, CommandBudget& cb);

int run_partition(const PartitionOptions& o) {
  return run_with_budget("gur partition", o.max_seconds,
                         [&](CommandBudget& cb) { return run_budgeted(o, cb); });
}

int run_budgeted(const PartitionOptions& o, CommandBudget& cb) {
  const auto loaded = load_task(o.file, std::cerr);
  if (!loaded) return kExitBadInput;
  const gur::fast::Task& task = loaded->task;
  const std::string name = task.name.empty() ? loaded->source : task.name;

#ifdef GUR_HAVE_EXACT
  if (!o.float_path) {
    namespace ex = gur::exact;
    cb.set_what("exact partition");
    const ex::Partition p = ex::compute_partition(task, cb.budget());
    if (o.json) {
      const OJson a = partition_answer(task, p, cb.budget());
      std::cout << OJson{{"partition", a}}.dump(2) << '\n';
      bool violations = false;
      for (const auto& [k, v] : a.at("check").items()) {
        if (v.is_object() && v.value("violations", 0) > 0) violations = true;
      }
      return violations ? kExitFailed : kExitOk;
    }
    std::cout << "gur partition: " << name << "\n\nexact partition: " << p.critical.size()
              << " critical orientations, " << p.items.size() << " C-items ("
              << p.stats.potential_candidates << " potential candidate contacts, "
              << p.stats.event_polynomials << " event polynomials, " << p.stats.candidate_roots
              << " candidate roots, " << p.stats.slices << " exact slices, "
              << strf("%.2f s", p.stats.seconds) << ")\n";
    std::cout
        << "  critical orientations (phi, events; t = tan(phi/2) exactly, t = inf at phi = pi):\n";
    for (const auto& c : p.critical) {
      std::string ev;
      for (const auto e : c.events)
        ev += std::string(ev.empty() ? "" : ",") + gur::fast::to_string(e);
      std::cout << strf("    %-22.17g %s\n      t = %s\n", c.t.phi, ev.c_str(), c.t.str().c_str());
    }
    std::cout << "\nC-item table:\n" << ex::citem_table(p);
    cb.set_what("float partition");
    const gur::fast::Partition fl = gur::fast::compute_partition(task, cb.budget());
    std::cout << '\n';
    cb.set_what("cross-check");
    cb.check("the cross-check of the float partition against the exact one");
    print_float_partition(std::cout, fl);
    const gur::compare::SliceReport r = gur::compare::check_partition(task, p, fl);
    const auto t = r.total();
    std::cout << "\ncross-check of the float partition against the exact one: " << t.checks
              << " checks, " << t.certified << " certified, " << t.uncertain << " uncertain, "
              << t.violations << " violations\n";
    for (std::size_t q = 0; q < gur::compare::kSliceQuantityCount; ++q) {
      const auto& c = r.counts[q];
      if (c.checks == 0) continue;
      std::cout << strf(
          "  %-22s %6llu checks, %6llu certified, %6llu uncertain, %llu violations\n",
          std::string(gur::compare::to_string(static_cast<gur::compare::SliceQuantity>(q))).c_str(),
          static_cast<unsigned long long>(c.checks), static_cast<unsigned long long>(c.certified),
          static_cast<unsigned long long>(c.uncertain),
          static_cast<unsigned long long>(c.violations));
    }
    for (const auto& v : r.violations) std::cout << "  VIOLATION " << v << '\n';
    std::cout << (r.ok() ? "the float partition agrees with the exact one (C-items of the generic "
                           "orientations and critical orientations within the float bounds)\n"
                         : "the float partition DISAGREES with the exact one\n");
    return r.ok() ? kExitOk : kExitFailed;
  }
#endif
  cb.set_what("float partition");
  const gur::fast::Partition fl = gur::fast::compute_partition(task, cb.budget());
  if (o.json) {
    std::cout << OJson{{"partition", {{"float", float_partition_json(fl)}}}}.dump(2) << '\n';
    return kExitOk;
  }
  std::cout << "gur partition: " << name << "\n\n";
  print_float_partition(std::cout, fl);
#ifndef GUR_HAVE_EXACT
  std::cout << "\n(float path only: this gur was built with GUR_BUILD_EXACT=OFF. The exact "
               "partition — critical orientations as algebraic numbers, closed ends, C-items "
               "that exist at one critical orientation only — needs the exact reference.)\n";
#endif
  return kExitOk;
}

}  // namespace

Command add_partition(CLI::App& parent) {
  auto o = std::make_shared<PartitionOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "partition",
      "The cell partition of C_contact over all orientations: the critical orientations and the "
      "C-item table (each C-face between two C-edges over an interval of orientations). Exact "
      "builds print the exact partition and the float one and cross-check them (exit 1 on a "
      "violation); otherwise the float partition (docs/cell-partition.md).");
  cmd->add_option("FILE", o->file,
                  "Task file (gur-task/1), - for standard input; default: the built-in "
                  "peg-in-hole");
  cmd->add_flag("--float", o->float_path, "The float partition only (no exact one, no check)");
  add_max_seconds_option(*cmd, o->max_seconds);
  add_json_flag(*cmd, o->json);
  return {cmd, [o] { return run_partition(*o); }};
}

}  // namespace gur::cli
