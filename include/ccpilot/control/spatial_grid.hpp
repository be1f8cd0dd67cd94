#pragma once
// Neighbour queries without looking at all pairs (issue #12): a uniform grid of
// square cells over the plane, rebuilt once per step from every vehicle's position.
// Only occupied cells are stored (an open-addressing hash table from cell to its
// run of points), so the road's extent costs nothing; with cells about the query
// radius a query looks at up to 3 x 3 cells and the points in them. Build is
// O(N), a query O(points in the cells it covers); storage is reused across builds.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ccpilot::control {

struct PlanePoint {
  double x = 0.0;  ///< [m]
  double y = 0.0;  ///< [m]
};

class SpatialGrid {
 public:
  /// Throws std::invalid_argument unless cell_size_m is positive and finite.
  explicit SpatialGrid(double cell_size_m);

  /// Replaces the indexed points by `points` (indices 0..size-1 as given).
  /// Throws std::invalid_argument for a non-finite coordinate.
  void build(std::span<const PlanePoint> points);

  /// Appends to `out` (after clearing it) the index of every point p with
  /// (p.x - x)^2 + (p.y - y)^2 <= radius^2, in no particular order. Visits the
  /// cells of the query's bounding square: about (2 radius / cell + 1)^2 of them.
  /// Throws std::invalid_argument unless radius is finite and non-negative.
  void query(double x, double y, double radius_m, std::vector<std::size_t>& out) const;

  double cellSize() const { return cell_size_; }
  std::size_t size() const { return points_.size(); }

 private:
  struct Cell {
    std::int64_t ix = 0, iy = 0;
    std::uint32_t first = 0;  ///< into order_
    std::uint32_t count = 0;  ///< 0: slot empty
  };
  std::int64_t cellIndex(double coordinate) const;
  std::size_t slotOf(std::int64_t ix, std::int64_t iy) const;

  double cell_size_;
  std::vector<PlanePoint> points_;
  std::vector<std::uint32_t> slot_of_point_;
  std::vector<std::uint32_t> order_;  ///< point indices grouped by cell
  std::vector<Cell> table_;           ///< size a power of two, at least twice the points
};

/// The all-pairs reference: every index within the radius, ascending (tests, benchmark baseline).
void bruteForceQuery(std::span<const PlanePoint> points, double x, double y, double radius_m,
                     std::vector<std::size_t>& out);

}  // namespace ccpilot::control
