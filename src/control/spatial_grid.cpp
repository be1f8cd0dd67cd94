#include "ccpilot/control/spatial_grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ccpilot::control {
namespace {

bool within(const PlanePoint& p, double x, double y, double radius_squared) {
  const double dx = p.x - x, dy = p.y - y;
  return dx * dx + dy * dy <= radius_squared;
}

void requireRadius(double radius_m) {
  if (!(std::isfinite(radius_m) && radius_m >= 0.0))
    throw std::invalid_argument("spatial grid: query radius must be finite and non-negative, got " +
                                std::to_string(radius_m));
}

}  // namespace

SpatialGrid::SpatialGrid(double cell_size_m) : cell_size_(cell_size_m) {
  if (!(std::isfinite(cell_size_m) && cell_size_m > 0.0))
    throw std::invalid_argument("spatial grid: cell size must be positive and finite, got " +
                                std::to_string(cell_size_m));
}

std::int64_t SpatialGrid::cellIndex(double coordinate) const {
  return static_cast<std::int64_t>(std::floor(coordinate / cell_size_));
}

std::size_t SpatialGrid::slotOf(std::int64_t ix, std::int64_t iy) const {
  // Mix both indices (splitmix64-style multipliers), then probe linearly.
  std::uint64_t h = static_cast<std::uint64_t>(ix) * 0x9e3779b97f4a7c15ULL ^
                    static_cast<std::uint64_t>(iy) * 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 29;
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = static_cast<std::size_t>(h) & mask;
  while (table_[slot].count != 0 && (table_[slot].ix != ix || table_[slot].iy != iy)) slot = (slot + 1) & mask;
  return slot;
}

void SpatialGrid::build(std::span<const PlanePoint> points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!(std::isfinite(points[i].x) && std::isfinite(points[i].y)))
      throw std::invalid_argument("spatial grid: point " + std::to_string(i) + " is not finite");
  points_.assign(points.begin(), points.end());
  table_.assign(std::bit_ceil(std::max<std::size_t>(2 * points.size(), 16)), Cell{});
  slot_of_point_.resize(points.size());
  // Count the points per occupied cell, then give each cell its run of order_.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::int64_t ix = cellIndex(points[i].x), iy = cellIndex(points[i].y);
    const std::size_t slot = slotOf(ix, iy);
    Cell& cell = table_[slot];
    cell.ix = ix;
    cell.iy = iy;
    ++cell.count;
    slot_of_point_[i] = static_cast<std::uint32_t>(slot);
  }
  std::uint32_t next = 0;
  for (Cell& cell : table_) {
    cell.first = next;
    next += cell.count;
  }
  order_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    Cell& cell = table_[slot_of_point_[i]];
    order_[cell.first++] = static_cast<std::uint32_t>(i);
  }
  for (Cell& cell : table_) cell.first -= cell.count;  // back to the start of each run
}

void SpatialGrid::query(double x, double y, double radius_m, std::vector<std::size_t>& out) const {
  requireRadius(radius_m);
  out.clear();
  if (points_.empty()) return;
  // Floor is monotone, so every point within the radius lies in these cells.
  const std::int64_t x0 = cellIndex(x - radius_m), x1 = cellIndex(x + radius_m);
  const std::int64_t y0 = cellIndex(y - radius_m), y1 = cellIndex(y + radius_m);
  const double radius_squared = radius_m * radius_m;
  for (std::int64_t ix = x0; ix <= x1; ++ix)
    for (std::int64_t iy = y0; iy <= y1; ++iy) {
      const Cell& cell = table_[slotOf(ix, iy)];
      for (std::uint32_t k = cell.first; k < cell.first + cell.count; ++k)
        if (within(points_[order_[k]], x, y, radius_squared)) out.push_back(order_[k]);
    }
}

void bruteForceQuery(std::span<const PlanePoint> points, double x, double y, double radius_m,
                     std::vector<std::size_t>& out) {
  requireRadius(radius_m);
  out.clear();
  const double radius_squared = radius_m * radius_m;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (within(points[i], x, y, radius_squared)) out.push_back(i);
}

}  // namespace ccpilot::control
