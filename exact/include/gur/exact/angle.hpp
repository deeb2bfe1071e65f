// The reduction of an input angle modulo 2π by MPFR: the reference for
// gur::fast::reduce_two_pi (gur/fast/angle.hpp) and the certification of its
// table of 1/(2π) (docs/float-cspace.md, "Reduction of an input angle").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// The first n words of 1/(2π) after the binary point (word j: bits
/// 64j+1 … 64j+64), from MPFR's π rounded down and up at 64n + 128 bits:
/// both ends of the enclosure of 1/(2π) give the same words, or this throws
/// std::runtime_error.
std::vector<std::uint64_t> certified_inv_two_pi_words(std::size_t n);

/// floor(2π·2¹²⁵) as {high word, low word}, certified the same way.
std::array<std::uint64_t, 2> certified_two_pi_words();

/// φ − 2πk for the integer k nearest φ/2π, rounded to the nearest double,
/// by MPFR at 1600 bits (enough for every finite double: the value is known
/// within 2⁻⁵⁰⁰ before the one rounding). Throws std::invalid_argument for a
/// non-finite φ.
double reduce_two_pi(double phi);

/// min over integers k of |r − (φ − 2πk)|, by MPFR at 1600 bits, rounded up
/// to a double (+∞ for non-finite arguments).
double reduction_error(double phi, double r);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
