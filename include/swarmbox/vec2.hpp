#pragma once
// A plain 2-D vector for per-robot arithmetic in the hot loop (Eigen is kept for matrix work).
#include <cmath>

namespace swarmbox {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
constexpr Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
constexpr Vec2 operator-(Vec2 a) {
  return {-a.x, -a.y};
}
constexpr Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
constexpr Vec2 operator*(Vec2 a, double s) {
  return {s * a.x, s * a.y};
}
constexpr Vec2& operator+=(Vec2& a, Vec2 b) {
  a.x += b.x;
  a.y += b.y;
  return a;
}
constexpr double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
// sqrt rather than hypot: 5× faster, and robot coordinates are far from overflow
inline double norm(Vec2 a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}
constexpr double squared_norm(Vec2 a) {
  return a.x * a.x + a.y * a.y;
}
inline bool is_finite(Vec2 a) {
  return std::isfinite(a.x) && std::isfinite(a.y);
}

}  // namespace swarmbox
