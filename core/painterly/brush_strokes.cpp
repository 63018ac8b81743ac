#include "core/painterly/brush_strokes.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/random_stream.h"

namespace inkflow {

namespace {

double radical_inverse(int i, int base) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= base;
    r += f * (i % base);
    i /= base;
  }
  return r;
}

float at_float(const cv::Mat& m, const Vec2& p) {
  const int x = std::clamp(static_cast<int>(p.x), 0, m.cols - 1);
  const int y = std::clamp(static_cast<int>(p.y), 0, m.rows - 1);
  return m.at<float>(y, x);
}

Vec2 rotate_deg(const Vec2& d, double deg) {
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * d.x - s * d.y, s * d.x + c * d.y};
}

}  // namespace

cv::Vec3f image_colour(const cv::Mat& image, const Vec2& p) {
  INKFLOW_CHECK(image.type() == CV_8UC3 && !image.empty());
  const double x = std::clamp(p.x - 0.5, 0.0, image.cols - 1.0);
  const double y = std::clamp(p.y - 0.5, 0.0, image.rows - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, image.cols - 1), y1 = std::min(y0 + 1, image.rows - 1);
  const double fx = x - x0, fy = y - y0;
  cv::Vec3f c;
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<float>(((1 - fx) * (1 - fy) * image.at<cv::Vec3b>(y0, x0)[k] +
                               fx * (1 - fy) * image.at<cv::Vec3b>(y0, x1)[k] +
                               (1 - fx) * fy * image.at<cv::Vec3b>(y1, x0)[k] +
                               fx * fy * image.at<cv::Vec3b>(y1, x1)[k]) /
                              255.0);
  return c;
}

BrushStroke draw_stroke(const Vec2& centre, int region, const StrokeStyle& st, RandomStream& rng) {
  BrushStroke s;
  s.centre = centre;
  s.region = region;
  s.brush = st.brush;
  s.width = rng.uniform(st.width_min, std::max(st.width_min, st.width_max));
  s.length = rng.uniform(st.length_min, std::max(st.length_min, st.length_max));
  s.d_intensity = rng.uniform(-st.intensity_jitter, st.intensity_jitter);
  for (int k = 0; k < 3; ++k)
    s.d_colour[k] = static_cast<float>(rng.uniform(-st.colour_jitter, st.colour_jitter));
  s.d_angle = rng.uniform(-st.angle_jitter_deg, st.angle_jitter_deg);
  return s;
}

void set_base_colour(BrushStroke& s, const cv::Vec3f& base) {
  for (int k = 0; k < 3; ++k)
    s.colour[k] =
        std::clamp(base[k] + static_cast<float>(s.d_intensity) + s.d_colour[k], 0.0f, 1.0f);
}

std::vector<Vec2> halton_points(int n, const Vec2& offset) {
  std::vector<Vec2> out;
  out.reserve(std::max(0, n));
  for (int i = 1; i <= n; ++i) {
    double x = radical_inverse(i, 2) + offset.x, y = radical_inverse(i, 3) + offset.y;
    out.push_back({x - std::floor(x), y - std::floor(y)});
  }
  return out;
}

