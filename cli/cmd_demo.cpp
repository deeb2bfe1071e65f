// gur demo: the on-line uncertainty reduction at work on the built-in
// peg-in-hole. An actual geometry is drawn inside the tolerances (seeded),
// contacts are realized with it along an insertion, the observed
// configurations are fed to the estimators, and each step shows the
// uncertainty (R_β width, vertex region width) and the actual estimation
// errors, which shrink, with a closing summary.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/io/format.hpp"
#include "gur/io/query.hpp"
#include "gur/motion/execution.hpp"
#include "options.hpp"

namespace gur::cli {

using io::strf;

namespace {

using gur::fast::Config;
using gur::fast::Contact;
using gur::fast::ContactEstimator;
using gur::fast::ContactType;
using gur::fast::Task;
using gur::fast::Vec2;

struct DemoOptions {
  std::uint64_t seed = 1;
  int steps = 8;
  std::string sensing;
  bool json = false;
};

// One contact followed during the insertion: which basic contact, and how
// its observations are realized (the orientation and where on the actual
// edge the contact point lies, t ∈ [0, 1] from V_a to V_b, per step).
struct Track {
  const char* phase;
  const char* what;
  Contact contact;
  double t_first;
  double t_last;
};

// The insertion of the peg: its bottom-right corner slides along the top
// surface towards the hole, then the peg goes down the hole with its
// bottom-left corner against the left wall and its right side against the
// hole's top-right corner.
constexpr Track kTracks[] = {
    {"approach",
     "peg corner v1 slides along the top surface e2",
     {ContactType::B, 1, 2, 0},
     0.08,
     0.9},
    {"insertion",
     "peg corner v0 slides down the left wall e5",
     {ContactType::B, 0, 5, 0},
     0.95,
     0.1},
    {"insertion",
     "peg side e1 slides past the hole corner v3",
     {ContactType::A, 3, 1, 0},
     0.02,
     0.36},
};

// A small, varying tilt of the peg (radians), the same for every track.
double tilt(int k) { return 0.004 * std::sin(0.9 * k + 0.3); }

struct StepRecord {
  int step = 0;
  std::string status;
  Config c;
  double beta_width = 0.0;           // width of R_β's hull after the step
  double beta_error = 0.0;           // |β_e − β_actual|
  bool beta_sound = true;            // β_actual ∈ R_β
  double region_width = 0.0;         // width of V_v ∩ E(0) along the edge normal
  double vertex_err_nominal = 0.0;   // |V_nominal − V_actual|
  double vertex_err_estimate = 0.0;  // |V_e − V_actual|
  bool vertex_sound = true;          // V_actual ∈ V_v ∩ E(0)
  double predict_nominal = 0.0;      // |residual| of c w.r.t. the nominal C-face
  double predict_modified = 0.0;  // |residual| of c w.r.t. the C-face modified by the steps before
};

struct TrackRecord {
  const Track* track = nullptr;
  double beta_actual = 0.0;
  double beta_max = 0.0;
  std::vector<StepRecord> steps;
};

double mean(const std::vector<StepRecord>& s, double StepRecord::*f, std::size_t from,
            std::size_t to) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = from; i < to && i < s.size(); ++i, ++n) sum += s[i].*f;
  return n ? sum / static_cast<double>(n) : 0.0;
}

TrackRecord run_track(const Task& nominal, const Task& actual, const Track& tr, int steps,
                      const gur::fast::SensingTolerance& sensing, gur::motion::ReadingNoise& noise,
                      int& step_counter) {
  TrackRecord rec;
  rec.track = &tr;
  auto created = ContactEstimator::create(nominal, tr.contact, {sensing});
  ContactEstimator& est = *created.estimator;
  rec.beta_max = est.beta_max().value.value;
  rec.beta_actual = gur::fast::actual_beta(nominal, actual, tr.contact);
  const auto nominal_geometry = est.nominal_geometry();
  const auto nominal_error = est.nominal_geometry_error();
  for (int k = 0; k < steps; ++k) {
    const double s = steps > 1 ? static_cast<double>(k) / (steps - 1) : 0.0;
    const double t = tr.t_first + s * (tr.t_last - tr.t_first);
    const auto real =
        gur::fast::realize_contact(nominal, actual, tr.contact, tilt(step_counter), t);
    StepRecord r;
    r.step = ++step_counter;
    // What the robot reads: the actual configuration within δ.
    const Config reading = noise.read(real.c);
    r.c = reading;
    // Prediction: how far the observed contact is from the C-face the
    // estimator would have commanded before this observation.
    r.predict_nominal =
        std::fabs(gur::fast::cface_residual(
                      gur::fast::cface(nominal_geometry, real.c.phi, nominal_error), real.c)
                      .value);
    r.predict_modified =
        std::fabs(gur::fast::cface_residual(est.cface_at(real.c.phi), real.c).value);
    // The nominal contact vertex placed at the observation, against the actual one.
    const Vec2 v_nominal =
        tr.contact.type == ContactType::B
            ? gur::fast::place(reading, nominal.moving.vertices[tr.contact.vertex])
            : nominal.statics[tr.contact.object].vertices[tr.contact.vertex];
    r.vertex_err_nominal = gur::fast::norm(v_nominal - real.vertex_W);

    const auto status = est.observe(reading);
    r.status = gur::fast::to_string(status);
    const auto& range = est.beta_range();
    r.beta_width = range.outer.empty() ? 0.0 : range.outer.hi() - range.outer.lo();
    r.beta_error = std::fabs(est.beta_e().value - rec.beta_actual);
    r.beta_sound = range.outer.contains(rec.beta_actual);
    if (est.has_estimate()) {
      r.region_width = est.vertex().normal_width.value;
      r.vertex_err_estimate = gur::fast::norm(est.vertex_estimate().p - real.vertex_W);
      r.vertex_sound =
          gur::fast::contains(est.region(), real.vertex_W) != gur::fast::Membership::outside;
    }
    rec.steps.push_back(r);
  }
  return rec;
}

