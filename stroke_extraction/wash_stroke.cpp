#include "stroke_extraction/wash_stroke.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace inkflow {

namespace {

std::vector<double> smooth_series(const std::vector<double>& v, double sigma) {
  if (sigma <= 0 || v.size() < 3) return v;
  const int r = static_cast<int>(std::ceil(2.5 * sigma));
  std::vector<double> out(v.size());
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    double s = 0, w = 0;
    for (int k = -r; k <= r; ++k) {
      const int j = i + k;
      if (j < 0 || j >= static_cast<int>(v.size())) continue;
      const double g = std::exp(-0.5 * k * k / (sigma * sigma));
      s += g * v[j];
      w += g;
    }
    out[i] = s / w;
  }
  return out;
}

}  // namespace

StrokeProfile fit_wash_stroke(const cv::Mat& band, const cv::Mat& density,
                              const WashStrokeOptions& o) {
  INKFLOW_CHECK_EQ(band.type(), CV_8U);
  INKFLOW_CHECK_EQ(density.type(), CV_32F);
  INKFLOW_CHECK(band.size() == density.size());
  INKFLOW_CHECK(o.bin > 0);
  StrokeProfile out;
  std::vector<cv::Point> pts;
  cv::findNonZero(band, pts);
  if (pts.size() < 4) return out;
  // Principal axis of the band's pixels.
  double mx = 0, my = 0;
  for (const auto& p : pts) mx += p.x, my += p.y;
  mx /= pts.size();
  my /= pts.size();
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : pts) {
    const double dx = p.x - mx, dy = p.y - my;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const Vec2 d(std::cos(angle), std::sin(angle)), n(-d.y, d.x);
  double t0 = 1e30, t1 = -1e30;
  for (const auto& p : pts) {
    const double t = (p.x - mx) * d.x + (p.y - my) * d.y;
    t0 = std::min(t0, t), t1 = std::max(t1, t);
  }
  const int bins = std::max(1, static_cast<int>(std::floor((t1 - t0) / o.bin)) + 1);
  std::vector<double> count(bins, 0), wsum(bins, 0), nsum(bins, 0), peak(bins, 0);
  std::vector<int> bin_of(pts.size());
  std::vector<float> all_ink;
  all_ink.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const double t = (p.x - mx) * d.x + (p.y - my) * d.y;
    const double s = (p.x - mx) * n.x + (p.y - my) * n.y;
    const int b = std::min(bins - 1, static_cast<int>((t - t0) / o.bin));
    bin_of[i] = b;
    const float ink = density.at<float>(p);
    const double w = std::max(1e-3f, ink);
    wsum[b] += w;
    nsum[b] += w * s;
    peak[b] = std::max<double>(peak[b], ink);
    all_ink.push_back(ink);
  }
  // Width at half maximum, as for thin strokes: the cross-section's pixels with
  // at least half its peak ink.
  for (std::size_t i = 0; i < pts.size(); ++i)
    count[bin_of[i]] += all_ink[i] >= 0.5 * peak[bin_of[i]];
  std::nth_element(all_ink.begin(), all_ink.begin() + all_ink.size() / 2, all_ink.end());
  const float median = all_ink[all_ink.size() / 2];
  std::size_t dry = 0;
  for (float v : all_ink) dry += v < 0.5f * median;
  out.dry_brush_ratio = static_cast<double>(dry) / all_ink.size();
  // Cross-sections with ink; the ends are where the band has thinned out.
  std::vector<double> ts, ns, ws, ks;
  for (int b = 0; b < bins; ++b) {
    if (count[b] <= 0) continue;
    ts.push_back(t0 + (b + 0.5) * o.bin);
    ns.push_back(nsum[b] / wsum[b]);
    ws.push_back(count[b] / o.bin);
    ks.push_back(peak[b]);
  }
  if (ts.size() < 2) return out;
  const double sigma = o.smoothing / o.bin;
  ns = smooth_series(ns, sigma);
  ws = smooth_series(ws, sigma);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    out.centre.push_back(Vec2(mx, my) + d * ts[i] + n * ns[i]);
    out.width.push_back(std::max(1.0, ws[i]));
    out.ink.push_back(std::clamp(ks[i], 0.0, 1.0));
  }
  return out;
}

}  // namespace inkflow
