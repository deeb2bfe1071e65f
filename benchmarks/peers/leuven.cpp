// The Leuven model over Orocos BFL 0.8 (leuven.hpp, docs/peers.md). The one
// translation unit that includes BFL's headers. BFL's matrices and vectors
// are 1-based: x(1) … x(4) below are dv_x, dv_y, β, e.
#include "leuven.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <filter/bootstrapfilter.h>
#include <filter/extendedkalmanfilter.h>
#include <filter/iteratedextendedkalmanfilter.h>
#include <model/analyticmeasurementmodel_gaussianuncertainty.h>
#include <model/linearanalyticsystemmodel_gaussianuncertainty.h>
#include <pdf/analyticconditionalgaussian_additivenoise.h>
#include <pdf/gaussian.h>
#include <pdf/linearanalyticconditionalgaussian.h>
#include <pdf/mcpdf.h>

#include "gur/fast/beta_max.hpp"

namespace gur::peers {

using fast::Vec2;
using MatrixWrapper::ColumnVector;
using MatrixWrapper::Matrix;
using MatrixWrapper::SymmetricMatrix;

namespace {

Vec2 rotate(Vec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }

State state_of(const ColumnVector& x) { return {x(1), x(2), x(3), x(4)}; }

ColumnVector vector_of(const State& s) {
  ColumnVector v(4);
  for (int i = 0; i < 4; ++i) v(i + 1) = s[i];
  return v;
}

fast::Config config_of(const ColumnVector& s) { return {s(1), s(2), s(3)}; }

double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

Vec2 in_disk(std::mt19937_64& g, double r) {
  const double rho = r * std::sqrt(u01(g));
  const double th = 2.0 * M_PI * u01(g);
  return {rho * std::cos(th), rho * std::sin(th)};
}

// h(x; s) as BFL's nonlinear measurement pdf: two conditional arguments, the
// state (0) and the sensing parameter c_o (1); the measurement is the
// virtual z = 0.
class ClosurePdf : public BFL::AnalyticConditionalGaussianAdditiveNoise {
 public:
  ClosurePdf(const LeuvenModel& m, const BFL::Gaussian& noise)
      : BFL::AnalyticConditionalGaussianAdditiveNoise(noise, 2), m_(m) {}

  ColumnVector ExpectedValueGet() const override {
    ColumnVector z(1);
    z(1) = closure(m_, state_of(ConditionalArgumentGet(0)), config_of(ConditionalArgumentGet(1))) +
           AdditiveNoiseMuGet()(1);
    return z;
  }

  // ∂h/∂x (i = 0); the filters used here never ask for ∂h/∂s.
  Matrix dfGet(unsigned int i) const override {
    Matrix H(1, 4);
    H = 0.0;
    if (i == 0) {
      State g{};
      closure(m_, state_of(ConditionalArgumentGet(0)), config_of(ConditionalArgumentGet(1)), &g);
      for (int k = 0; k < 4; ++k) H(1, k + 1) = g[k];
    }
    return H;
  }

