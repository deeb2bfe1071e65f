// Execution metrics and their statistics (motion/include/gur/motion/metrics.hpp).
#include "gur/motion/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace gur::motion {

void MetricsRecorder::force_error(double e) noexcept {
  force_sq_ += e * e;
  ++force_n_;
  m_.force_error_max = std::max(m_.force_error_max, e);
}

void MetricsRecorder::arc_cycle(bool planned_contact_active, double tracking) noexcept {
  if (!planned_contact_active) ++m_.contact_losses;
  track_sq_ += tracking * tracking;
  ++track_n_;
}

void MetricsRecorder::penetration(double p) noexcept {
  m_.penetration_max = std::max(m_.penetration_max, p);
}

RunMetrics MetricsRecorder::finish(ControlStatus status, double t,
                                   double time_limit) const noexcept {
  RunMetrics r = m_;
  r.status = status;
  r.success = status == ControlStatus::goal_reached;
  r.time_to_goal = r.success ? t : time_limit;
  r.force_error_rms = force_n_ > 0 ? std::sqrt(force_sq_ / static_cast<double>(force_n_)) : 0.0;
  r.tracking_error = track_n_ > 0 ? std::sqrt(track_sq_ / static_cast<double>(track_n_)) : 0.0;
  return r;
}

namespace {

/// The continued fraction of the incomplete beta function (modified Lentz).
double beta_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return h;
}

/// The regularized incomplete beta function I_x(a, b).
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;
}

}  // namespace

double student_t_975(double dof) {
  // P(|T| > t) = I_{ν/(ν+t²)}(ν/2, 1/2); find t with P = 0.05.
  double lo = 0.0, hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double tail = incomplete_beta(0.5 * dof, 0.5, dof / (dof + mid * mid));
    (tail > 0.05 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Estimate estimate(const std::vector<double>& values) {
  Estimate e;
  e.n = values.size();
  if (e.n == 0) return e;
  double sum = 0.0;
  for (double v : values) sum += v;
  e.mean = sum / static_cast<double>(e.n);
  e.lo = e.hi = e.mean;
  if (e.n < 2) return e;
  double ss = 0.0;
  for (double v : values) ss += (v - e.mean) * (v - e.mean);
  const double sd = std::sqrt(ss / static_cast<double>(e.n - 1));
  const double half =
      student_t_975(static_cast<double>(e.n - 1)) * sd / std::sqrt(static_cast<double>(e.n));
  e.lo = e.mean - half;
  e.hi = e.mean + half;
  return e;
}

namespace {

using Metric = std::function<double(const RunMetrics&)>;

ModeSummary build(const std::function<Estimate(const Metric&, bool successful_only)>& of) {
  ModeSummary s;
  s.success_rate = of([](const RunMetrics& r) { return r.success ? 1.0 : 0.0; }, false);
  s.time_to_goal = of([](const RunMetrics& r) { return r.time_to_goal; }, true);
  s.force_error_rms = of([](const RunMetrics& r) { return r.force_error_rms; }, false);
  s.force_error_max = of([](const RunMetrics& r) { return r.force_error_max; }, false);
  s.contact_losses =
      of([](const RunMetrics& r) { return static_cast<double>(r.contact_losses); }, false);
  s.tracking_error = of([](const RunMetrics& r) { return r.tracking_error; }, false);
  s.soundness_failures =
      of([](const RunMetrics& r) { return static_cast<double>(r.soundness_failures); }, false);
  return s;
}

}  // namespace

ModeSummary summarize(const std::vector<RunMetrics>& runs) {
  return build([&](const Metric& m, bool successful_only) {
    std::vector<double> v;
    for (const RunMetrics& r : runs) {
      if (!successful_only || r.success) v.push_back(m(r));
    }
    return estimate(v);
  });
}

ModeSummary difference(const std::vector<RunMetrics>& with,
                       const std::vector<RunMetrics>& without) {
  const std::size_t n = std::min(with.size(), without.size());
  return build([&](const Metric& m, bool successful_only) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) {
      if (!successful_only || (with[i].success && without[i].success))
        v.push_back(m(with[i]) - m(without[i]));
    }
    return estimate(v);
  });
}

}  // namespace gur::motion
