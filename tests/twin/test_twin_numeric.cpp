// The interval twin's rationals (exact/src/numeric_twin.cpp,
// docs/certification.md §10.1): every decision the twin takes is the exact
// one, or it throws Undecided. This file is compiled with GUR_EXACT_TWIN
// (tests/CMakeLists.txt), so exact/src/numeric.hpp declares the twin's
// types; the reference's exact comparison is reached through its public
// function, declared below by its own namespace.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <random>
#include <string>

#include "numeric.hpp"

namespace gur::exact::online {
int compare_exact(const std::string& x, const std::string& y);
std::string rational_string(double v);
}  // namespace gur::exact::online

namespace {

namespace tw = gur::exact::twin::detail;
namespace on = gur::exact::online;

// The twin's sign of a + b√k, or nothing when it gives up.
std::optional<int> twin_sign(double a, double b, double k) {
  try {
    return tw::sign(tw::qs(tw::to_q(a), tw::to_q(b), tw::to_q(k)));
  } catch (const tw::Undecided&) {
    return std::nullopt;
  }
}

// The exact sign of a + b√k, by the reference.
int exact_sign(double a, double b, double k) {
  const std::string x = on::rational_string(a) + " + " + on::rational_string(b) + "*sqrt(" +
                        on::rational_string(k) + ")";
  return on::compare_exact(x, "0");
}

}  // namespace

TEST_CASE("twin: the sign of a + b*sqrt(k) is the exact sign whenever the twin decides it",
          "[twin]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  int decided = 0, undecided = 0;
  for (int i = 0; i < 4000; ++i) {
    double a = u(rng), b = u(rng), k = std::abs(u(rng));
    if (i % 4 == 1) a = -b * std::sqrt(k);  // near ties
    if (i % 4 == 2) {
      k = 9.0;  // an exact tie: 3b + a = 0
      a = -3.0 * b;
    }
    const std::optional<int> s = twin_sign(a, b, k);
    if (!s) {
      ++undecided;
      continue;
    }
    ++decided;
    INFO("a = " << a << ", b = " << b << ", k = " << k);
    CHECK(*s == exact_sign(a, b, k));
  }
  CHECK(decided > 2000);  // the far-from-tie half at least
  CHECK(undecided > 0);   // the exact ties are never decided by intervals
}

TEST_CASE("twin: a comparison its intervals do not settle throws instead of guessing", "[twin]") {
  const tw::Q third = tw::ratio(1, 3);
  const tw::Q one = tw::Q(1);
  CHECK(third < one);
  CHECK(one > third);
  CHECK_THROWS_AS((void)(third * tw::Q(3) == one), tw::Undecided);  // 1 up to rounding
  CHECK_THROWS_AS((void)tw::sign(third * tw::Q(3) - one), tw::Undecided);
  CHECK(tw::sign(tw::Q(0)) == 0);           // a point zero is decided
  CHECK(tw::to_q(0.5) == tw::ratio(1, 2));  // point intervals compare exactly
  CHECK_THROWS_AS(tw::raising_precision(), tw::Undecided);
}

TEST_CASE("twin: a certificate identity its intervals cannot decide is not refuted", "[twin]") {
  // √2·√2 = 2 holds exactly; the intervals enclose it without deciding it.
  const tw::QS r = tw::qs(tw::Q(0), tw::Q(1), tw::Q(2));
  CHECK(tw::cert_equal(r * r, tw::qs(tw::Q(2))));
  CHECK(tw::cert_le(r * r, tw::qs(tw::Q(2))));
  // A false identity is refuted: √2·√2 ≠ 2 + 2⁻²⁰.
  CHECK_FALSE(tw::cert_equal(r * r, tw::qs(tw::to_q(2.0 + 0x1p-20))));
  CHECK_FALSE(tw::cert_nonneg(tw::qs(tw::Q(-1))));
}

TEST_CASE("twin: min and clamp are interval extensions that contain the exact results", "[twin]") {
  const tw::QS x = tw::qs(tw::ratio(1, 3));
  const tw::QS y = tw::qs(tw::ratio(1, 3));
  const tw::QS m = tw::min_of(x, y);  // no decision needed for a tie
  CHECK(m.v.inf() <= 1.0 / 3.0);
  CHECK(m.v.sup() >= 1.0 / 3.0);
  const tw::QS c = tw::clamp01(tw::qs(tw::Q::hull(-0.5, 0.25)));
  CHECK(c.v.inf() == 0.0);
  CHECK(c.v.sup() == 0.25);
  CHECK(tw::identical(tw::ratio(1, 3), tw::ratio(1, 3)));
  CHECK_FALSE(tw::identical(tw::ratio(1, 3), tw::ratio(2, 6) + tw::Q(0x1p-60)));
}
