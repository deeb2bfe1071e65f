// A fixed, repeatable workload of the on-line hot path (and of the float
// C-slice of the default task) for instruction counting under
// valgrind --tool=callgrind (benchmarks/callgrind.py).
//
//   callgrind_driver <operation>      runs one operation's workload
//   callgrind_driver --list           the operations
//   callgrind_driver --info           the compiler, flags and build type
//
// Each operation does all its set-up (task, estimators, realized
// observations: online_inputs.hpp, the same data as bench_online) outside a
// non-inlined function gur_cg_<operation>, which performs exactly `calls`
// calls of the operation and nothing else but its loop. callgrind.py runs
//   valgrind --tool=callgrind --toggle-collect=gur_cg_<operation> ...
// so that only the instructions executed inside that function are counted,
// and divides by `calls`, which the driver prints on stdout as
//   operation=<name> calls=<n> check=<value>
// (`check` folds every result, so nothing can be optimized away and two runs
// can be compared). The count per call includes the loop's own few
// instructions (increment, compare, load of the next input).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <vector>

#include "gur/fast/cspace.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/identify.hpp"
#include "gur/fast/slice.hpp"
#include "online_inputs.hpp"

using namespace gur::fast;
using namespace gur::bench;

namespace {

// Observations per batch and batches per run for the observe() workloads:
// the estimator is reset between batches (outside the counted function), so
// R_β is in the same state at the same call of every run.
constexpr std::size_t kBatch = 64;
constexpr std::size_t kBatches = 16;

std::uint64_t fold(EstimatorStatus s) { return static_cast<std::uint64_t>(s) + 1; }

}  // namespace

// The counted functions: extern "C" and never inlined, so that callgrind's
// --toggle-collect finds them by their plain names.
extern "C" {

__attribute__((noipa)) std::uint64_t gur_cg_observe(ContactEstimator& e, const Config* obs,
                                                    std::size_t n) {
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < n; ++i) acc += fold(e.observe(obs[i]));
  return acc;
}

__attribute__((noipa)) std::uint64_t gur_cg_observe_many(ContactEstimator* est,
                                                         const InsertionStep* seq, std::size_t n) {
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < n; ++i) acc += fold(est[seq[i].estimator].observe(seq[i].c));
  return acc;
}

__attribute__((noipa)) double gur_cg_cedge_vt(const CEdgeEstimator& ce, const CArcEstimator& arc,
                                              const Config* cs, std::size_t n) {
  double acc = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const CEdge e = ce.at(cs[i].phi);
    const Tangent v = arc.tangent(cs[i]);
    acc += e.point.x + v.x + static_cast<double>(e.status) + static_cast<double>(v.status);
  }
  return acc;
}

__attribute__((noipa)) double gur_cg_cedge(const CEdgeEstimator& ce, const Config* cs,
                                           std::size_t n) {
  double acc = 0.0;
  for (std::size_t i = 0; i < n; ++i) acc += ce.at(cs[i].phi).point.x;
  return acc;
}

__attribute__((noipa)) std::uint64_t gur_cg_identify(const ContactIdentifier& id, const Config* cs,
                                                     std::size_t n, ContactVerdict* out,
                                                     std::size_t m) {
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const IdentifySummary s = id.identify(cs[i], std::span<ContactVerdict>(out, m));
    acc += s.compatible + 3 * s.uncertain;
  }
  return acc;
}

// One compute_slice per call, its result destroyed inside the loop (as in
// bench_slice's timed loop).
__attribute__((noipa)) std::uint64_t gur_cg_slice(const Task& task, const double* phis,
                                                  std::size_t n, bool decompose_free) {
  std::uint64_t acc = 0;
  const SliceOptions options{.decompose_free = decompose_free};
  for (std::size_t i = 0; i < n; ++i) {
    const Slice s = compute_slice(task, phis[i], options);
    acc += s.pieces.size() + 7 * s.cells.size() + 31 * s.uncertain_decisions;
  }
  return acc;
}

}  // extern "C"