 private:
  LeuvenModel m_;
};

BFL::Gaussian scalar_noise(double sigma) {
  ColumnVector mu(1);
  mu(1) = 0.0;
  SymmetricMatrix cov(1);
  cov(1, 1) = sigma * sigma;
  return BFL::Gaussian(mu, cov);
}

// The bounds each component's σ is a fraction of: ε_v, ε_v, β_max, ε_e.
State bounds_of(const LeuvenModel& m) { return {m.eps_v, m.eps_v, m.beta_max, m.eps_e}; }

// One particle drawn uniformly in the tolerance disks: the vertex in its
// disk, the endpoints in theirs with the length clamped into l₀ ± 2ε_te
// (redrawn when the clamped endpoint leaves its disk).
State draw_particle(const LeuvenModel& m, std::mt19937_64& g) {
  const Vec2 dv = in_disk(g, m.eps_v);
  const double l0 = fast::norm(m.b0 - m.a0);
  const double lo = std::max(0.0, l0 - 2.0 * m.eps_te);
  const double hi = l0 + 2.0 * m.eps_te;
  for (int tries = 0;; ++tries) {
    const Vec2 a = m.a0 + in_disk(g, m.eps_e);
    const Vec2 b = m.b0 + in_disk(g, m.eps_e);
    const Vec2 d = b - a;
    const double l = fast::norm(d);
    const Vec2 bc = a + (std::clamp(l, lo, hi) / l) * d;
    if (fast::norm(bc - m.b0) > m.eps_e && tries < 1000) continue;
    const Vec2 d0 = m.b0 - m.a0;
    const Vec2 dc = bc - a;
    const double beta = std::atan2(fast::cross(d0, dc), fast::dot(d0, dc));
    const double c = std::cos(beta), s = std::sin(beta);
    const double e = fast::dot(rotate(m.n0, c, s), 0.5 * (a + bc) - m.m0);
    return {dv.x, dv.y, beta, e};
  }
}

}  // namespace

LeuvenModel LeuvenModel::of(const fast::Task& task, const fast::Contact& c) {
  const fast::ContactFeatures f = fast::contact_features(task, c);
  LeuvenModel m;
  m.type = f.type;
  m.v0 = f.vertex.p;
  m.a0 = f.edge.a;
  m.b0 = f.edge.b;
  m.m0 = 0.5 * (f.edge.a + f.edge.b);
  m.n0 = f.edge.normal;
  m.eps_v = f.vertex.eps;
  m.eps_e = f.edge.eps;
  m.eps_te = f.edge.eps_t;
  m.beta_max = fast::beta_max(f.edge).value.value;
  m.lever = m.type == fast::ContactType::B ? fast::norm(m.v0) + m.eps_v
                                           : std::max(fast::norm(m.a0), fast::norm(m.b0)) + m.eps_e;
  return m;
}

double closure(const LeuvenModel& m, const State& x, const fast::Config& c, State* grad) {
  const double cb = std::cos(x[2]), sb = std::sin(x[2]);
  const double cp = std::cos(c.phi), sp = std::sin(c.phi);
  const Vec2 n = rotate(m.n0, cb, sb);
  const Vec2 v = m.v0 + Vec2{x[0], x[1]};
  const Vec2 t{c.x, c.y};
  // The placed vertex in the edge's frame, and ∂h/∂dv = M^T n for p = M dv + const.
  Vec2 p, h_dv;
  if (m.type == fast::ContactType::B) {
    p = t + rotate(v, cp, sp);
    h_dv = rotate(n, cp, -sp);
  } else {
    p = rotate(v - t, cp, -sp);
    h_dv = rotate(n, cp, sp);
  }
  const Vec2 r = p - m.m0;
  if (grad != nullptr) *grad = {h_dv.x, h_dv.y, fast::dot(fast::perp_ccw(n), r), -1.0};
  return fast::dot(n, r) - x[3];
}

State truth(const LeuvenModel& m, const fast::RealizedContact& r) {
  const Vec2 dv = r.vertex_own - m.v0;
  const Vec2 n = rotate(m.n0, std::cos(r.beta), std::sin(r.beta));
  return {dv.x, dv.y, r.beta, fast::dot(n, 0.5 * (r.edge_a + r.edge_b) - m.m0)};
}

fast::ContactGeometry geometry_of(const LeuvenModel& m, const State& x) {
  fast::ContactGeometry g;
  g.type = m.type;
  g.vertex = m.v0 + Vec2{x[0], x[1]};
  g.edge_normal = rotate(m.n0, std::cos(x[2]), std::sin(x[2]));
  g.edge_d = fast::dot(g.edge_normal, m.m0) + x[3];
  return g;
}

PlainEkf::PlainEkf(const LeuvenModel& m, const PeerOptions& o) : model(m) {
  const State bound = bounds_of(m);
  for (int i = 0; i < 4; ++i) {
    const double sd = bound[i] / o.sigma_divisor;
    P[i][i] = sd * sd;
  }
  r = o.sigma_h * o.sigma_h;
}

void PlainEkf::update(const fast::Config& c_o) noexcept {
  State H{};
  const double h = closure(model, x, c_o, &H);
  State PH{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) PH[i] += P[i][j] * H[j];
  double S = r;
  for (int i = 0; i < 4; ++i) S += H[i] * PH[i];
  State K{};
  for (int i = 0; i < 4; ++i) K[i] = PH[i] / S;
  for (int i = 0; i < 4; ++i) x[i] -= K[i] * h;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) P[i][j] -= K[i] * PH[j];
}

const char* to_string(PeerKind k) noexcept {
  switch (k) {
    case PeerKind::ekf:
      return "BFL EKF";
    case PeerKind::iekf:
      return "BFL IEKF";
    case PeerKind::pf:
      return "BFL PF";
  }
  return "?";
}

