// Reproducible truncated draws (see sampling.hpp).
#include "sweep/sampling.hpp"

#include <cmath>
#include <numbers>

namespace armbench::sweep {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double standard_normal(std::uint64_t seed, std::uint64_t sample, std::uint64_t which, std::uint64_t attempt) {
  const double u1 = uniform_open01(seed, sample, which, 2 * attempt);
  const double u2 = uniform_open01(seed, sample, which, 2 * attempt + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double one_draw(const SampledParameter& p, std::uint64_t seed, std::size_t sample, std::size_t which, int attempt) {
  const auto s = static_cast<std::uint64_t>(sample), w = static_cast<std::uint64_t>(which);
  const auto n = static_cast<std::uint64_t>(attempt);
  double v = 0.0;
  switch (p.distribution) {
    case Distribution::Uniform:
      v = p.a + (p.b - p.a) * uniform_open01(seed, s, w, 2 * n);
      break;
    case Distribution::Normal:
      v = p.a + p.b * standard_normal(seed, s, w, n);
      break;
    case Distribution::LogNormal:
      v = p.a * std::exp(p.b * standard_normal(seed, s, w, n));
      break;
  }
  return p.relative ? p.nominal * v : v;
}

}  // namespace

double uniform_open01(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  const std::uint64_t x = splitmix64(splitmix64(splitmix64(splitmix64(seed) ^ a) ^ b) ^ c);
  return (static_cast<double>(x >> 11) + 0.5) * 0x1.0p-53;  // never 0 or 1
}

std::optional<double> draw(const SampledParameter& p, std::uint64_t seed, std::size_t sample, std::size_t which,
                           const params::Spec& spec, params::Type type) {
  for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
    double v = one_draw(p, seed, sample, which, attempt);
    if (type == params::Type::Integer) v = std::round(v);
    if (std::isfinite(v) && spec.physical.contains(v) && spec.work.contains(v)) return v;
  }
  return std::nullopt;
}

}  // namespace armbench::sweep
