// The error-free transformations and expansions of gur/fast/detail/
// expansion.hpp, on cases whose exact results are known by construction.
#include <catch2/catch.hpp>

#include <vector>

#include <rapidcheck/catch.h>

#include "gur/fast/detail/expansion.hpp"

namespace eft = gur::fast::eft;

TEST_CASE("eft: two_sum, two_diff and two_product return the exact result as hi + lo",
          "[expansion]") {
  const eft::Pair s = eft::two_sum(1.0, 0x1p-60);
  CHECK(s.hi == 1.0);
  CHECK(s.lo == 0x1p-60);
  const eft::Pair d = eft::two_diff(1.0, 0x1p-60);
  CHECK(d.hi == 1.0);
  CHECK(d.lo == -0x1p-60);
  // (1 + 2^-30)^2 = 1 + 2^-29 + 2^-60.
  const eft::Pair p = eft::two_product(1.0 + 0x1p-30, 1.0 + 0x1p-30);
  CHECK(p.hi == 1.0 + 0x1p-29);
  CHECK(p.lo == 0x1p-60);
  bool bad = false;
  (void)eft::two_product_checked(0x1p-600, 0x1p-600, bad);  // underflows to zero
  CHECK(bad);
}

TEST_CASE("eft: the stack and the vector expansion hold the same components for the same sums",
          "[expansion]") {
  rc::prop("grow on FixedExpansion and on a vector agree", [](const std::vector<int>& k) {
    RC_PRE(k.size() <= 16);
    eft::FixedExpansion<16> f;
    std::vector<double> v;
    for (int x : k) {
      const double b = static_cast<double>(x) * 0x1p-40 + (x % 3 == 0 ? 1e10 : -3.0);
      f.grow(b);
      eft::grow(v, b);
    }
    RC_ASSERT(f.n == v.size());
    for (std::size_t i = 0; i < v.size(); ++i) RC_ASSERT(f.c[i] == v[i]);
    RC_ASSERT(f.sign() == (v.empty() ? 0 : (v.back() > 0 ? 1 : -1)));
  });
}

TEST_CASE("eft: 2^60 + 1 - 2^60 is exactly 1 in an expansion, not 0 as in doubles", "[expansion]") {
  const eft::Expansion big(0x1p60);
  const eft::Expansion r = (big + eft::Expansion(1.0)) - big;
  REQUIRE(r.c.size() == 1);
  CHECK(r.c[0] == 1.0);
  CHECK_FALSE(r.inexact);
  const eft::Expansion sq = (big + eft::Expansion(1.0)) * (big - eft::Expansion(1.0));
  // (2^60 + 1)(2^60 − 1) = 2^120 − 1: positive, and exactly 2^120 − 1.
  CHECK(sq.sign() == 1);
  CHECK((sq - eft::Expansion(0x1p120)).approx() == -1.0);
}
