#include "ccpilot/control/interval_index.hpp"

#include <stdexcept>

namespace ccpilot::control {

IntervalIndex::IntervalIndex(const std::vector<double>& knots) {
  if (knots.size() < 2) throw std::invalid_argument("IntervalIndex: needs at least two knots");
  origin_ = knots.front();
  const double span = knots.back() - knots.front();
  if (!(span > 0.0)) return;  // all knots equal: every value is in the first interval
  const std::size_t buckets = knots.size();
  inverse_width_ = double(buckets) / span;
  first_.assign(buckets + 1, 0);
  std::size_t i = 0;
  for (std::size_t b = 0; b <= buckets; ++b) {
    const double edge = origin_ + double(b) / inverse_width_;
    while (i + 2 < knots.size() && knots[i + 1] <= edge) ++i;
    first_[b] = std::uint32_t(i);
  }
}

}  // namespace ccpilot::control
