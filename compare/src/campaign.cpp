// Certification campaigns and their reports (campaign.hpp).
#include "gur/compare/campaign.hpp"

#include <mpfr.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include "gur/io/format.hpp"

namespace gur::compare {

using io::strf;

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
  return failed_cases > 0 || slices.failed_any();
}

void SliceFamilyTally::merge(const SliceFamilyTally& o) noexcept {
  cases += o.cases;
  uncertain_cases += o.uncertain_cases;
  failed_cases += o.failed_cases;
  checks += o.checks;
  uncertain_checks += o.uncertain_checks;
}

namespace {

bool slice_case_before(const FailedSliceCase& a, const FailedSliceCase& b) {
  return a.kind != b.kind ? a.kind < b.kind : a.index < b.index;
}

}  // namespace

void SliceCampaignPart::add(const SliceCampaignCase& c, const SliceReport& r) {
  (c.kind == SliceCaseKind::slice ? slice_cases_run : partition_cases_run) += 1;
  for (std::size_t q = 0; q < kSliceQuantityCount; ++q) quantities[q].merge(r.counts[q]);
  const SliceCount t = r.total();
  SliceFamilyTally& f = families[static_cast<std::size_t>(c.family)];
  ++f.cases;
  f.checks += t.checks;
  f.uncertain_checks += t.uncertain;
  f.uncertain_cases += t.uncertain > 0 ? 1 : 0;
  if (!r.ok()) {
    ++f.failed_cases;
    ++failed_cases;
    FailedSliceCase fc{c.kind, c.index, c.family,
                       c.kind == SliceCaseKind::slice ? c.t.str() : std::string(), r.violations};
    if (r.violation_count > r.violations.size()) {
      fc.findings.push_back(strf(
          "(%llu more)", static_cast<unsigned long long>(r.violation_count - r.violations.size())));
    }
    failed.insert(std::upper_bound(failed.begin(), failed.end(), fc, slice_case_before),
                  std::move(fc));
    if (failed.size() > kMaxReportedFailures) failed.resize(kMaxReportedFailures);
  }
}

SliceCount SliceCampaignPart::total() const noexcept {
  SliceCount t;
  for (const SliceCount& c : quantities) t.merge(c);
  return t;
}

bool SliceCampaignPart::failed_any() const noexcept {
  return failed_cases > 0 || total().violations > 0;
}

Tally Report::total() const noexcept {
  Tally t;
  for (const Tally& q : quantities) t.merge(q);
  return t;
}

bool Report::complete() const noexcept { return shards.size() == shard_count; }