Polyline trace_spine(const Vec2& centre, double length, const FlowGrid& field,
                     const cv::Mat& labels, int region, const cv::Mat& cleaned,
                     const StrokeStyle& st, double angle_deg) {
  INKFLOW_CHECK(labels.type() == CV_32SC1 && cleaned.type() == CV_32FC1 &&
                labels.size() == cleaned.size());
  Vec2 d0 = field.sample(centre);
  d0 = norm(d0) > 1e-9 ? normalized(d0) : Vec2{1, 0};
  if (!st.curved) d0 = rotate_deg(d0, angle_deg);
  const double step = 0.5 * std::min(field.cell_width(), field.cell_height());
  auto walk = [&](double sign) {
    Polyline pts;
    Vec2 p = centre, prev = d0 * sign;
    float prev_v = at_float(cleaned, centre);
    bool rising = false;
    for (double travelled = 0; travelled + 1e-9 < 0.5 * length; travelled += step) {
      Vec2 d = prev;
      if (st.curved) {
        d = field.sample(p);
        if (norm(d) < 1e-9) break;
        d = normalized(d);
        if (dot(d, prev) < 0) d = d * -1.0;  // the field is an orientation: keep going on
      }
      auto inside = [&](const Vec2& q) {
        return q.x >= 0 && q.y >= 0 && q.x < labels.cols && q.y < labels.rows &&
               labels.at<int>(static_cast<int>(q.y), static_cast<int>(q.x)) == region;
      };
      const double h = std::min(step, 0.5 * length - travelled);
      const Vec2 q = p + h * d;
      if (!inside(q)) {
        // Up to the region's border: the furthest of a half and a quarter step.
        for (double f : {0.5, 0.25})
          if (inside(p + f * h * d)) {
            pts.push_back(p + f * h * d);
            break;
          }
        break;
      }
      const float v = at_float(cleaned, q);
      if (st.clip == "edge") {
        if (v > prev_v + 1e-4f)
          rising = true;
        else if (rising && v < prev_v - 1e-4f)
          break;  // past an edge's crest
      } else if (st.clip == "threshold" && v > st.clip_threshold) {
        break;
      }
      pts.push_back(q);
      prev_v = v, prev = d, p = q;
    }
    return pts;
  };
  const Polyline fwd = walk(1.0), back = walk(-1.0);
  Polyline spine(back.rbegin(), back.rend());
  spine.push_back(centre);
  spine.insert(spine.end(), fwd.begin(), fwd.end());
  return spine;
}

std::vector<BrushStroke> place_strokes(const cv::Mat& image, const cv::Mat& labels, int region,
                                       const FlowGrid& field, const cv::Mat& cleaned,
                                       const StrokeStyle& st, std::uint64_t seed) {
  INKFLOW_CHECK(image.type() == CV_8UC3 && labels.size() == image.size());
  std::vector<BrushStroke> out;
  const cv::Rect box = cv::boundingRect(labels == region);
  if (box.area() == 0) return out;
  RandomStream rng(stream_key(seed, 0x7374726bULL /* "strk" */, region));
  const Vec2 offset{rng.uniform(), rng.uniform()};
  const int n = static_cast<int>(std::ceil(box.area() / (st.spacing * st.spacing)));
  for (const Vec2& h : halton_points(n, offset)) {
    const Vec2 c{box.x + h.x * box.width, box.y + h.y * box.height};
    if (labels.at<int>(static_cast<int>(c.y), static_cast<int>(c.x)) != region) continue;
    BrushStroke s = draw_stroke(c, region, st, rng);
    set_base_colour(s, image_colour(image, c));
    s.spine = trace_spine(c, s.length, field, labels, region, cleaned, st, s.d_angle);
    out.push_back(std::move(s));
  }
  return out;
}

void stroke_strip(const Polyline& sp, double width, const Vec2& centre, std::vector<Vec2>& out) {
  out.clear();
  if (sp.size() < 2) {
    // A stroke clipped to its centre: a square dab.
    const Vec2 c = sp.empty() ? centre : sp[0], h{0.5 * width, 0}, v{0, 0.5 * width};
    out = {c - h - v, c - h + v, c + h - v, c + h + v};
    return;
  }
  for (std::size_t k = 0; k < sp.size(); ++k) {
    const Vec2 a = sp[k > 0 ? k - 1 : 0], b = sp[std::min(k + 1, sp.size() - 1)];
    const Vec2 t = norm(b - a) > 1e-9 ? normalized(b - a) : Vec2{1, 0};
    const Vec2 n = perp(t) * (0.5 * width);
    out.push_back(sp[k] + n);
    out.push_back(sp[k] - n);
  }
}

std::vector<Vec2> stroke_strip(const BrushStroke& s) {
  std::vector<Vec2> out;
  stroke_strip(s.spine, s.width, s.centre, out);
  return out;
}

}  // namespace inkflow
