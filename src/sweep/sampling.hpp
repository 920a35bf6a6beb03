#pragma once
// Random draws of a sweep's sampled parameters: reproducible on every machine and independent of
// the order points are run in (a draw depends on the sweep's seed, the sample's index and the
// parameter's index only), truncated to the parameter's schema bounds.
//
// Generator: SplitMix64 seeded from (seed, sample, parameter, attempt); uniform u in (0, 1) from its
// top 53 bits; normal by Box-Muller (not std::normal_distribution, whose algorithm the standard
// leaves to the library, so a table would differ between standard libraries).
//   uniform   v = low + (high - low) u
//   normal    v = mean + sd z
//   lognormal v = median exp(sigma z)
//   relative  v = nominal * (the draw above)
//   Integer parameters are rounded to the nearest integer.
// Truncation: a draw outside the bounds (physical and work) is redrawn, up to kMaxDraws attempts.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "common/parameter_spec.hpp"
#include "sweep/sweep_spec.hpp"

namespace armbench::sweep {

inline constexpr int kMaxDraws = 10000;

/// u in (0, 1) from stream (seed, a, b, c).
double uniform_open01(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c);

/// The draw of parameter `which` for sample `sample`, inside `spec`'s bounds; nullopt when
/// kMaxDraws attempts all fell outside (the distribution misses the bounds).
std::optional<double> draw(const SampledParameter& p, std::uint64_t seed, std::size_t sample, std::size_t which,
                           const params::Spec& spec, params::Type type);

}  // namespace armbench::sweep
