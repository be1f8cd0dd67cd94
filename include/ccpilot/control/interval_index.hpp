#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccpilot::control {

/// Which interval of an increasing sequence of knots holds a value, in
/// constant time: the knots' range cut into as many equal buckets as there
/// are knots, each bucket knowing the interval its lower edge lies in, and a
/// short scan on from there. A binary search over a route's thousands of
/// samples cost 120 instructions, and a control step asks about 30 times.
class IntervalIndex {
 public:
  IntervalIndex() = default;
  /// `knots` increasing (equal neighbours allowed), at least two.
  explicit IntervalIndex(const std::vector<double>& knots);

  /// i with knots[i] <= x < knots[i + 1], clamped to [0, knots.size() − 2]
  /// (std::upper_bound − 1, clamped); `knots` the ones it was built on.
  std::size_t find(const std::vector<double>& knots, double x) const {
    double bucket = (x - origin_) * inverse_width_;
    if (!(bucket > 0.0)) bucket = 0.0;  // below the first knot, or NaN
    const std::size_t b = bucket < double(first_.size() - 1) ? std::size_t(bucket) : first_.size() - 1;
    std::size_t i = first_[b];
    // Back where the bucket's edge rounded past x, on to the last knot <= x.
    while (i > 0 && knots[i] > x) --i;
    while (i + 2 < knots.size() && knots[i + 1] <= x) ++i;
    return i;
  }

 private:
  double origin_ = 0.0, inverse_width_ = 0.0;
  std::vector<std::uint32_t> first_{0};  // per bucket: the interval holding its lower edge
};

}  // namespace ccpilot::control