struct PeerFilter::Impl {
  PeerKind kind;
  std::unique_ptr<BFL::Gaussian> gauss_prior;
  std::unique_ptr<BFL::MCPdf<ColumnVector>> mc_prior;
  std::unique_ptr<ClosurePdf> meas_pdf;
  std::unique_ptr<BFL::AnalyticMeasurementModelGaussianUncertainty> meas;
  std::unique_ptr<BFL::LinearAnalyticConditionalGaussian> sys_pdf;
  std::unique_ptr<BFL::LinearAnalyticSystemModelGaussianUncertainty> sys;
  std::unique_ptr<BFL::ExtendedKalmanFilter> ekf;
  std::unique_ptr<BFL::IteratedExtendedKalmanFilter> iekf;
  std::unique_ptr<BFL::BootstrapFilter<ColumnVector, ColumnVector>> pf;
  ColumnVector z{1};
  ColumnVector s{3};

  BFL::Pdf<ColumnVector>* post() const {
    if (ekf) return ekf->PostGet();
    if (iekf) return iekf->PostGet();
    return pf->PostGet();
  }
};

PeerFilter::PeerFilter(PeerKind kind, const LeuvenModel& m, const PeerOptions& o,
                       std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.kind = kind;
  im.z(1) = 0.0;
  const State bound = bounds_of(m);
  if (kind == PeerKind::pf) {
    im.meas_pdf = std::make_unique<ClosurePdf>(m, scalar_noise(std::max(o.sigma_h, o.pf_sigma_h)));
    std::mt19937_64 g(seed);
    std::vector<BFL::Sample<ColumnVector>> samples(o.particles);
    for (auto& smp : samples) smp.ValueSet(vector_of(draw_particle(m, g)));
    im.mc_prior = std::make_unique<BFL::MCPdf<ColumnVector>>(o.particles, 4);
    im.mc_prior->ListOfSamplesSet(samples);
    Matrix A(4, 4);
    A = 0.0;
    ColumnVector mu(4);
    mu = 0.0;
    SymmetricMatrix Q(4);
    Q = 0.0;
    for (int i = 1; i <= 4; ++i) {
      A(i, i) = 1.0;
      const double q = o.pf_jitter * bound[i - 1];
      Q(i, i) = q * q;
    }
    im.sys_pdf = std::make_unique<BFL::LinearAnalyticConditionalGaussian>(A, BFL::Gaussian(mu, Q));
    im.sys = std::make_unique<BFL::LinearAnalyticSystemModelGaussianUncertainty>(im.sys_pdf.get());
    im.pf = std::make_unique<BFL::BootstrapFilter<ColumnVector, ColumnVector>>(
        im.mc_prior.get(), 0, o.pf_resample * o.particles);
  } else {
    im.meas_pdf = std::make_unique<ClosurePdf>(m, scalar_noise(o.sigma_h));
    ColumnVector mu(4);
    mu = 0.0;
    SymmetricMatrix P(4);
    P = 0.0;
    for (int i = 1; i <= 4; ++i) {
      const double sd = bound[i - 1] / o.sigma_divisor;
      P(i, i) = sd * sd;
    }
    im.gauss_prior = std::make_unique<BFL::Gaussian>(mu, P);
    if (kind == PeerKind::ekf)
      im.ekf = std::make_unique<BFL::ExtendedKalmanFilter>(im.gauss_prior.get());
    else
      im.iekf =
          std::make_unique<BFL::IteratedExtendedKalmanFilter>(im.gauss_prior.get(), o.iterations);
  }
  im.meas = std::make_unique<BFL::AnalyticMeasurementModelGaussianUncertainty>(im.meas_pdf.get());
}

PeerFilter::~PeerFilter() = default;
PeerFilter::PeerFilter(PeerFilter&&) noexcept = default;
PeerFilter& PeerFilter::operator=(PeerFilter&&) noexcept = default;

PeerKind PeerFilter::kind() const noexcept { return impl_->kind; }

bool PeerFilter::update(const fast::Config& c_o) {
  Impl& im = *impl_;
  im.s(1) = c_o.x;
  im.s(2) = c_o.y;
  im.s(3) = c_o.phi;
  if (im.ekf) return im.ekf->Update(im.meas.get(), im.z, im.s);
  if (im.iekf) return im.iekf->Update(im.meas.get(), im.z, im.s);
  return im.pf->Update(im.sys.get(), im.meas.get(), im.z, im.s);
}

State PeerFilter::mean() const { return state_of(impl_->post()->ExpectedValueGet()); }

Cov PeerFilter::covariance() const {
  const SymmetricMatrix P = impl_->post()->CovarianceGet();
  Cov c{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) c[i][j] = P(i + 1, j + 1);
  return c;
}

std::vector<State> PeerFilter::particles() const {
  std::vector<State> v;
  if (!impl_->pf) return v;
  const auto* post = impl_->pf->PostGet();
  for (const auto& w : post->ListOfSamplesGet())
    if (w.WeightGet() > 0.0) v.push_back(state_of(w.ValueGet()));
  return v;
}

}  // namespace gur::peers