/// The sensing tolerance of --sensing (zero if not given); nullopt, with
/// the message written, if it is refused.
std::optional<gur::fast::SensingTolerance> demo_sensing(const DemoOptions& o) {
  gur::fast::SensingTolerance sensing;
  if (!o.sensing.empty()) {
    std::vector<double> dp;
    if (!parse_number_list(o.sensing, 2, dp)) {
      std::cerr << "gur demo: --sensing expects DELTA_P,DELTA_PHI (mm and radians), got \""
                << o.sensing << "\"\n";
      return std::nullopt;
    }
    sensing = {dp[0], dp[1]};
    std::string key;
    if (const std::string why = gur::io::sensing_refusal(sensing, key); !why.empty()) {
      std::cerr << "gur demo: --sensing (" << key << "): " << why << '\n';
      return std::nullopt;
    }
  }
  return sensing;
}

/// What the demo shows, for the JSON and the text report alike.
struct DemoRun {
  gur::fast::SensingTolerance sensing;
  gur::fast::ToleranceCheck check;
  std::vector<TrackRecord> records;
  bool all_sound = true;
};

void print_demo_json(const DemoOptions& o, const DemoRun& d) {
  OJson tracks = OJson::array();
  for (const auto& r : d.records) {
    OJson steps = OJson::array();
    for (const auto& s : r.steps) {
      steps.push_back({{"step", s.step},
                       {"status", s.status},
                       {"observation", {s.c.x, s.c.y, s.c.phi}},
                       {"beta_width", s.beta_width},
                       {"beta_error", s.beta_error},
                       {"beta_sound", s.beta_sound},
                       {"region_width", s.region_width},
                       {"vertex_error_nominal", s.vertex_err_nominal},
                       {"vertex_error_estimate", s.vertex_err_estimate},
                       {"vertex_sound", s.vertex_sound},
                       {"cface_error_nominal", s.predict_nominal},
                       {"cface_error_modified", s.predict_modified}});
    }
    tracks.push_back({{"phase", r.track->phase},
                      {"contact", gur::fast::label(r.track->contact)},
                      {"description", r.track->what},
                      {"beta_max", r.beta_max},
                      {"beta_actual", r.beta_actual},
                      {"steps", steps}});
  }
  std::cout << OJson{{"seed", o.seed},
                     {"sensing",
                      {{"delta_p", d.sensing.delta_p}, {"delta_phi", d.sensing.delta_phi}}},
                     {"actual_vertex_ratio", d.check.vertex_ratio},
                     {"actual_length_ratio", d.check.length_ratio},
                     {"tracks", tracks},
                     {"sound", d.all_sound}}
                   .dump(2)
            << '\n';
}

/// The heading and, per track, its table of steps.
void print_demo_steps(const DemoOptions& o, const DemoRun& d) {
  std::cout << "gur demo: on-line uncertainty reduction on the built-in peg-in-hole (seed "
            << o.seed << ")\n";
  std::cout << strf(
      "actual geometry drawn inside the tolerances: vertices up to %.0f%% of eps from nominal, "
      "edge lengths up to %.0f%% of 2 eps_t\n",
      100 * d.check.vertex_ratio, 100 * d.check.length_ratio);
  std::cout << "units: lengths in mm, angles in mrad; 'nominal' = no estimation, 'est' = "
               "gur's estimate\n";
  if (!gur::fast::is_zero(d.sensing)) {
    std::cout << strf(
        "readings within the sensing tolerance delta_p = %g mm, delta_phi = %g mrad of the actual "
        "configuration (uniform; the estimators take that tolerance)\n",
        d.sensing.delta_p, 1e3 * d.sensing.delta_phi);
  }
  for (const auto& r : d.records) {
    std::cout << "\n[" << r.track->phase << "] " << gur::fast::label(r.track->contact) << ": "
              << r.track->what << "\n";
    std::cout << strf("  beta_max = %.3f mrad, actual beta = %+.4f mrad\n", 1e3 * r.beta_max,
                      1e3 * r.beta_actual);
    std::cout << "  step  status   R_beta width  |beta_e - beta|  region width  vertex error "
                 "nominal -> est   C-face error nominal -> est  sound\n";
    const auto& first = r.steps.front();
    std::cout << strf(
        "  %4s  %-7s  %9.4f mrad  %10.4f mrad  %9s       %8.4f            mm     %8.4f           "
        " mm\n",
        "0", "nominal", 2e3 * r.beta_max, 1e3 * std::fabs(r.beta_actual), "-",
        first.vertex_err_nominal, first.predict_nominal);
    for (const auto& s : r.steps) {
      std::cout << strf(
          "  %4d  %-7s  %9.4f mrad  %10.4f mrad  %9.4f mm    %8.4f -> %-8.4f mm     %8.4f -> "
          "%-8.4f mm  %s\n",
          s.step, s.status.c_str(), 1e3 * s.beta_width, 1e3 * s.beta_error, s.region_width,
          s.vertex_err_nominal, s.vertex_err_estimate, s.predict_nominal, s.predict_modified,
          s.beta_sound && s.vertex_sound ? "yes" : "NO");
    }
  }
}

