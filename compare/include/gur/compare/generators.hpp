// The generators of a certification campaign (docs/certification.md): each
// case is a pure function of (campaign seed, case index), so that any case
// can be regenerated alone (`gur certify --seed S --case I`).
//
//   random          random valid tasks (star polygons, one or two static
//                   objects, scalar or per-vertex radii), a random basic
//                   contact, one to three observations near it (mostly
//                   consistent), a C-edge partner and a C-item with a C-arc;
//   physical        an actual geometry drawn inside the tolerances
//                   (gur::fast::draw_actual_task) and contacts realized with
//                   it (realize_contact): soundness against the actual vertex
//                   and the actual β, besides the cross-check;
//   near_parallel   the C-faces of the contact and its C-edge partner nearly
//                   parallel: φ at the orientation where an edge of A is
//                   parallel to an edge of B, plus a log-uniform tiny offset
//                   (or none);
//   near_threshold  the placed vertex a few ulps from a threshold: the
//                   emptiness of V_v ∩ E(0) (D = ε_v + ε_e), the case of the
//                   estimate (D = |ε_e − ε_v|), a pair bound (|r| = ε_e + ε_v),
//                   the edge's supporting line (D ≈ 0) or an end of the edge;
//   beta_threshold  the contact edge's ε_e, ε_te a few ulps from the
//                   thresholds of (11): g = l₀ε_te − ε_te² − ε_e² = 0
//                   (tangent/length) or l₀ = ε_e + ε_te (unbounded);
//   axis_aligned    rectilinear peg-in-hole tasks with dyadic dimensions and
//                   radii, φ exactly 0, exact contacts and offsets;
//   perturbed       axis-aligned tasks with log-uniform tiny perturbations of
//                   the vertices and of φ (nearly parallel everywhere);
//   scaled          random tasks scaled by 2^k, k up to ±120 and, rarely, to
//                   the ends of the float path's range (2⁻³⁸⁰ … 2⁴⁸⁰).
//
// Which generator a case index uses is a fixed schedule over index mod 20
// (generator_of): 6 random, 6 physical, 2 near_threshold, 2 axis_aligned and
// one each of the others.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>

#include "gur/compare/crosscheck.hpp"
#include "gur/fast/task.hpp"

namespace gur::compare {

enum class Generator : std::uint8_t {
  random,
  physical,
  near_parallel,
  near_threshold,
  beta_threshold,
  axis_aligned,
  perturbed,
  scaled,
  count_
};

inline constexpr std::size_t kGeneratorCount = static_cast<std::size_t>(Generator::count_);

/// "random", "physical", … (the names of the file comment).
std::string_view to_string(Generator g) noexcept;
std::optional<Generator> generator_from_name(std::string_view name) noexcept;

/// The campaign's schedule: the generator of case `index`.
Generator generator_of(std::uint64_t index) noexcept;

/// The random-number generator of case (seed, index): std::mt19937_64 seeded
/// by a SplitMix64 mix of both (fully specified by the standard, so the same
/// on every platform; doubles are made from its raw output by gur itself).
std::mt19937_64 case_rng(std::uint64_t seed, std::uint64_t index) noexcept;

/// Case `index` of the campaign with `seed`, from generator_of(index).
Case generate(std::uint64_t seed, std::uint64_t index);
/// Case `index` of the campaign with `seed`, from generator `g`.
Case generate(Generator g, std::uint64_t seed, std::uint64_t index);

/// A random valid task (the `random` generator's): a star-shaped moving
/// polygon and one or two static ones, of size about 2^scale_exponent.
fast::Task random_task(std::mt19937_64& rng, int scale_exponent);

/// A rectilinear peg-in-hole with dyadic dimensions and radii (the
/// `axis_aligned` generator's): every coordinate and radius an exact
/// multiple of 2⁻¹⁰ times 2^scale_exponent.
fast::Task axis_aligned_task(std::mt19937_64& rng, int scale_exponent);

/// The configuration at orientation φ that puts the contact vertex at the
/// point `p_own` of the edge's own frame ({W} for type-B, {T} for type-A):
/// type-B: c = p − R(φ)p_T; type-A: c = V − R(φ)p (rounded doubles).
fast::Config configuration_for(const fast::ContactFeatures& f, double phi, fast::Vec2 p_own);

}  // namespace gur::compare
