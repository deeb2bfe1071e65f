// libFuzzer target for the certification oracle over `gur eval` queries:
// every float result of the on-line path is certified or uncertain against
// the exact reference, never a violation (docs/certification.md).
//
// Each input is read as a gur eval estimate query (gur::io, through
// gur::compare::case_from_query); inputs that are not valid queries, or that
// exceed the limits below (the exact reference is slow: they keep the
// executions per second useful), are skipped. A valid query becomes a case
// with C-space extras derived from it (the next two contacts of the task for
// the C-edge and the C-item, the first and last observations for the
// C-arc), and is cross-checked (gur::compare::cross_check). A violation, or
// a failure of the reference itself (an exception, a failed certificate),
// prints the query and aborts, which libFuzzer records as a crash.
// Unresolved comparisons (the reference could not decide at its highest
// precision) are printed but are not crashes.
//
// GUR_FUZZ_KNOWN="beta_max.value,..." skips violations of the listed
// quantities (known issues awaiting a fix), so that fuzzing looks for new ones.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "gur/compare/crosscheck.hpp"
#include "gur/compare/report_json.hpp"
#include "gur/fast/task.hpp"

namespace {

namespace cmp = gur::compare;
namespace fa = gur::fast;

constexpr std::size_t kMaxBytes = 1 << 16;
constexpr std::size_t kMaxVertices = 48;
constexpr std::size_t kMaxObservations = 6;

bool known(cmp::Quantity q) {
  // ",name1,name2," and the name as ",name,": no concatenation of
  // temporaries (GCC 12's -Wrestrict misfires on them).
  static const std::string list = [] {
    std::string l;
    if (const char* v = std::getenv("GUR_FUZZ_KNOWN")) {
      l.append(",");
      l.append(v);
      l.append(",");
    }
    return l;
  }();
  std::string name(",");
  name.append(cmp::to_string(q));
  name.append(",");
  return !list.empty() && list.find(name) != std::string::npos;
}

std::size_t vertices(const fa::Task& t) {
  std::size_t n = t.moving.size();
  for (const fa::Polygon& b : t.statics) n += b.size();
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxBytes) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string error;
  auto c = cmp::case_from_query(text, error);
  if (!c || vertices(c->task) > kMaxVertices || c->observations.size() > kMaxObservations) {
    return 0;
  }
  // C-space extras from the query itself.
  const std::vector<fa::Contact> all = fa::enumerate_contacts(c->task);
  std::size_t at = 0;
  while (at < all.size() && !(all[at] == c->contact)) ++at;
  if (!c->observations.empty() && all.size() >= 3) {
    cmp::CSpaceExtras x;
    x.second = all[(at + 1) % all.size()];
    x.third = all[(at + 2) % all.size()];
    x.n_i = c->observations.front();
    x.n_g = c->observations.back();
    if (x.n_g.phi != x.n_i.phi) {
      x.arc_phis = {x.n_i.phi + 0.5 * (x.n_g.phi - x.n_i.phi)};
    }
    c->cspace = x;
  }
  const cmp::CaseResult r = cmp::cross_check(*c, {128, 512});
  bool crash = false;
  for (const cmp::Failure& f : r.failures) {
    const bool violation =
        f.detail.rfind("violation", 0) == 0 || f.quantity == cmp::Quantity::reference;
    std::fprintf(stderr, "fuzz_eval: %s %s (observation %d): %s\n",
                 violation ? "VIOLATION" : "unresolved",
                 std::string(cmp::to_string(f.quantity)).c_str(), f.step, f.detail.c_str());
    crash = crash || (violation && !known(f.quantity));
  }
  if (crash) {
    std::fprintf(stderr, "fuzz_eval: the query:\n%s\n", cmp::case_to_query(*c).c_str());
    std::abort();
  }
  return 0;
}
