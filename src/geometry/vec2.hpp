#pragma once
#include <cmath>

namespace ccpilot::geometry::detail {

/// A plane vector with the part of Eigen::Vector2d's interface the planner
/// uses, held as two plain doubles. Eigen packs a Vector2d into one SSE
/// register: built from two scalars just computed, it is stored as two halves
/// and loaded as one, which stalls store forwarding on every turn the planner
/// evaluates (measured: a fifth of its scan's time).
class Vec2 {
 public:
  Vec2() = default;  // uninitialised, as Eigen's: arrays of results need no zeroing
  constexpr Vec2(double x, double y) : x_(x), y_(y) {}
  static constexpr Vec2 Zero() { return {}; }

  constexpr double x() const { return x_; }
  constexpr double y() const { return y_; }
  constexpr double dot(const Vec2& other) const { return x_ * other.x_ + y_ * other.y_; }
  constexpr double squaredNorm() const { return dot(*this); }
  double norm() const { return std::sqrt(squaredNorm()); }

  constexpr Vec2& operator+=(const Vec2& other) {
    x_ += other.x_;
    y_ += other.y_;
    return *this;
  }
  constexpr Vec2& operator-=(const Vec2& other) {
    x_ -= other.x_;
    y_ -= other.y_;
    return *this;
  }
  friend constexpr Vec2 operator+(Vec2 a, const Vec2& b) { return a += b; }
  friend constexpr Vec2 operator-(Vec2 a, const Vec2& b) { return a -= b; }
  friend constexpr Vec2 operator-(const Vec2& a) { return {-a.x_, -a.y_}; }
  friend constexpr Vec2 operator*(double k, const Vec2& a) { return {k * a.x_, k * a.y_}; }
  friend constexpr Vec2 operator*(const Vec2& a, double k) { return {a.x_ * k, a.y_ * k}; }
  friend constexpr Vec2 operator/(const Vec2& a, double k) { return {a.x_ / k, a.y_ / k}; }

 private:
  double x_;
  double y_;
};

}  // namespace ccpilot::geometry::detail