namespace {

struct Run {
  std::uint64_t calls = 0;
  double check = 0.0;
};

Run observe_default(const Contact& c, const std::vector<Config>& obs) {
  ContactEstimator e = estimator(inputs().task, c);
  Run r;
  for (std::size_t b = 0; b < kBatches; ++b) {
    e.reset();
    r.check += static_cast<double>(gur_cg_observe(e, obs.data() + b * kBatch, kBatch));
    r.calls += kBatch;
  }
  return r;
}

// The same under a sensing tolerance (SPEC §6) of a typical size at the
// default task's scale (mm, rad): δ = (2 µm, 5 µrad).
Run observe_sensed(const Contact& c, const std::vector<Config>& obs) {
  EstimatorCreated made =
      ContactEstimator::create(inputs().task, c, EstimatorOptions{SensingTolerance{2e-3, 5e-6}});
  ContactEstimator e = *made.estimator;
  Run r;
  for (std::size_t b = 0; b < kBatches; ++b) {
    e.reset();
    r.check += static_cast<double>(gur_cg_observe(e, obs.data() + b * kBatch, kBatch));
    r.calls += kBatch;
  }
  return r;
}

Run observe_random() {
  const RandomInputs in;
  std::vector<ContactEstimator> est;
  for (std::size_t k = 0; k < in.tasks.size(); ++k) {
    est.push_back(estimator(in.tasks[k], in.contacts[k]));
  }
  // Interleaved: observation j of every task, then j + 1 (as bench_online).
  Run r;
  for (std::size_t j = 0; j < 16; ++j) {
    for (std::size_t k = 0; k < est.size(); ++k) {
      r.check += static_cast<double>(gur_cg_observe(est[k], &in.obs[k][j], 1));
      r.calls += 1;
    }
  }
  return r;
}

Run insertion() {
  std::vector<ContactEstimator> est;
  for (const Contact& c : insertion_contacts()) est.push_back(estimator(inputs().task, c));
  const std::vector<InsertionStep> seq = insertion_sequence();
  Run r;
  for (int round = 0; round < 8; ++round) {
    for (ContactEstimator& e : est) e.reset();
    r.check += static_cast<double>(gur_cg_observe_many(est.data(), seq.data(), seq.size()));
    r.calls += seq.size();
  }
  return r;
}

Run cedge_vt(bool with_tangent) {
  ArcInputs in;
  CArcEstimator arc(in.face, in.first, in.second, in.n_i, in.n_g,
                    characteristic_length(inputs().task.moving));
  arc.update();
  const CEdgeEstimator ce(in.face, in.second);
  Run r;
  for (int round = 0; round < 4; ++round) {
    r.check += with_tangent ? gur_cg_cedge_vt(ce, arc, in.current.data(), in.current.size())
                            : gur_cg_cedge(ce, in.current.data(), in.current.size());
    r.calls += in.current.size();
  }
  return r;
}

Run identify() {
  const ContactIdentifier id = *ContactIdentifier::create(inputs().task).identifier;
  std::vector<ContactVerdict> out(id.size());
  std::vector<Config> cs(inputs().wall.begin(), inputs().wall.begin() + 64);
  cs.insert(cs.end(), inputs().side.begin(), inputs().side.begin() + 64);
  Run r;
  r.check = static_cast<double>(gur_cg_identify(id, cs.data(), cs.size(), out.data(), out.size()));
  r.calls = cs.size();
  return r;
}

// The float C-slice of the default task at φ (libm's cos and sin, as
// bench_slice's BM_FloatSlice_Peg_Phi005_Libm): 16 calls.
Run slice(double phi, bool decompose_free) {
  const std::vector<double> phis(16, phi);
  Run r;
  r.check =
      static_cast<double>(gur_cg_slice(inputs().task, phis.data(), phis.size(), decompose_free));
  r.calls = phis.size();
  return r;
}

struct Operation {
  const char* name;
  const char* counted;  // the function callgrind collects in
  const char* what;
  Run (*run)();
};

const Operation kOperations[] = {
    {"observe_typeB", "gur_cg_observe", "observe(), type-B (A.v0 on the left wall), per call",
     [] { return observe_default(kLeftWall, inputs().wall); }},
    {"observe_typeA", "gur_cg_observe", "observe(), type-A (A's right side on w3), per call",
     [] { return observe_default(kRightSide, inputs().side); }},
    {"observe_typeB_sensing", "gur_cg_observe",
     "observe(), type-B, delta = (2 um, 5 urad), per call",
     [] { return observe_sensed(kLeftWall, inputs().wall); }},
    {"observe_typeA_sensing", "gur_cg_observe",
     "observe(), type-A, delta = (2 um, 5 urad), per call",
     [] { return observe_sensed(kRightSide, inputs().side); }},
    {"observe_random", "gur_cg_observe", "observe() on 64 random tasks, per call",
     [] { return observe_random(); }},
    {"insertion", "gur_cg_observe_many", "the insertion sequence, per observation",
     [] { return insertion(); }},
    {"cedge_vt", "gur_cg_cedge_vt", "modified C-edge + v_t, per call",
     [] { return cedge_vt(true); }},
    {"cedge", "gur_cg_cedge", "modified C-edge alone, per call", [] { return cedge_vt(false); }},
    {"identify", "gur_cg_identify", "identification over the 64 contacts, per call",
     [] { return identify(); }},
    {"slice_peg005", "gur_cg_slice", "float C-slice of the default task at phi = 0.05, per call",
     [] { return slice(0.05, true); }},
    {"slice_boundary", "gur_cg_slice",
     "float C-slice at phi = 0.05 without the decomposition of C_free, per call",
     [] { return slice(0.05, false); }},
    {"slice_peg0", "gur_cg_slice", "float C-slice of the default task at phi = 0 (ties), per call",
     [] { return slice(0.0, true); }},
};

}  // namespace

#ifndef GUR_CG_FLAGS
#define GUR_CG_FLAGS "unknown"
#endif
#ifndef GUR_CG_BUILD_TYPE
#define GUR_CG_BUILD_TYPE "unknown"
#endif
#if defined(__clang__)
constexpr const char* kCompiler = "clang " __clang_version__;
#elif defined(__GNUC__)
constexpr const char* kCompiler = "gcc " __VERSION__;
#else
constexpr const char* kCompiler = "unknown";
#endif

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <operation> | --list | --info\n", argv[0]);
    return 2;
  }
  if (std::strcmp(argv[1], "--info") == 0) {
    std::printf("compiler=%s\nflags=%s\nbuild_type=%s\n", kCompiler, GUR_CG_FLAGS,
                GUR_CG_BUILD_TYPE);
    return 0;
  }
  if (std::strcmp(argv[1], "--list") == 0) {
    for (const Operation& op : kOperations) {
      std::printf("%s %s %s\n", op.name, op.counted, op.what);
    }
    return 0;
  }
  for (const Operation& op : kOperations) {
    if (std::strcmp(argv[1], op.name) == 0) {
      const Run r = op.run();
      std::printf("operation=%s calls=%llu check=%.17g\n", op.name,
                  static_cast<unsigned long long>(r.calls), r.check);
      return 0;
    }
  }
  std::fprintf(stderr, "%s: unknown operation \"%s\" (--list lists them)\n", argv[0], argv[1]);
  return 2;
}
