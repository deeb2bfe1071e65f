// Certification campaigns and their reports (campaign.hpp).
#include "gur/compare/campaign.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <ctime>

#include "format.hpp"

namespace gur::compare {

using detail::strf;

void GeneratorTally::merge(const GeneratorTally& o) {
  cases += o.cases;
  uncertain_cases += o.uncertain_cases;
  failed_cases += o.failed_cases;
  unresolved_cases += o.unresolved_cases;
  checks += o.checks;
  uncertain_checks += o.uncertain_checks;
  steps_compared += o.steps_compared;
  steps_skipped += o.steps_skipped;
  retried_cases += o.retried_cases;
}

double GeneratorTally::uncertain_rate() const noexcept {
  return cases == 0 ? 0.0 : static_cast<double>(uncertain_cases) / static_cast<double>(cases);
}

void Report::add(const Case& c, const CaseResult& r) {
  ++cases_run;
  std::uint64_t checks = 0, uncertain = 0;
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    Tally t = r.tally[q];
    t.worst_case = t.worst_ratio > 0.0 ? c.index : 0;
    quantities[q].merge(t);
    checks += r.tally[q].checks;
    uncertain += r.tally[q].uncertain;
  }
  const auto gen = generator_from_name(c.generator);
  if (gen) {
    GeneratorTally& g = generators[static_cast<std::size_t>(*gen)];
    ++g.cases;
    g.checks += checks;
    g.uncertain_checks += uncertain;
    g.uncertain_cases += r.uncertain() ? 1 : 0;
    g.failed_cases += r.failed() ? 1 : 0;
    g.unresolved_cases += !r.failed() && r.unresolved() ? 1 : 0;
    g.steps_compared += r.steps_compared;
    g.steps_skipped += r.steps_skipped;
    g.retried_cases += r.bits > CrossCheckOptions{}.bits ? 1 : 0;
  }
  if (r.failed()) {
    ++failed_cases;
    if (failed.size() < kMaxReportedFailures) failed.push_back({c.index, c.generator, r.failures});
  } else if (r.unresolved()) {
    ++unresolved_cases;
    if (unresolved.size() < kMaxReportedFailures) {
      unresolved.push_back({c.index, c.generator, r.failures});
    }
  }
}

bool Report::failed_any() const noexcept {
  for (const Tally& t : quantities) {
    if (t.violations > 0 || t.soundness_failures > 0) return true;
  }
  return failed_cases > 0;
}

Tally Report::total() const noexcept {
  Tally t;
  for (const Tally& q : quantities) t.merge(q);
  return t;
}

bool Report::complete() const noexcept { return shards.size() == shard_count; }

std::optional<std::string> Report::merge(const Report& o) {
  if (o.seed != seed || o.cases != cases || o.shard_count != shard_count) {
    return strf(
        "the reports are of different campaigns (seed %llu, %llu cases, %u shards against seed "
        "%llu, %llu cases, %u shards)",
        static_cast<unsigned long long>(seed), static_cast<unsigned long long>(cases), shard_count,
        static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.cases),
        o.shard_count);
  }
  for (const std::uint32_t k : o.shards) {
    if (std::find(shards.begin(), shards.end(), k) != shards.end()) {
      return strf("shard %u/%u is in both reports", k, shard_count);
    }
  }
  shards.insert(shards.end(), o.shards.begin(), o.shards.end());
  std::sort(shards.begin(), shards.end());
  cases_run += o.cases_run;
  for (std::size_t q = 0; q < kQuantityCount; ++q) quantities[q].merge(o.quantities[q]);
  for (std::size_t g = 0; g < kGeneratorCount; ++g) generators[g].merge(o.generators[g]);
  auto join = [](std::vector<FailedCase>& into, const std::vector<FailedCase>& from) {
    into.insert(into.end(), from.begin(), from.end());
    std::sort(into.begin(), into.end(),
              [](const FailedCase& a, const FailedCase& b) { return a.index < b.index; });
    if (into.size() > kMaxReportedFailures) into.resize(kMaxReportedFailures);
  };
  join(failed, o.failed);
  join(unresolved, o.unresolved);
  failed_cases += o.failed_cases;
  unresolved_cases += o.unresolved_cases;
  wall_seconds += o.wall_seconds;
  cpu_seconds += o.cpu_seconds;
  max_wall_seconds = std::max(max_wall_seconds, o.max_wall_seconds);
  return std::nullopt;
}

