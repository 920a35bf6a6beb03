#pragma once
// The RBFN's two inner loops (rbf_network.cpp) with the output count n as a compile-time
// constant, so that the n sums O_j stay in registers instead of round-tripping through memory
// once per neuron (the latency of a store and a reload on every one of the s terms).
//
// Inputs : s neurons, m inputs, n = N outputs; x (m), the parameter blocks w (s x N, row i =
//          neuron i), z (s x m), sigma (s) of the layout in rbf_network.hpp; for the candidate
//          pass, h (s) and sy_j = gain s_j y_j (N).
// Outputs: gaussian_layer: h_i, |X - Z_i|^2 and O_j = sum_i w_ij h_i (eq. 3);
//          candidate_weights: w'_ij = w_ij + sy_j h_i (eq. 7 + eq. 11) and O'_j = sum_i w'_ij h_i;
//          candidate_all: theta + G^T y for every parameter (eqs. 7-9 + 11-13, widths >= min_width);
//          gram_sums (with h_i, |X - Z_i|^2 of the last forward pass): sum_i h_i^2 and the lower
//          triangle sum_i w_ij w_ik c_i of rbf_network.hpp's G G^T, row-major with row stride N.
// Every sum runs over i = 0, 1, ... and k = 0, 1, ... as a plain loop does, each term formed by
// the same operations: the results are those of the loops with a run-time n, bit for bit.
// with_outputs(n, f) calls f(std::integral_constant<std::size_t, n>) for 1 <= n <= kMaxNetworkOutputs.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "control/networks/lm_step.hpp"

namespace armbench::control::rbf_kernels {

template <std::size_t N>
void gaussian_layer(std::size_t s, std::size_t m, const double* __restrict x, const double* __restrict w,
                    const double* __restrict z, const double* __restrict sigma, double* __restrict h,
                    double* __restrict d2, double* __restrict O_out) noexcept {
  double O[N] = {};
  for (std::size_t i = 0; i < s; ++i) {
    double dist2 = 0.0;
    const double* zi = z + i * m;
    for (std::size_t k = 0; k < m; ++k) {
      const double d = x[k] - zi[k];
      dist2 += d * d;
    }
    const double hi = std::exp(-0.5 * dist2 / (sigma[i] * sigma[i]));  // Gaussian R(|X - Z_i|), eq. 3
    d2[i] = dist2;
    h[i] = hi;
    for (std::size_t j = 0; j < N; ++j) O[j] += w[i * N + j] * hi;  // O_j = sum_i w_ij h_i, eq. 3
  }
  for (std::size_t j = 0; j < N; ++j) O_out[j] = O[j];
}

/// Returns whether every O'_j is finite.
template <std::size_t N>
bool candidate_weights(std::size_t s, const double* __restrict w, const double* __restrict h,
                       const double* __restrict sy, double* __restrict cw, double* __restrict O_out) noexcept {
  double O[N] = {};
  for (std::size_t i = 0; i < s; ++i) {
    const double hi = h[i];
    for (std::size_t j = 0; j < N; ++j) {
      const double v = w[i * N + j] + sy[j] * hi;  // eq. 7 + eq. 11
      cw[i * N + j] = v;
      O[j] += v * hi;  // eq. 3 at the candidate
    }
  }
  bool finite = true;
  for (std::size_t j = 0; j < N; ++j) {
    finite = finite && std::isfinite(O[j]);
    O_out[j] = O[j];
  }
  return finite;
}

template <std::size_t N>
void candidate_all(std::size_t s, std::size_t m, const double* __restrict x, const double* __restrict theta,
                   const double* __restrict h, const double* __restrict d2, const double* __restrict sy,
                   double min_width, double* __restrict candidate) noexcept {
  const double* w = theta;
  const double* z = w + s * N;
  const double* sigma = z + s * m;
  double* cw = candidate;
  double* cz = cw + s * N;
  double* csigma = cz + s * m;
  for (std::size_t i = 0; i < s; ++i) {
    const double hi = h[i];
    const double* wi = w + i * N;
    double gi = 0.0;
    for (std::size_t j = 0; j < N; ++j) {
      cw[i * N + j] = wi[j] + sy[j] * hi;  // eq. 7 + eq. 11
      gi += wi[j] * sy[j];
    }
    const double* zi = z + i * m;
    const double a = gi * hi / (sigma[i] * sigma[i]);
    for (std::size_t k = 0; k < m; ++k) cz[i * m + k] = zi[k] + a * (x[k] - zi[k]);  // eq. 8 + eq. 12
    csigma[i] = std::max(sigma[i] + a * d2[i] / sigma[i], min_width);                // eq. 9 + eq. 13
  }
}

template <std::size_t N>
void gram_sums(std::size_t s, const double* __restrict w, const double* __restrict sigma, const double* __restrict h,
               const double* __restrict d2, double& hh_out, double* __restrict lower_out) noexcept {
  double lower[N * N] = {};
  double hh = 0.0;
  for (std::size_t i = 0; i < s; ++i) {
    const double hi = h[i];
    const double s2 = sigma[i] * sigma[i];
    hh += hi * hi;
    const double ci = hi * hi * d2[i] / (s2 * s2) * (1.0 + d2[i] / s2);  // |d h_i / d(Z_i, sigma_i)|^2
    const double* wi = w + i * N;
    for (std::size_t j = 0; j < N; ++j)
      for (std::size_t k = 0; k <= j; ++k) lower[j * N + k] += wi[j] * wi[k] * ci;
  }
  hh_out = hh;
  for (std::size_t q = 0; q < N * N; ++q) lower_out[q] = lower[q];
}

template <class F, std::size_t... I>
void with_outputs_impl(std::size_t n, F&& f, std::index_sequence<I...>) {
  (void)((n == I + 1 ? (f(std::integral_constant<std::size_t, I + 1>{}), true) : false) || ...);
}

template <class F>
void with_outputs(std::size_t n, F&& f) {
  with_outputs_impl(n, std::forward<F>(f), std::make_index_sequence<kMaxNetworkOutputs>{});
}

}  // namespace armbench::control::rbf_kernels
