#include "core/geometry.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace inkflow {
double polyline_length(const Polyline& line) {
  double len = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) len += distance(line[i - 1], line[i]);
  return len;
}

std::vector<double> cumulative_arc_length(const Polyline& line) {
  std::vector<double> arc(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i)
    arc[i] = arc[i - 1] + distance(line[i - 1], line[i]);
  return arc;
}

Polyline resample_polyline(const Polyline& line, double spacing) {
  if (line.size() < 2 || spacing <= 0.0) return line;
  const auto arc = cumulative_arc_length(line);
  const double total = arc.back();
  if (total <= 0.0) return {line.front()};
  const int n = std::max(1, static_cast<int>(std::round(total / spacing)));
  Polyline out;
  out.reserve(n + 1);
  std::size_t seg = 0;
  for (int i = 0; i <= n; ++i) {
    const double s = total * i / n;
    while (seg + 2 < line.size() && arc[seg + 1] < s) ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double t = len > 0.0 ? std::clamp((s - arc[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(line[seg] + (line[seg + 1] - line[seg]) * t);
  }
  return out;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b, double* t_out) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = t;
  return distance(p, a + ab * t);
}

PolylineProjection project_onto_polyline(const Vec2& p, const Polyline& line,
                                         const std::vector<double>& arc) {
  PolylineProjection best;
  best.distance = std::numeric_limits<double>::infinity();
  if (line.size() == 1) {
    best.distance = distance(p, line[0]);
    return best;
  }
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    double t = 0.0;
    const double d = point_segment_distance(p, line[i], line[i + 1], &t);
    if (d < best.distance) {
      best.distance = d;
      best.segment = i;
      best.t = t;
      best.arc_length = arc[i] + t * (arc[i + 1] - arc[i]);
    }
  }
  return best;
}

bool point_in_polygon(const Vec2& p, const Polyline& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

namespace {
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}
}  // namespace

bool polygon_self_intersects(const Polyline& poly) {
  const std::size_t n = poly.size();
  if (n < 4) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_cross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) return true;
    }
  }
  return false;
}

double polygon_area(const Polyline& poly) {
  double a = 0.0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    a += poly[j].x * poly[i].y - poly[i].x * poly[j].y;
  return 0.5 * a;
}

}  // namespace inkflow