namespace {

constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 63;
constexpr std::uint32_t kMaxShards = std::uint32_t{1} << 20;

// Indices below n that are k (mod m).
std::uint64_t in_shard(std::uint64_t n, std::uint32_t k, std::uint32_t m) {
  return n > k ? (n - k - 1) / m + 1 : 0;
}

// The first of the named counts that is not below 2^63.
std::optional<std::string> too_large(
    const std::string& where, std::initializer_list<std::pair<const char*, std::uint64_t>> xs) {
  for (const auto& [name, v] : xs) {
    if (v >= kMaxCount) {
      return where + name + strf(" = %llu is not below 2^63", static_cast<unsigned long long>(v));
    }
  }
  return std::nullopt;
}

std::optional<std::string> tally_inconsistency(const std::string& where, const Tally& t,
                                               std::uint64_t cases) {
  if (auto e = too_large(where, {{"checks", t.checks},
                                 {"certified", t.certified},
                                 {"uncertain", t.uncertain},
                                 {"violations", t.violations},
                                 {"unresolved", t.unresolved},
                                 {"soundness_failures", t.soundness_failures}})) {
    return e;
  }
  // Each term is below 2^63, so no partial sum that stays at most the
  // checks (below 2^63) wraps when the next term is added.
  std::uint64_t sum = t.certified + t.uncertain;
  if (sum <= t.checks) sum += t.violations;
  if (sum <= t.checks) sum += t.unresolved;
  if (sum != t.checks) {
    return where + "certified + uncertain + violations + unresolved differs from checks";
  }
  if (t.soundness_failures > t.checks) return where + "soundness_failures exceed checks";
  if (!std::isfinite(t.worst_ratio) || t.worst_ratio < 0.0) {
    return where + "worst_ratio is not a finite number >= 0";
  }
  if (t.worst_ratio > 0.0 && t.worst_case >= cases) {
    return where + "worst_case is not a case of the campaign";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> Report::inconsistency() const {
  if (shard_count < 1 || shard_count > kMaxShards) {
    return strf("shard_count %u is not in [1, 2^20]", shard_count);
  }
  if (shards.empty()) return std::string("shards: no shard");
  std::vector<std::uint32_t> ks = shards;
  std::sort(ks.begin(), ks.end());
  if (std::adjacent_find(ks.begin(), ks.end()) != ks.end()) {
    return std::string("shards: a shard is listed twice");
  }
  if (ks.back() >= shard_count) return std::string("shards: a shard is not below shard_count");
  std::uint64_t expect = 0, expect_slices = 0, expect_partitions = 0;
  for (const std::uint32_t k : ks) {
    expect += in_shard(cases, k, shard_count);
    expect_slices += in_shard(slices.slice_cases, k, shard_count);
    expect_partitions += in_shard(slices.partition_cases, k, shard_count);
  }
  if (cases_run != expect) {
    return strf("cases_run is %llu, but shards %s of %u of a %llu-case campaign hold %llu cases",
                static_cast<unsigned long long>(cases_run), ks.size() == 1 ? "K" : "K...",
                shard_count, static_cast<unsigned long long>(cases),
                static_cast<unsigned long long>(expect));
  }
  if (slices.slice_cases_run != expect_slices || slices.partition_cases_run != expect_partitions) {
    return std::string("slices: the slice and partition cases run do not match the shards");
  }
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    const std::string where =
        "quantities." + std::string(to_string(static_cast<Quantity>(q))) + ".";
    if (auto e = tally_inconsistency(where, quantities[q], cases)) return e;
  }
  std::uint64_t generator_cases = 0;
  for (std::size_t g = 0; g < kGeneratorCount; ++g) {
    const GeneratorTally& t = generators[g];
    const std::string where =
        "generators." + std::string(to_string(static_cast<Generator>(g))) + ".";
    if (auto e = too_large(where, {{"cases", t.cases}, {"checks", t.checks}})) return e;
    if (t.uncertain_cases > t.cases || t.failed_cases > t.cases || t.unresolved_cases > t.cases ||
        t.retried_cases > t.cases) {
      return where + "a count of cases exceeds its cases";
    }
    if (t.uncertain_checks > t.checks) return where + "uncertain_checks exceed checks";
    generator_cases += t.cases;
  }
  if (generator_cases != cases_run) {
    return std::string("generators: their cases do not add up to cases_run");
  }
  const auto listed = [&](const char* key, const std::vector<FailedCase>& fs,
                          std::uint64_t count) -> std::optional<std::string> {
    if (count > cases_run || fs.size() > count || fs.size() > kMaxReportedFailures) {
      return std::string(key) + ": more cases than were run or counted";
    }
    for (const FailedCase& f : fs) {
      if (f.index >= cases ||
          !std::binary_search(ks.begin(), ks.end(),
                              static_cast<std::uint32_t>(f.index % shard_count))) {
        return std::string(key) + strf(": case %llu is not a case of these shards",
                                       static_cast<unsigned long long>(f.index));
      }
    }
    return std::nullopt;
  };
  if (auto e = listed("failed", failed, failed_cases)) return e;
  if (auto e = listed("unresolved", unresolved, unresolved_cases)) return e;
  for (const double t : {wall_seconds, cpu_seconds, max_wall_seconds, slices.wall_seconds,
                         slices.cpu_seconds, slices.max_wall_seconds}) {
    if (!std::isfinite(t) || t < 0.0) return std::string("timing: not a finite number >= 0");
  }
  for (std::size_t q = 0; q < kSliceQuantityCount; ++q) {
    const SliceCount& c = slices.quantities[q];
    if (auto e = too_large("slices.quantities.", {{"checks", c.checks}})) return e;
    if (c.certified > c.checks || c.uncertain > c.checks || c.violations > c.checks) {
      return std::string("slices.quantities: a count exceeds its checks");
    }
  }
  if (slices.failed_cases > slices.slice_cases_run + slices.partition_cases_run ||
      slices.failed.size() > slices.failed_cases) {
    return std::string("slices.failed: more cases than were run or counted");
  }
  return std::nullopt;
}

std::optional<std::string> Report::merge(const Report& o) {
  if (o.slices.slice_cases != slices.slice_cases ||
      o.slices.partition_cases != slices.partition_cases) {
    return strf(
        "the reports are of different campaigns (%llu slice and %llu partition cases against %llu "
        "and %llu)",
        static_cast<unsigned long long>(slices.slice_cases),
        static_cast<unsigned long long>(slices.partition_cases),
        static_cast<unsigned long long>(o.slices.slice_cases),
        static_cast<unsigned long long>(o.slices.partition_cases));
  }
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
  if (auto e = inconsistency()) return "the first report: " + *e;
  if (auto e = o.inconsistency()) return *e;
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
  SliceCampaignPart& sp = slices;
  const SliceCampaignPart& so = o.slices;
  sp.slice_cases_run += so.slice_cases_run;
  sp.partition_cases_run += so.partition_cases_run;
  for (std::size_t q = 0; q < kSliceQuantityCount; ++q) sp.quantities[q].merge(so.quantities[q]);
  for (std::size_t f = 0; f < kSliceFamilyCount; ++f) sp.families[f].merge(so.families[f]);
  sp.failed.insert(sp.failed.end(), so.failed.begin(), so.failed.end());
  std::sort(sp.failed.begin(), sp.failed.end(), slice_case_before);
  if (sp.failed.size() > kMaxReportedFailures) sp.failed.resize(kMaxReportedFailures);
  sp.failed_cases += so.failed_cases;
  sp.wall_seconds += so.wall_seconds;
  sp.cpu_seconds += so.cpu_seconds;
  sp.max_wall_seconds = std::max(sp.max_wall_seconds, so.max_wall_seconds);
  return std::nullopt;
}

double process_cpu_seconds() noexcept {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

namespace {

// CPU seconds of this process and of its waited-for children (the
// Minkowski checks run CGAL in forked children).
double cpu_with_children() noexcept {
  rusage u{};
  if (getrusage(RUSAGE_CHILDREN, &u) != 0) return process_cpu_seconds();
  return process_cpu_seconds() + static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

unsigned campaign_threads(const CampaignOptions& opt) noexcept {
  // Without thread-local state MPFR's flags and caches would be shared.
  if (mpfr_buildopt_tls_p() == 0) return 1;
  const std::uint64_t n =
      in_shard(opt.cases, opt.shard, std::max<std::uint32_t>(1, opt.shard_count));
  return static_cast<unsigned>(
      std::min<std::uint64_t>(std::max(1u, opt.jobs), std::max<std::uint64_t>(n, 1)));
}

namespace {

// The shard's on-line cases over campaign_threads(opt) threads, added to r in index
// order. Every thread (the caller's too) claims the next position p of the
// shard (case shard + p·M), generates and cross-checks it, and leaves the
// result in slot p mod W of a window of W slots. Whoever fills the slot at
// the commit position adds it and every finished case after it to r, in
// order, with `timing` and the observer: r and the observer's calls are
// those of one thread. A thread W positions ahead of the commit waits, so
// that memory stays W results however slow one case is. Everything the
// threads share is behind `m`; a case is a function of (seed, index)
// (generate) and cross_check keeps no state between calls (its MPFR
// flags, exponent range and constant caches are thread-local: Debian's
// MPFR is built with TLS; CGAL's CORE pools too, CGAL_HAS_THREADS).
template <class Timing>
void run_online_cases(const CampaignOptions& opt, Report& r, const CaseObserver& observer,
                      const Timing& timing) {
  const std::uint64_t n = in_shard(opt.cases, opt.shard, r.shard_count);
  const std::uint64_t jobs = campaign_threads(opt);
  const std::uint64_t window = 64 * jobs;
  struct Done {
    Case c;
    CaseResult res;
  };
  std::vector<std::optional<Done>> slots(
      static_cast<std::size_t>(std::min(window, std::max<std::uint64_t>(n, 1))));
  std::mutex m;
  std::condition_variable room;
  std::uint64_t next = 0, committed = 0;
  std::exception_ptr error;
  const auto worker = [&] {
    std::unique_lock<std::mutex> lock(m);
    for (;;) {
      room.wait(lock, [&] { return error || next >= n || next < committed + slots.size(); });
      if (error || next >= n) return;
      const std::uint64_t p = next++;
      lock.unlock();
      try {
        const std::uint64_t index = opt.shard + p * r.shard_count;
        Case c = generate(opt.seed, index);
        CaseResult res = cross_check(c, opt.check);
        lock.lock();
        slots[p % slots.size()].emplace(Done{std::move(c), std::move(res)});
        bool moved = false;
        while (!error && committed < n && slots[committed % slots.size()]) {
          std::optional<Done>& d = slots[committed % slots.size()];
          r.add(d->c, d->res);
          timing();
          if (observer) observer(d->c, d->res, r);
          d.reset();
          ++committed;
          moved = true;
        }
        if (moved) room.notify_all();
      } catch (...) {
        if (!lock.owns_lock()) lock.lock();
        if (!error) error = std::current_exception();
        room.notify_all();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(jobs - 1));
  for (std::uint64_t j = 1; j < jobs; ++j) {
    // Fewer threads than asked for (none could be started) give the same
    // report, later.
    // MPFR keeps caches per thread (mpfr_atan's, the constants'): a thread
    // frees its own before it ends, or they leak with it.
    try {
      pool.emplace_back([&worker] {
        worker();
        mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
      });
    } catch (const std::system_error&) {
      break;
    }
  }
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

Report run_campaign(const CampaignOptions& opt, const CaseObserver& observer,
                    const SliceCaseObserver& slice_observer) {
  Report r;
  r.seed = opt.seed;
  r.cases = opt.cases;
  r.shard_count = std::max<std::uint32_t>(1, opt.shard_count);
  r.shards = {opt.shard};
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_seconds();
  run_online_cases(opt, r, observer, [&] {
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.cpu_seconds = process_cpu_seconds() - c0;
  });
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_seconds = process_cpu_seconds() - c0;
  r.max_wall_seconds = r.wall_seconds;

  SliceCampaignPart& sp = r.slices;
  sp.slice_cases = opt.slices;
  sp.partition_cases = opt.partitions;
  const auto s0 = std::chrono::steady_clock::now();
  const double sc0 = cpu_with_children();
  for (const SliceCaseKind kind : {SliceCaseKind::slice, SliceCaseKind::partition}) {
    const std::uint64_t n = kind == SliceCaseKind::slice ? opt.slices : opt.partitions;
    for (std::uint64_t i = opt.shard; i < n; i += r.shard_count) {
      const SliceCampaignCase c = generate_slice_case(opt.seed, kind, i);
      const SliceReport res = check_slice_case(c);
      sp.add(c, res);
      sp.wall_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
      sp.cpu_seconds = cpu_with_children() - sc0;
      if (slice_observer) slice_observer(c, res, r);
    }
  }
  // A shard without slice or partition cases reports no time for them
  // (its report's content stays what it was before they existed).
  if (sp.slice_cases_run + sp.partition_cases_run > 0) {
    sp.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    sp.cpu_seconds = cpu_with_children() - sc0;
    sp.max_wall_seconds = sp.wall_seconds;
  }
  return r;
}

namespace {

std::string ratio_text(const Tally& t) {
  if (t.certified + t.violations == 0) return "-";
  return strf("%.3g", t.worst_ratio);
}

}  // namespace

namespace {

std::string format_slice_part(const Report& r) {
  const SliceCampaignPart& sp = r.slices;
  if (sp.slice_cases == 0 && sp.partition_cases == 0) return {};
  const auto ull = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  std::string s = strf(
      "\nslice and partition cross-check (float against exact): %llu slice cases, %llu partition "
      "cases, %llu and %llu run\n\n",
      ull(sp.slice_cases), ull(sp.partition_cases), ull(sp.slice_cases_run),
      ull(sp.partition_cases_run));
  s += strf("%-20s %12s %12s %10s %10s\n", "quantity", "checks", "certified", "uncertain",
            "violations");
  const auto row = [&](const std::string& name, const SliceCount& c) {
    s += strf("%-20s %12llu %12llu %10llu %10llu\n", name.c_str(), ull(c.checks), ull(c.certified),
              ull(c.uncertain), ull(c.violations));
  };
  for (std::size_t q = 0; q < kSliceQuantityCount; ++q) {
    row(std::string(to_string(static_cast<SliceQuantity>(q))), sp.quantities[q]);
  }
  row("total", sp.total());
  s += strf("\n%-16s %10s %12s %10s %12s %12s\n", "family", "cases", "uncertain", "failed",
            "checks", "uncertain");
  for (std::size_t f = 0; f < kSliceFamilyCount; ++f) {
    const SliceFamilyTally& t = sp.families[f];
    s += strf("%-16s %10llu %12llu %10llu %12llu %12llu\n",
              std::string(to_string(static_cast<SliceFamily>(f))).c_str(), ull(t.cases),
              ull(t.uncertain_cases), ull(t.failed_cases), ull(t.checks), ull(t.uncertain_checks));
  }
  if (!sp.failed.empty()) {
    s += strf(
        "\nfailed slice and partition cases: %llu (first %zu below; each written as a gur "
        "eval query)\n",
        ull(sp.failed_cases), sp.failed.size());
    for (const FailedSliceCase& f : sp.failed) {
      s += strf("  %s case %llu (%s%s%s)\n", std::string(to_string(f.kind)).c_str(), ull(f.index),
                std::string(to_string(f.family)).c_str(), f.t.empty() ? "" : ", t = ", f.t.c_str());
      for (const std::string& x : f.findings) s += "    " + x + "\n";
    }
  }
  const std::uint64_t run = sp.slice_cases_run + sp.partition_cases_run;
  s += strf("\nslice time: %.1f s wall, %.1f s CPU: %.1f ms CPU per case\n", sp.max_wall_seconds,
            sp.cpu_seconds, run > 0 ? 1e3 * sp.cpu_seconds / static_cast<double>(run) : 0.0);
  return s;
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
  s += strf("%-20s %12s %12s %10s %10s %10s %12s %10s %10s %12s %14s\n", "quantity", "checks",
            "certified", "uncertain", "violations", "unresolved", "worst ratio", "(case)",
            "unsound", "filter tier", "interval tier");
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    const Tally& t = r.quantities[q];
    const auto ull = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
    const std::string wc = t.worst_ratio > 0 ? strf("%llu", ull(t.worst_case)) : "-";
    s += strf("%-20s %12llu %12llu %10llu %10llu %10llu %12s %10s %10llu %12llu %14llu\n",
              std::string(to_string(static_cast<Quantity>(q))).c_str(), ull(t.checks),
              ull(t.certified), ull(t.uncertain), ull(t.violations), ull(t.unresolved),
              ratio_text(t).c_str(), wc.c_str(), ull(t.soundness_failures), ull(t.filtered),
              ull(t.interval));
  }
  const Tally all = r.total();
  s += strf(
      "%-20s %12llu %12llu %10llu %10llu %10llu %12s %10s %10llu %12llu %14llu\n", "total",
      static_cast<unsigned long long>(all.checks), static_cast<unsigned long long>(all.certified),
      static_cast<unsigned long long>(all.uncertain),
      static_cast<unsigned long long>(all.violations),
      static_cast<unsigned long long>(all.unresolved), ratio_text(all).c_str(), "",
      static_cast<unsigned long long>(all.soundness_failures),
      static_cast<unsigned long long>(all.filtered), static_cast<unsigned long long>(all.interval));
  s += strf("\n%-16s %10s %12s %10s %10s %10s %12s %10s %10s\n", "generator", "cases", "uncertain",
            "rate", "failed", "unresolved", "checks", "skipped", "retried");
  for (std::size_t g = 0; g < kGeneratorCount; ++g) {
    const GeneratorTally& t = r.generators[g];
    s += strf("%-16s %10llu %12llu %9.4f%% %10llu %10llu %12llu %10llu %10llu\n",
              std::string(to_string(static_cast<Generator>(g))).c_str(),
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
                  f.generator.c_str(), std::string(to_string(x.quantity)).c_str());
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
  s += format_slice_part(r);
  s += r.failed_any() ? "result: FAILED (violations or soundness failures)\n"
                      : "result: no violation, no soundness failure\n";
  return s;
}

}  // namespace gur::compare