/// The closing summary: per track, the reduction from first to last step.
void print_demo_summary(const DemoRun& d) {
  std::cout << "\nsummary\n";
  for (const auto& r : d.records) {
    const auto& st = r.steps;
    const std::size_t n = st.size();
    const std::size_t half = n / 2;
    std::size_t accepted = 0;
    for (const auto& s : st) accepted += s.status == "ok" ? 1 : 0;
    std::cout << strf(
        "  %-14s R_beta width %.4f -> %.4f mrad (%.0f%% less), beta error %.4f -> "
        "%.4f mrad, vertex error %.4f -> %.4f mm (mean), next-contact C-face error "
        "%.4f -> %.4f mm (mean, 2nd half); %zu/%zu accepted\n",
        gur::fast::label(r.track->contact).c_str(), 2e3 * r.beta_max, 1e3 * st.back().beta_width,
        100.0 * (1.0 - st.back().beta_width / (2.0 * r.beta_max)), 1e3 * std::fabs(r.beta_actual),
        1e3 * st.back().beta_error, mean(st, &StepRecord::vertex_err_nominal, 0, n),
        mean(st, &StepRecord::vertex_err_estimate, 0, n),
        mean(st, &StepRecord::predict_nominal, half, n),
        mean(st, &StepRecord::predict_modified, half, n), accepted, n);
  }
  std::cout << (d.all_sound ? "  soundness: every actual vertex was in its reduced region and "
                              "every actual beta in R_beta\n"
                            : "  SOUNDNESS FAILURE: see the rows marked NO\n");
}

int run_demo(const DemoOptions& o) {
  if (o.steps < 1 || o.steps > 10000) {
    std::cerr << "gur demo: --steps must be between 1 and 10000, got " << o.steps << '\n';
    return kExitBadInput;
  }
  const std::optional<gur::fast::SensingTolerance> sensing = demo_sensing(o);
  if (!sensing) return kExitBadInput;
  DemoRun d;
  d.sensing = *sensing;
  gur::motion::ReadingNoise noise(d.sensing, o.seed);
  const Task nominal = gur::fast::default_task();
  const gur::fast::ActualTask actual = gur::fast::draw_actual_task(nominal, o.seed);
  d.check = gur::fast::check_tolerances(nominal, actual.task);

  int counter = 0;
  for (const Track& tr : kTracks)
    d.records.push_back(run_track(nominal, actual.task, tr, o.steps, d.sensing, noise, counter));

  for (const auto& r : d.records) {
    for (const auto& s : r.steps) d.all_sound = d.all_sound && s.beta_sound && s.vertex_sound;
  }

  if (o.json) {
    print_demo_json(o, d);
  } else {
    print_demo_steps(o, d);
    print_demo_summary(d);
  }
  return d.all_sound ? kExitOk : kExitFailed;
}

}  // namespace

Command add_demo(CLI::App& parent) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "demo",
      "On the built-in peg-in-hole: draw an actual geometry inside the tolerances, realize "
      "contacts with it along an insertion, feed the observed configurations to the estimators "
      "and show, per step, the uncertainty and the actual estimation error shrinking. Exit 1 if "
      "an actual value ever falls outside its reduced region.");
  cmd->add_option("--seed", o->seed, "Seed of the actual geometry")->capture_default_str();
  cmd->add_option("--steps", o->steps, "Observations per contact")
      ->check(int_within(1, 10000))
      ->capture_default_str();
  cmd->add_option("--sensing", o->sensing,
                  "Read each configuration with an error within the sensing tolerance "
                  "DELTA_P,DELTA_PHI (mm, radians below pi/2; docs/spec.md section 6), which the "
                  "estimators take; soundness is still checked at every step. Default 0,0");
  add_json_flag(*cmd, o->json);
  return {cmd, [o] { return run_demo(*o); }};
}

}  // namespace gur::cli
