// gur certify: the certification campaign (docs/certification.md). Every
// float result of the on-line path against the exact reference over
// generated cases; a failed case is written as a `gur eval` query that
// reproduces it.
//
//   gur certify --cases N --seed S [--slices N] [--partitions P] [--shard K/M|auto|auto/M]
//               [--jobs J] [--out DIR] [--json] [--report FILE]
//   gur certify --seed S --case I [--out DIR]        one case, regenerated alone
//   gur certify --replay FILE...                     gur eval estimate, slice or partition queries
//   gur certify --merge FILE...                      the reports of the shards, as one
// Built only with the exact reference (GUR_HAVE_EXACT).
#ifdef GUR_HAVE_EXACT
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gur/compare/campaign.hpp"
#include "gur/compare/crosscheck.hpp"
#include "gur/compare/generators.hpp"
#include "gur/compare/report_json.hpp"
#include "gur/compare/shard.hpp"
#include "gur/compare/slice_check.hpp"
#include "gur/io/format.hpp"
#include "gur/io/query.hpp"
#include "gur/io/task_io.hpp"
#include "options.hpp"
#include "output.hpp"

namespace gur::cli {

using io::strf;

namespace {

namespace cmp = gur::compare;

/// The largest campaign one command may ask for (a billion cases is a
/// cluster-week, see docs/certification.md), the largest number of slice or
/// partition cases, and the precisions of the exact reference (MPFR bits).
constexpr std::uint64_t kMaxCases = 1'000'000'000'000;
constexpr std::uint64_t kMaxSliceCases = 1'000'000'000;
constexpr unsigned kMinBits = 53;
constexpr unsigned kMaxBits = 1u << 16;
/// The most threads --jobs asks for.
constexpr std::uint64_t kMaxJobs = 4096;

struct CertifyOptions {
  std::uint64_t cases = 1000;
  std::uint64_t seed = 1;
  std::uint64_t slices = 48;
  std::uint64_t partitions = 2;
  std::string shard = "0/1";
  /// Threads of the on-line cases (0: available_cores()).
  unsigned jobs = 0;
  std::string out = "certify-failures";
  std::string report;
  std::vector<std::string> merge;
  std::vector<std::string> replay;
  std::int64_t one_case = -1;
  unsigned bits = 128;
  unsigned max_bits = 1024;
  /// Cross-check with the exact path only (no filter tier).
  bool exact_only = false;
  bool interval_twin = false;
  bool json = false;
  bool quiet = false;
  /// Seconds between progress lines when standard error is not a terminal
  /// (0: none); on a terminal one line is redrawn four times a second.
  double progress_interval = 60.0;
};

std::string read_text(const std::string& path, std::string& error) {
  std::vector<gur::fast::Diagnostic> ds;
  const auto text = read_file(path, ds);
  if (!text) {
    error = ds.empty() ? path + ": cannot read" : ds.front().message;
    return {};
  }
  return *text;
}

// The reproducer of a failed case: the gur eval query and a note saying
// what failed and how to regenerate the whole case.
std::string write_reproducer(const std::string& out, const cmp::Case& c, const cmp::CaseResult& r) {
  // Unresolved comparisons (not failures) go to OUT/unresolved/.
  const std::string dir = r.failed() ? out : out + "/unresolved";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string base = dir + "/case-" + std::to_string(c.index);
  if (const std::string e = write_file_atomic(base + ".json", cmp::case_to_query(c) + '\n');
      !e.empty()) {
    std::cerr << "gur certify: cannot write " << e << '\n';
    return {};
  }
  std::ostringstream n;
  n << "gur certify: case " << c.index << " of seed " << c.seed << " (generator " << c.generator
    << ")\n"
    << "regenerate the whole case: gur certify --seed " << c.seed << " --case " << c.index << "\n"
    << "replay the estimator part: gur certify --replay " << base << ".json\n"
    << "                           gur eval --input " << base << ".json\n\n";
  for (const cmp::Failure& f : r.failures) {
    n << cmp::to_string(f.quantity);
    if (f.step >= 0) n << " (observation " << f.step << ")";
    n << ": " << f.detail << '\n';
  }
  if (const std::string e = write_file_atomic(base + ".txt", n.str()); !e.empty()) {
    std::cerr << "gur certify: cannot write " << e << '\n';
    return {};
  }
  return base + ".json";
}

// The reproducer of a failed slice or partition case: the gur eval query
// (its answer holds the exact and float results and their check) and a
// note with the commands that replay it.
std::string write_slice_reproducer(const std::string& out, const cmp::SliceCampaignCase& c,
                                   const cmp::SliceReport& r) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  const std::string kind(cmp::to_string(c.kind));
  const std::string base = out + "/" + kind + "-" + std::to_string(c.index);
  for (const auto& [file, text] :
       {std::pair{base + ".json", cmp::slice_case_to_query(c) + '\n'},
        std::pair{base + ".task.json", gur::io::serialize_task(c.task) + '\n'}}) {
    if (const std::string e = write_file_atomic(file, text); !e.empty()) {
      std::cerr << "gur certify: cannot write " << e << '\n';
      return {};
    }
  }
  std::ostringstream n;
  n << "gur certify: " << cmp::slice_case_context(c);
  if (c.kind == cmp::SliceCaseKind::slice) n << ", t = " << c.t.str();
  n << "\nreplay the whole check:  gur certify --replay " << base << ".json\n"
    << "the answer with its check: gur eval --input " << base << ".json\n"
    << "                           gur " << kind << ' ' << base << ".task.json"
    << (c.kind == cmp::SliceCaseKind::slice ? " --t " + c.t.str() : std::string()) << "\n\n";
  for (const std::string& v : r.violations) n << v << '\n';
  if (const std::string e = write_file_atomic(base + ".txt", n.str()); !e.empty()) {
    std::cerr << "gur certify: cannot write " << e << '\n';
    return {};
  }
  return base + ".json";
}

int replay_slice_case(const std::string& path, const cmp::SliceCampaignCase& c) {
  const cmp::SliceReport r = cmp::check_slice_case(c);
  const cmp::SliceCount t = r.total();
  std::cout << strf(
      "%s: %s%s%s: %llu checks, %llu certified, %llu uncertain, %llu violations: %s\n",
      path.c_str(), std::string(cmp::to_string(c.kind)).c_str(),
      c.kind == cmp::SliceCaseKind::slice ? " at t = " : "",
      c.kind == cmp::SliceCaseKind::slice ? c.t.str().c_str() : "",
      static_cast<unsigned long long>(t.checks), static_cast<unsigned long long>(t.certified),
      static_cast<unsigned long long>(t.uncertain), static_cast<unsigned long long>(t.violations),
      r.ok() ? "ok" : "FAILED");
  for (const std::string& v : r.violations) std::cout << "  " << v << '\n';
  return r.ok() ? kExitOk : kExitFailed;
}

void print_failures(std::ostream& os, const cmp::Case& c, const cmp::CaseResult& r) {
  for (const cmp::Failure& f : r.failures) {
    os << "  case " << c.index << " (" << (c.generator.empty() ? "query" : c.generator) << ") "
       << cmp::to_string(f.quantity);
    if (f.step >= 0) os << " observation " << f.step;
    os << ": " << f.detail << '\n';
  }
}

int emit(const cmp::Report& r, const CertifyOptions& o) {
  if (!o.report.empty()) {
    if (const std::string e = write_file_atomic(o.report, cmp::report_to_json(r) + '\n');
        !e.empty()) {
      std::cerr << "gur certify: --report: cannot write " << e << '\n';
      return kExitFailed;
    }
  }
  if (o.json) {
    std::cout << cmp::report_to_json(r) << '\n';
  } else {
    std::cout << cmp::format_report(r);
  }
  return r.failed_any() ? kExitFailed : kExitOk;
}

int run_merge(const CertifyOptions& o) {
  std::optional<cmp::Report> all;
  for (const std::string& path : o.merge) {
    std::string error;
    const std::string text = read_text(path, error);
    if (!error.empty()) {
      std::cerr << "gur certify: " << error << '\n';
      return kExitBadInput;
    }
    auto r = cmp::report_from_json(text, error);
    if (!r) {
      std::cerr << "gur certify: " << path << ": " << error << '\n';
      return kExitBadInput;
    }
    if (!all) {
      all = std::move(*r);
    } else if (auto e = all->merge(*r)) {
      std::cerr << "gur certify: " << path << ": " << *e << '\n';
      return kExitBadInput;
    }
  }
  if (!all->complete()) {
    std::cerr << strf("gur certify: warning: %zu of %u shards merged\n", all->shards.size(),
                      all->shard_count);
  }
  return emit(*all, o);
}

int run_replay(const CertifyOptions& o) {
  bool failed = false;
  cmp::CrossCheckOptions copt{o.bits, o.max_bits, false, o.exact_only};
  copt.interval_twin = o.interval_twin;
  for (const std::string& path : o.replay) {
    std::string error;
    const std::string text = read_text(path, error);
    if (!error.empty()) {
      std::cerr << "gur certify: " << error << '\n';
      return kExitBadInput;
    }
    // Slice and partition queries replay the slice and partition check.
    {
      std::vector<gur::fast::Diagnostic> ds;
      const auto env = gur::io::parse_query(text, ds);
      if (env && env->kind != gur::io::QueryKind::estimate) {
        const auto sc = cmp::slice_case_from_query(text, error);
        if (!sc) {
          std::cerr << "gur certify: " << path << ": " << error << '\n';
          return kExitBadInput;
        }
        failed = replay_slice_case(path, *sc) != kExitOk || failed;
        continue;
      }
    }
    const auto c = cmp::case_from_query(text, error);
    if (!c) {
      std::cerr << "gur certify: " << path << ": " << error << '\n';
      return kExitBadInput;
    }
    const cmp::CaseResult r = cmp::cross_check(*c, copt);
    cmp::Tally all;
    for (const cmp::Tally& t : r.tally) all.merge(t);
    std::cout << strf(
        "%s: %llu checks, %llu certified, %llu uncertain, %llu violations, %llu "
        "unresolved, worst ratio %.3g: %s\n",
        path.c_str(), static_cast<unsigned long long>(all.checks),
        static_cast<unsigned long long>(all.certified),
        static_cast<unsigned long long>(all.uncertain),
        static_cast<unsigned long long>(all.violations),
        static_cast<unsigned long long>(all.unresolved), all.worst_ratio,
        r.failed() ? "FAILED" : (r.unresolved() ? "ok (unresolved comparisons listed)" : "ok"));
    print_failures(std::cout, *c, r);
    // Unresolved comparisons are listed, not failures (docs/certification.md).
    failed = failed || r.failed();
  }
  return failed ? kExitFailed : kExitOk;
}

int run_one(const CertifyOptions& o) {
  const auto index = static_cast<std::uint64_t>(o.one_case);
  const cmp::Case c = cmp::generate(o.seed, index);
  const cmp::CaseResult r = cmp::cross_check(c, {o.bits, o.max_bits, true});
  cmp::Report rep;
  rep.seed = o.seed;
  rep.cases = index + 1;
  rep.shards = {0};
  rep.add(c, r);
  std::cout << strf("case %llu of seed %llu: generator %s, contact %s, %zu observations, %u bits\n",
                    static_cast<unsigned long long>(index), static_cast<unsigned long long>(o.seed),
                    c.generator.c_str(), gur::fast::label(c.contact).c_str(), c.observations.size(),
                    r.bits);
  if (r.failed() || r.unresolved()) {
    print_failures(std::cout, c, r);
    const std::string file = write_reproducer(o.out, c, r);
    if (!file.empty()) std::cout << "reproducer: " << file << '\n';
  }
  std::cout << "\nthe worst check of each quantity:\n";
  for (std::size_t q = 0; q < cmp::kQuantityCount; ++q) {
    if (r.worst[q].empty()) continue;
    std::cout << "  " << cmp::to_string(static_cast<cmp::Quantity>(q)) << ": " << r.worst[q]
              << '\n';
  }
  std::cout << '\n' << cmp::format_report(rep);
  return r.failed() ? kExitFailed : kExitOk;
}

int run_campaign(const CertifyOptions& o) {
  cmp::CampaignOptions c;
  c.cases = o.cases;
  c.seed = o.seed;
  c.check = {o.bits, o.max_bits, false, o.exact_only};
  c.check.interval_twin = o.interval_twin;
  c.slices = o.slices;
  c.partitions = o.partitions;
  c.jobs = o.jobs > 0 ? o.jobs : available_cores();
  cmp::Shard shard;
  if (const auto e = cmp::resolve_shard(o.shard, cmp::process_environment(), shard)) {
    std::cerr << "gur certify: --shard " << *e << '\n';
    return kExitBadInput;
  }
  c.shard = shard.k;
  c.shard_count = shard.m;
  if (!o.quiet && !shard.source.empty()) {
    std::cerr << strf("certify: shard %u/%u (%s)\n", shard.k, shard.m, shard.source.c_str());
  }
  const bool tty = isatty(STDERR_FILENO) != 0 && !o.quiet;
  // Progress: on a terminal one line redrawn every 250 ms; elsewhere (a log
  // file, a batch job) a whole line every --progress-interval seconds.
  const bool lines = !tty && !o.quiet && o.progress_interval > 0.0;
  const auto interval = tty ? std::chrono::duration<double>(0.25)
                            : std::chrono::duration<double>(o.progress_interval);
  auto progress = [&](const std::string& text) {
    if (tty) {
      std::cerr << '\r' << text << "   " << std::flush;
    } else {
      std::cerr << text << '\n' << std::flush;
    }
  };
  const std::uint64_t mine =
      c.cases > c.shard ? (c.cases - c.shard + c.shard_count - 1) / c.shard_count : 0;
  auto last = std::chrono::steady_clock::now();
  std::size_t written = 0;
  const cmp::CaseObserver observer = [&](const cmp::Case& k, const cmp::CaseResult& r,
                                         const cmp::Report& rep) {
    if (r.failed() || r.unresolved()) {
      if (written < 2 * cmp::kMaxReportedFailures) {
        const std::string file = write_reproducer(o.out, k, r);
        if (!file.empty()) ++written;
        if (tty) std::cerr << '\n';
        std::cerr << "gur certify: case " << k.index
                  << (r.failed() ? " failed" : " has an unresolved comparison") << "; reproducer "
                  << file << '\n';
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if ((tty || lines) && (now - last > interval || rep.cases_run == mine)) {
      last = now;
      const cmp::Tally t = rep.total();
      const double rate = rep.wall_seconds > 0 ? rep.cases_run / rep.wall_seconds : 0.0;
      const double eta = rate > 0 ? (mine - rep.cases_run) / rate : 0.0;
      progress(
          strf("certify: %llu/%llu cases (%.1f%%), %.0f cases/s, %llu violations, "
               "%llu unsound, ETA %.0f s",
               static_cast<unsigned long long>(rep.cases_run),
               static_cast<unsigned long long>(mine), mine ? 100.0 * rep.cases_run / mine : 100.0,
               rate, static_cast<unsigned long long>(t.violations),
               static_cast<unsigned long long>(t.soundness_failures), eta));
    }
  };
  std::size_t slices_written = 0;
  const std::uint64_t my_slices =
      (c.slices > c.shard ? (c.slices - c.shard + c.shard_count - 1) / c.shard_count : 0) +
      (c.partitions > c.shard ? (c.partitions - c.shard + c.shard_count - 1) / c.shard_count : 0);
  const cmp::SliceCaseObserver slice_observer =
      [&](const cmp::SliceCampaignCase& k, const cmp::SliceReport& r, const cmp::Report& rep) {
        const cmp::SliceCampaignPart& sp = rep.slices;
        if (!r.ok() && slices_written < cmp::kMaxReportedFailures) {
          const std::string file = write_slice_reproducer(o.out, k, r);
          if (!file.empty()) ++slices_written;
          if (tty) std::cerr << '\n';
          std::cerr << "gur certify: " << cmp::slice_case_context(k) << " failed; reproducer "
                    << file << '\n';
        }
        const std::uint64_t done = sp.slice_cases_run + sp.partition_cases_run;
        const auto now = std::chrono::steady_clock::now();
        if ((tty || lines) && (now - last > interval || done == my_slices)) {
          last = now;
          progress(strf("certify: %llu/%llu slice and partition cases, %llu violations",
                        static_cast<unsigned long long>(done),
                        static_cast<unsigned long long>(my_slices),
                        static_cast<unsigned long long>(sp.total().violations)));
        }
      };
  const cmp::Report r = cmp::run_campaign(c, observer, slice_observer);
  if (tty) std::cerr << '\n';
  if (!o.quiet) {
    const unsigned threads = cmp::campaign_threads(c);
    std::cerr << strf(
        "certify: %llu cases in %.1f s (%.1f CPU s, %u thread%s), %llu slice and partition cases "
        "in %.1f s (%.1f CPU s), %s\n",
        static_cast<unsigned long long>(r.cases_run), r.wall_seconds, r.cpu_seconds, threads,
        threads == 1 ? "" : "s",
        static_cast<unsigned long long>(r.slices.slice_cases_run) + r.slices.partition_cases_run,
        r.slices.wall_seconds, r.slices.cpu_seconds,
        r.failed_any() ? "FAILED" : "no violation, no soundness failure");
  }
  return emit(r, o);
}

int run_certify(const CertifyOptions& o) {
  if (o.max_bits < o.bits) {
    std::cerr << "gur certify: --max-bits must be at least --bits\n";
    return kExitBadInput;
  }
  // Where the results go is checked before any work: an unwritable
  // --report found after an hour-long campaign loses the campaign.
  if (!o.report.empty()) {
    if (const std::string e = check_output_file(o.report); !e.empty()) {
      std::cerr << "gur certify: --report: " << e << '\n';
      return kExitBadInput;
    }
  }
  if (o.merge.empty()) {
    if (const std::string e = check_output_dir(o.out); !e.empty()) {
      std::cerr << "gur certify: --out: " << e << '\n';
      return kExitBadInput;
    }
  }
  if (!o.merge.empty()) return run_merge(o);
  if (!o.replay.empty()) return run_replay(o);
  if (o.one_case >= 0) return run_one(o);
  return run_campaign(o);
}

}  // namespace

Command add_certify(CLI::App& parent) {
  auto o = std::make_shared<CertifyOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "certify",
      "Cross-check every float result of the on-line path against the exact reference over "
      "generated cases (docs/certification.md): per quantity, the checks certified, uncertain "
      "and in violation, the worst error/bound ratio and the soundness failures; then the slice "
      "and partition cross-check (the float C-slice and C-item list against the exact ones, "
      "--slices, --partitions). Exit 1 on any violation or soundness failure, each written as a "
      "gur eval query in --out.");
  cmd->add_option("--cases", o->cases, "Number of cases of the campaign (N)")
      ->check(at_most(kMaxCases))
      ->capture_default_str();
  cmd->add_option("--slices", o->slices,
                  "Number of slice cases: float C-slices against exact ones, over the families of "
                  "docs/cell-partition.md section 9.3 (0: none)")
      ->check(at_most(kMaxSliceCases))
      ->capture_default_str();
  cmd->add_option("--partitions", o->partitions,
                  "Number of partition cases: float C-item lists against exact partitions, "
                  "0.1-2 s each (0: none)")
      ->check(at_most(kMaxSliceCases))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the campaign (S): a case is a function of (S, index)")
      ->capture_default_str();
  cmd->add_option("--shard", o->shard,
                  "Run only the cases (and the slice and partition cases) with index = K (mod M), "
                  "K in [0, M); the reports of all M shards merge with --merge. auto: K and M "
                  "of a Slurm array task (SLURM_ARRAY_TASK_ID and _COUNT or _MIN/_MAX); auto/M: "
                  "K of a Kubernetes Indexed Job (JOB_COMPLETION_INDEX), M its completions "
                  "(docs/certification.md)")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", o->jobs,
                  "Threads the on-line cases run on (default: every core of the affinity mask); "
                  "the report is the same for every value. The slice and partition cases run on "
                  "one thread")
      ->check(count_within(1, kMaxJobs));
  cmd->add_option("--out", o->out, "Directory for the reproducers of failed cases")
      ->capture_default_str();
  cmd->add_option("--report", o->report, "Also write the report as JSON to this file");
  cmd->add_option("--case", o->one_case, "Regenerate and cross-check case I of --seed alone")
      ->check(int_within(0, std::numeric_limits<std::int64_t>::max()));
  cmd->add_option("--replay", o->replay,
                  "Cross-check gur eval estimate, slice or partition queries (reproducers) "
                  "instead of a campaign");
  cmd->add_option("--merge", o->merge,
                  "Merge the JSON reports of the shards of one campaign into one report");
  cmd->add_option("--bits", o->bits, "Precision of the exact reference's first attempt")
      ->check(count_within(kMinBits, kMaxBits))
      ->capture_default_str();
  cmd->add_option("--max-bits", o->max_bits,
                  "Highest precision tried before a comparison is called unresolved")
      ->check(count_within(kMinBits, kMaxBits))
      ->capture_default_str();
  CLI::Option* exact_only =
      cmd->add_flag("--exact-only", o->exact_only,
                    "Decide every comparison on the exact path, without the filter tier "
                    "(docs/certification.md section 10)");
  cmd->add_flag("--interval-twin", o->interval_twin,
                "Try each case on the reference's interval twin before the 64-bit filter: about "
                "a third faster, the same verdicts, but the worst ratios of the cases it decides "
                "are upper bounds, often near 1 (docs/certification.md section 10.1)")
      ->excludes(exact_only);
  cmd->add_flag("--quiet", o->quiet, "No progress or summary line on standard error");
  cmd->add_option("--progress-interval", o->progress_interval,
                  "Seconds between progress lines on standard error when it is not a terminal "
                  "(a log file, a batch job; 0: none); a terminal gets one line redrawn")
      ->check(number_within(0.0, 1e6))
      ->capture_default_str();
  add_json_flag(*cmd, o->json);
  // An option the chosen mode would ignore is a usage error, not dropped in
  // silence: --merge, --replay and --case run no campaign.
  const auto excludes = [cmd](const char* mode, std::initializer_list<const char*> others) {
    CLI::Option* m = cmd->get_option(mode);
    for (const char* other : others) m->excludes(cmd->get_option(other));
  };
  excludes("--merge",
           {"--cases", "--slices", "--partitions", "--shard", "--progress-interval", "--case",
            "--replay", "--seed", "--out", "--bits", "--max-bits", "--jobs", "--interval-twin"});
  excludes("--replay", {"--cases", "--slices", "--partitions", "--shard", "--progress-interval",
                        "--case", "--seed", "--out", "--report", "--json", "--jobs"});
  excludes("--case", {"--cases", "--slices", "--partitions", "--shard", "--progress-interval",
                      "--report", "--json", "--jobs", "--interval-twin"});
  return {cmd, [o] { return run_certify(*o); }};
}

}  // namespace gur::cli

#endif  // GUR_HAVE_EXACT
