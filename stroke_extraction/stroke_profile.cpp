#include "stroke_extraction/stroke_profile.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

float sample_bilinear(const cv::Mat& img, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= img.cols || y0 + 1 >= img.rows) {
    const int xi = static_cast<int>(std::lround(x)), yi = static_cast<int>(std::lround(y));
    if (xi < 0 || yi < 0 || xi >= img.cols || yi >= img.rows) return 0.f;
    return img.at<float>(yi, xi);
  }
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y0 + 1);
  return (r0[x0] * (1 - fx) + r0[x0 + 1] * fx) * (1 - fy) +
         (r1[x0] * (1 - fx) + r1[x0 + 1] * fx) * fy;
}

Polyline smooth_polyline(const Polyline& line, double sigma) {
  const int n = static_cast<int>(line.size());
  if (n < 3 || sigma <= 0) return line;
  const int r = static_cast<int>(std::ceil(2.5 * sigma));
  Polyline out(n);
  for (int i = 0; i < n; ++i) {
    const int k = std::min({r, i, n - 1 - i});  // symmetric window keeps the ends fixed
    Vec2 acc{0, 0};
    double wsum = 0;
    for (int j = -k; j <= k; ++j) {
      const double w = std::exp(-0.5 * j * j / (sigma * sigma));
      acc += line[i + j] * w;
      wsum += w;
    }
    out[i] = acc / wsum;
  }
  return out;
}

namespace {

std::vector<Vec2> normals(const Polyline& line) {
  const int n = static_cast<int>(line.size());
  std::vector<Vec2> nr(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 a = line[std::max(0, i - 2)], b = line[std::min(n - 1, i + 2)];
    nr[i] = perp(normalized(b - a));
  }
  return nr;
}

struct Cross {
  bool valid = false;
  double left = 0, right = 0, peak = 0;
  int dry = 0, total = 0;
};

Cross profile_at(const cv::Mat& density, const Vec2& p, const Vec2& n, double radius,
                 double dip_tol) {
  Cross c;
  const double step = 0.25;
  const int half_n = static_cast<int>(std::ceil(radius / step));
  std::vector<float> prof(2 * half_n + 1);
  for (int i = -half_n; i <= half_n; ++i)
    prof[i + half_n] = sample_bilinear(density, p.x + n.x * i * step, p.y + n.y * i * step);
  // Peak near the centre.
  const int core = std::max(2, static_cast<int>(std::ceil(std::max(1.0, radius / 2.5) / step)));
  int ipk = half_n;
  for (int i = half_n - core; i <= half_n + core; ++i)
    if (i >= 0 && i < static_cast<int>(prof.size()) && prof[i] > prof[ipk]) ipk = i;
  c.peak = prof[ipk];
  if (c.peak < 0.04) return c;
  const double half = 0.5 * c.peak;
  auto edge = [&](int dir) {
    int last = ipk;
    for (int i = ipk + dir; i >= 0 && i < static_cast<int>(prof.size()); i += dir) {
      if (prof[i] >= half)
        last = i;
      else if (std::abs(i - last) * step > dip_tol)
        break;
    }
    const int nxt = last + dir;
    double t = last;
    if (nxt >= 0 && nxt < static_cast<int>(prof.size()) && prof[last] > prof[nxt]) {
      t = last + dir * (prof[last] - half) / (prof[last] - prof[nxt]);
    }
    return (t - half_n) * step;
  };
  c.left = edge(-1);
  c.right = edge(1);
  const int il = static_cast<int>(std::round(c.left / step)) + half_n,
            ir = static_cast<int>(std::round(c.right / step)) + half_n;
  for (int i = std::max(0, il); i <= std::min(static_cast<int>(prof.size()) - 1, ir); ++i) {
    ++c.total;
    if (prof[i] < half) ++c.dry;
  }
  c.valid = c.right > c.left;
  return c;
}

std::vector<double> median_filter(const std::vector<double>& v, int window) {
  const int n = static_cast<int>(v.size()), r = window / 2;
  std::vector<double> out(n), buf;
  for (int i = 0; i < n; ++i) {
    buf.clear();
    for (int j = std::max(0, i - r); j <= std::min(n - 1, i + r); ++j) buf.push_back(v[j]);
    std::nth_element(buf.begin(), buf.begin() + buf.size() / 2, buf.end());
    out[i] = buf[buf.size() / 2];
  }
  return out;
}

}  // namespace

