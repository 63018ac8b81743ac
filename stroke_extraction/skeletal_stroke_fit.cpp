#include "stroke_extraction/skeletal_stroke_fit.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {
namespace {

std::vector<int> connection_points(const Polyline& skel, double eps) {
  std::vector<cv::Point2f> pts;
  for (const auto& p : skel) pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  std::vector<cv::Point2f> approx;
  cv::approxPolyDP(pts, approx, eps, false);
  // approxPolyDP returns a subset of the input points in order: map back to indices.
  std::vector<int> idx;
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size() && k < approx.size(); ++i) {
    if (pts[i] == approx[k]) {
      idx.push_back(static_cast<int>(i));
      ++k;
    }
  }
  if (idx.empty() || idx.front() != 0) idx.insert(idx.begin(), 0);
  if (idx.back() != static_cast<int>(skel.size()) - 1)
    idx.push_back(static_cast<int>(skel.size()) - 1);
  return idx;
}

}  // namespace

std::vector<double> signed_offsets(const Polyline& points, const Polyline& curve) {
  const auto arc = cumulative_arc_length(curve);
  std::vector<double> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    const auto pr = project_onto_polyline(p, curve, arc);
    const std::size_t s = std::min(pr.segment, curve.size() >= 2 ? curve.size() - 2 : 0);
    const Vec2 tangent = curve.size() >= 2 ? curve[s + 1] - curve[s] : Vec2{1, 0};
    const double side = dot(p - curve[s], perp(tangent));
    out.push_back(side >= 0 ? pr.distance : -pr.distance);
  }
  return out;
}

StrokeOscillation measure_oscillation(const Polyline& points, const Polyline& curve,
                                      double deadband) {
  StrokeOscillation osc;
  const auto off = signed_offsets(points, curve);
  const double len = polyline_length(curve);
  int crossings = 0, sign = 0;
  double peak = 0, peak_sum = 0;
  int peaks = 0;
  for (double v : off) {
    const int s = v > deadband ? 1 : (v < -deadband ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign) {
      ++crossings;
      peak_sum += peak;
      ++peaks;
      peak = 0;
    }
    if (s != 0) sign = s;
    peak = std::max(peak, std::abs(v));
  }
  peak_sum += peak;
  ++peaks;
  osc.waves = crossings / 2.0;
  osc.frequency = len > 0 ? osc.waves / len : 0.0;
  osc.magnitude = peaks > 0 ? peak_sum / peaks : 0.0;
  return osc;
}

SkeletalStroke fit_skeletal_stroke(const Polyline& skel, const std::vector<double>& width,
                                   const std::vector<double>& ink, double dry_ratio, int W, int H,
                                   const SkeletalStrokeOptions& o) {
  INKFLOW_CHECK_GE(skel.size(), 2u);
  INKFLOW_CHECK_EQ(skel.size(), width.size());
  INKFLOW_CHECK_EQ(skel.size(), ink.size());
  SkeletalStroke s;
  s.skeleton = skel;
  s.width = width;
  s.ink = ink;
  s.dry_brush_ratio = dry_ratio;
  const auto arc = cumulative_arc_length(skel);
  s.length = arc.back();
  double wsum = 0, isum = 0;
  for (std::size_t i = 0; i < skel.size(); ++i) {
    wsum += width[i];
    isum += ink[i];
  }
  s.mean_width = wsum / skel.size();
  s.ink_density = isum / skel.size();
  // Connection points (RDP) and the skeleton path: a cubic B-spline with knots at them.
  s.connection_points = connection_points(skel, o.rdp_epsilon);
  std::vector<double> interior;
  for (std::size_t k = 1; k + 1 < s.connection_points.size(); ++k)
    interior.push_back(arc[s.connection_points[k]]);
  // Keep at least ~2 samples per span so the fit stays determined.
  while (!interior.empty() && interior.size() + 4 > skel.size() / 2) {
    std::vector<double> fewer;
    for (std::size_t k = 0; k < interior.size(); k += 2) fewer.push_back(interior[k]);
    if (fewer.size() == interior.size()) fewer.pop_back();
    interior = fewer;
  }
  if (arc.back() > 0) {
    s.skeleton_path = fit_bspline(skel, arc, 3, interior);
  } else {
    s.skeleton_path = fit_line(skel);
  }
  // Flow path: least-squares line for short strokes, else a 5-control-point cubic.
  if (s.length < o.t_stroke || skel.size() < static_cast<std::size_t>(o.flow_control_points) + 1) {
    s.flow_path = fit_line(skel);
  } else {
    s.flow_path = fit_uniform_bspline(skel, o.flow_control_points);
  }
  const Polyline flow_curve = s.flow_path.sample(std::max(16, static_cast<int>(s.length / 2)));
  s.oscillation = measure_oscillation(skel, flow_curve, o.oscillation_deadband);
  // Flesh: a triangle strip between the two outline sides.
  const int n = static_cast<int>(skel.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 a = skel[std::max(0, i - 1)], b = skel[std::min(n - 1, i + 1)];
    const Vec2 nrm = perp(normalized(b - a));
    for (int side = 0; side < 2; ++side) {
      const double t = (side == 0 ? 0.5 : -0.5) * width[i];
      const Vec2 v = skel[i] + nrm * t;
      s.flesh.vertices.push_back(v);
      s.flesh.uv.push_back({(v.x + 0.5) / W, (v.y + 0.5) / H});
      s.flesh.skeletal.push_back({arc[i], t});
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    const int l0 = 2 * i, r0 = 2 * i + 1, l1 = 2 * i + 2, r1 = 2 * i + 3;
    s.flesh.triangles.push_back({l0, r0, l1});
    s.flesh.triangles.push_back({r0, r1, l1});
  }
  return s;
}

}  // namespace inkflow
