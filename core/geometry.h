// Small geometric value types. All coordinates are painting pixels, origin at
// the top-left corner of the image, x right, y down; pixel (i, j) has its centre
// at (i, j).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace inkflow {

/// A point or vector in painting pixels (origin top-left, y down).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  Vec2 operator/(double s) const { return {x / s, y / s}; }
  Vec2 operator-() const { return {-x, -y}; }
  Vec2& operator+=(const Vec2& o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  Vec2& operator-=(const Vec2& o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  bool operator==(const Vec2& o) const { return x == o.x && y == o.y; }
};

inline Vec2 operator*(double s, const Vec2& v) {
  return v * s;
}
inline double dot(const Vec2& a, const Vec2& b) {
  return a.x * b.x + a.y * b.y;
}
/// z component of the 3D cross product; positive when b is clockwise of a on
/// screen (y down).
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x * b.y - a.y * b.x;
}
/// Euclidean length (sqrt of the sum of squares: pixel-scale values never
/// overflow, and std::hypot is several times slower in the per-frame paths).
inline double norm(const Vec2& v) {
  return std::sqrt(v.x * v.x + v.y * v.y);
}
inline double distance(const Vec2& a, const Vec2& b) {
  return norm(a - b);
}
/// Unit vector along v, or (0, 0) when v is zero.
inline Vec2 normalized(const Vec2& v) {
  const double n = norm(v);
  return n > 0.0 ? v / n : Vec2{0.0, 0.0};
}
/// v turned by +90 degrees in the (x right, y down) frame: (x, y) -> (-y, x).
inline Vec2 perp(const Vec2& v) {
  return {-v.y, v.x};
}

/// x wrapped into [0, period) (a loop's frame, an arc length round a closed
/// track); 0 when period <= 0.
inline double wrap_into_period(double x, double period) {
  if (!(period > 0)) return 0;
  x = std::fmod(x, period);
  return x < 0 ? x + period : x;
}

/// An axis-aligned integer rectangle in pixels: columns [x, x + w), rows [y, y + h).
struct Rect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;

  bool empty() const { return width <= 0 || height <= 0; }
  bool contains(const Vec2& p) const {
    return p.x >= x && p.y >= y && p.x < x + width && p.y < y + height;
  }
  /// True when the rectangle lies entirely inside a W x H image.
  bool inside_image(int image_width, int image_height) const {
    return x >= 0 && y >= 0 && static_cast<long long>(x) + width <= image_width &&
           static_cast<long long>(y) + height <= image_height;
  }
  bool operator==(const Rect& o) const = default;
};

/// A polyline (open unless stated otherwise), points in painting pixels.
using Polyline = std::vector<Vec2>;

/// Total length of a polyline in pixels.
double polyline_length(const Polyline& line);
/// Cumulative arc length at every vertex (first is 0); same size as line.
std::vector<double> cumulative_arc_length(const Polyline& line);
/// Resamples a polyline at (nearly) uniform arc-length spacing, keeping both ends.
/// spacing in pixels, > 0. A polyline with < 2 points is returned unchanged.
Polyline resample_polyline(const Polyline& line, double spacing);
/// Distance from p to the segment [a, b]; optionally the segment parameter in [0, 1].
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b, double* t = nullptr);

/// Nearest point on a polyline to p.
struct PolylineProjection {
  double distance = 0.0;    ///< pixels
  double arc_length = 0.0;  ///< arc length of the foot point along the polyline, pixels
  std::size_t segment = 0;  ///< index of the segment [segment, segment + 1] holding the foot
  double t = 0.0;           ///< parameter of the foot within that segment, [0, 1]
};
/// Projects p onto the polyline (>= 1 point). arc is its cumulative arc length
/// (from cumulative_arc_length), passed in so callers can reuse it.
PolylineProjection project_onto_polyline(const Vec2& p, const Polyline& line,
                                         const std::vector<double>& arc);

/// Even-odd point-in-polygon test (polygon implicitly closed).
bool point_in_polygon(const Vec2& p, const Polyline& polygon);
/// True when two segments of the closed polygon cross (adjacent segments excluded).
bool polygon_self_intersects(const Polyline& polygon);
/// Signed area (positive when clockwise on screen with y down... i.e. the shoelace sum / 2).
double polygon_area(const Polyline& polygon);

}  // namespace inkflow