StrokeProfile refine_stroke_profile(const Polyline& path, const cv::Mat& density,
                                    const cv::Mat& dist, const StrokeProfileOptions& o) {
  INKFLOW_CHECK_EQ(density.type(), CV_32F);
  StrokeProfile out;
  if (path.empty()) return out;
  Polyline line = resample_polyline(path, 1.0);
  if (line.size() < 2) line = {path.front(), path.front() + Vec2{0.5, 0}};
  line = smooth_polyline(line, o.smoothing);
  const int n = static_cast<int>(line.size());
  auto dist_at = [&](const Vec2& p) {
    const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, dist.cols - 1);
    const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, dist.rows - 1);
    return std::max(1.0, static_cast<double>(dist.at<float>(y, x)));
  };
  std::vector<double> width(n), ink(n), shift(n, 0.0);
  std::vector<char> ok(n, 0);
  int dry = 0, total = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const auto nr = normals(line);
    dry = total = 0;
    for (int i = 0; i < n; ++i) {
      const double dt = dist_at(line[i]);
      const Cross c = profile_at(density, line[i], nr[i], 1.5 * dt + 3.0, o.dip_tolerance);
      ok[i] = c.valid;
      if (!c.valid) {
        width[i] = 2.0 * dt;
        ink[i] = c.peak;
        shift[i] = 0;
        continue;
      }
      width[i] = c.right - c.left;
      ink[i] = c.peak;
      shift[i] = std::clamp(0.5 * (c.left + c.right), -o.max_shift, o.max_shift);
      dry += c.dry;
      total += c.total;
    }
    if (pass == 0) {
      const auto s = median_filter(shift, 5);
      for (int i = 0; i < n; ++i) line[i] += nr[i] * s[i];
      line = smooth_polyline(line, 1.0);
    }
  }
  width = median_filter(width, std::max(1, o.width_median));
  ink = median_filter(ink, 5);
  out.dry_brush_ratio = total > 0 ? static_cast<double>(dry) / total : 0.0;
  if (o.extend_ends && n >= 3) {
    for (int side = 0; side < 2; ++side) {
      const int i0 = side == 0 ? 0 : n - 1,
                i1 = side == 0 ? std::min(n - 1, 3) : std::max(0, n - 4);
      const Vec2 dir = normalized(line[i0] - line[i1]);
      double ref = 0;
      int cnt = 0;
      for (int k = 0; k < std::min(n, 4); ++k) {
        ref += ink[side == 0 ? k : n - 1 - k];
        ++cnt;
      }
      ref /= cnt;
      const double limit = width[i0] / 2 + 2.0;
      double reach = 0;
      for (double t = 0.5; t <= limit; t += 0.5) {
        const Vec2 q = line[i0] + dir * t;
        if (sample_bilinear(density, q.x, q.y) >= 0.5 * ref)
          reach = t;
        else
          break;
      }
      if (reach >= 0.5) {
        const Vec2 q = line[i0] + dir * reach;
        if (side == 0) {
          line.insert(line.begin(), q);
          width.insert(width.begin(), width.front());
          ink.insert(ink.begin(), ink.front());
        } else {
          line.push_back(q);
          width.push_back(width.back());
          ink.push_back(ink.back());
        }
      }
    }
  }
  // Resample at the output spacing, carrying width and ink along.
  const auto arc = cumulative_arc_length(line);
  const double total_len = arc.back();
  const int m = std::max(1, static_cast<int>(std::round(total_len / o.spacing)));
  std::size_t seg = 0;
  for (int i = 0; i <= m; ++i) {
    const double s = total_len * i / m;
    while (seg + 2 < line.size() && arc[seg + 1] < s) ++seg;
    if (line.size() == 1) {
      out.centre.push_back(line[0]);
      out.width.push_back(width[0]);
      out.ink.push_back(ink[0]);
      break;
    }
    const double len = arc[seg + 1] - arc[seg];
    const double t = len > 0 ? std::clamp((s - arc[seg]) / len, 0.0, 1.0) : 0.0;
    out.centre.push_back(line[seg] + (line[seg + 1] - line[seg]) * t);
    out.width.push_back(width[seg] + (width[seg + 1] - width[seg]) * t);
    out.ink.push_back(ink[seg] + (ink[seg + 1] - ink[seg]) * t);
  }
  return out;
}

}  // namespace inkflow