double process_cpu_seconds() noexcept {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Report run_campaign(const CampaignOptions& opt, const CaseObserver& observer) {
  Report r;
  r.seed = opt.seed;
  r.cases = opt.cases;
  r.shard_count = std::max<std::uint32_t>(1, opt.shard_count);
  r.shards = {opt.shard};
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_seconds();
  for (std::uint64_t i = opt.shard; i < opt.cases; i += r.shard_count) {
    const Case c = generate(opt.seed, i);
    const CaseResult res = cross_check(c, opt.check);
    r.add(c, res);
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.cpu_seconds = process_cpu_seconds() - c0;
    if (observer) observer(c, res, r);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_seconds = process_cpu_seconds() - c0;
  r.max_wall_seconds = r.wall_seconds;
  return r;
}

namespace {

std::string ratio_text(const Tally& t) {
  if (t.certified + t.violations == 0) return "-";
  return strf("%.3g", t.worst_ratio);
}

}  // namespace

std::string format_report(const Report& r) {
  std::string s;
  s += strf("gur certify: seed %llu, %llu cases", static_cast<unsigned long long>(r.seed),
            static_cast<unsigned long long>(r.cases));
  if (r.shard_count > 1) {
    std::string list;
    for (const std::uint32_t k : r.shards) list += strf("%s%u", list.empty() ? "" : ",", k);
    s += strf(", shards %s of %u", list.c_str(), r.shard_count);
  }
  s += strf(", %llu run\n\n", static_cast<unsigned long long>(r.cases_run));
  s += strf("%-20s %12s %12s %10s %10s %10s %12s %10s %10s\n", "quantity", "checks", "certified",
            "uncertain", "violations", "unresolved", "worst ratio", "(case)", "unsound");
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    const Tally& t = r.quantities[q];
    const auto ull = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
    const std::string wc = t.worst_ratio > 0 ? strf("%llu", ull(t.worst_case)) : "-";
    s += strf("%-20s %12llu %12llu %10llu %10llu %10llu %12s %10s %10llu\n",
              std::string(quantity_name(static_cast<Quantity>(q))).c_str(), ull(t.checks),
              ull(t.certified), ull(t.uncertain), ull(t.violations), ull(t.unresolved),
              ratio_text(t).c_str(), wc.c_str(), ull(t.soundness_failures));
  }
  const Tally all = r.total();
  s += strf("%-20s %12llu %12llu %10llu %10llu %10llu %12s %10s %10llu\n", "total",
            static_cast<unsigned long long>(all.checks),
            static_cast<unsigned long long>(all.certified),
            static_cast<unsigned long long>(all.uncertain),
            static_cast<unsigned long long>(all.violations),
            static_cast<unsigned long long>(all.unresolved), ratio_text(all).c_str(), "",
            static_cast<unsigned long long>(all.soundness_failures));
  s += strf("\n%-16s %10s %12s %10s %10s %10s %12s %10s %10s\n", "generator", "cases", "uncertain",
            "rate", "failed", "unresolved", "checks", "skipped", "retried");
  for (std::size_t g = 0; g < kGeneratorCount; ++g) {
    const GeneratorTally& t = r.generators[g];
    s += strf("%-16s %10llu %12llu %9.4f%% %10llu %10llu %12llu %10llu %10llu\n",
              std::string(generator_name(static_cast<Generator>(g))).c_str(),
              static_cast<unsigned long long>(t.cases),
              static_cast<unsigned long long>(t.uncertain_cases), 100.0 * t.uncertain_rate(),
              static_cast<unsigned long long>(t.failed_cases),
              static_cast<unsigned long long>(t.unresolved_cases),
              static_cast<unsigned long long>(t.checks),
              static_cast<unsigned long long>(t.steps_skipped),
              static_cast<unsigned long long>(t.retried_cases));
  }
  auto list = [&](const char* what, std::uint64_t total, const std::vector<FailedCase>& cases) {
    if (cases.empty()) return;
    s += strf("\n%s: %llu (first %zu below; rerun one: gur certify --seed %llu --case I)\n", what,
              static_cast<unsigned long long>(total), cases.size(),
              static_cast<unsigned long long>(r.seed));
    for (const FailedCase& f : cases) {
      for (const Failure& x : f.failures) {
        s += strf("  case %llu (%s) %s", static_cast<unsigned long long>(f.index),
                  f.generator.c_str(), std::string(quantity_name(x.quantity)).c_str());
        if (x.step >= 0) s += strf(" step %d", x.step);
        s += ": " + x.detail + "\n";
      }
    }
  };
  list("failed cases", r.failed_cases, r.failed);
  list("cases with unresolved comparisons (not failures)", r.unresolved_cases, r.unresolved);
  const double rate = r.cpu_seconds > 0 ? static_cast<double>(r.cases_run) / r.cpu_seconds : 0.0;
  s += strf("\ntime: %.1f s wall, %.1f s CPU: %.1f cases per CPU-second\n", r.max_wall_seconds,
            r.cpu_seconds, rate);
  s += r.failed_any() ? "result: FAILED (violations or soundness failures)\n"
                      : "result: no violation, no soundness failure\n";
  return s;
}

}  // namespace gur::compare
