// Reduction of an input angle modulo 2π, exactly.
//
// A double φ is the rational m·2^e, so φ/(2π) mod 1 can be computed from m and
// enough bits of 1/(2π) with integer arithmetic (Payne–Hanek). The result is
// the double nearest a value within 2⁻¹²⁵ relative (plus 2⁻¹³⁶ absolute) of
// the exact φ − 2πk, whatever the size of φ: docs/float-cspace.md, "Reduction
// of an input angle", has the derivation and how the table of 1/(2π) is made
// and certified.
#pragma once

#include <cstdint>
#include <span>

#include "gur/fast/bounds.hpp"

namespace gur::fast {

/// φ reduced modulo 2π: value in [−π_d, π_d] and err such that
/// |value − (φ − 2πk)| ≤ err for an integer k (the nearest to φ/2π except
/// when φ/2π is within 2⁻¹³⁹ of a half-integer, where either neighbour may
/// be taken; both give the same angle). err ≤ ½ulp(value)·(1 + 2⁻⁵¹) + 2⁻¹³⁵.
/// |φ| ≤ π_d is returned unchanged with err = 0, and reduce_two_pi(−φ) is
/// −reduce_two_pi(φ). A non-finite φ gives {NaN, +∞}. No allocation.
Bounded reduce_two_pi(double phi) noexcept;

namespace detail {

/// The committed words of 1/(2π): word j holds the bits 64j+1 … 64j+64 after
/// the binary point (scripts/gen-angle-table.py; the exact test suite checks
/// every word against MPFR).
std::span<const std::uint64_t> inv_two_pi_words() noexcept;

/// floor(2π·2¹²⁵) as {high word, low word}.
std::span<const std::uint64_t> two_pi_words() noexcept;

}  // namespace detail

}  // namespace gur::fast
