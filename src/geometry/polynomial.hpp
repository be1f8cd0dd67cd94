#pragma once
#include <array>
#include <cstddef>

namespace ccpilot::geometry::detail {

/// Σ c[k] tᵏ by Estrin's scheme: pairs of coefficients first, then pairs of
/// pairs in t², …, so that the chain of dependent operations is log₂ N long
/// rather than N as in Horner's (the short series of the planners' inner
/// loops are bound by that chain).
template <std::size_t N>
constexpr double estrin(const std::array<double, N>& c, double t) {
  if constexpr (N == 1) {
    return c[0];
  } else {
    std::array<double, (N + 1) / 2> pairs{};
    for (std::size_t k = 0; k < N / 2; ++k) pairs[k] = c[2 * k] + c[2 * k + 1] * t;
    if constexpr (N % 2 == 1) pairs[N / 2] = c[N - 1];
    return estrin(pairs, t * t);
  }
}

}  // namespace ccpilot::geometry::detail
