#include "core/field/field_picture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/error.h"
#include "core/random_stream.h"

namespace inkflow {

namespace {
constexpr std::uint64_t kLicNoise = 0x11C;  ///< random-stream purpose
}  // namespace

cv::Mat render_field_picture(const cv::Mat& painting, const FlowGrid& f,
                             const std::vector<unsigned char>& solid,
                             const std::vector<Singularity>& singularities,
                             const std::vector<CirculatingRegion>& regions,
                             const FieldPictureOptions& o) {
  INKFLOW_CHECK(o.scale > 0);
  const int W = std::max(1, static_cast<int>(std::lround(f.region.width * o.scale)));
  const int H = std::max(1, static_cast<int>(std::lround(f.region.height * o.scale)));
  // Background: the painting's region.
  cv::Mat base(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  if (!painting.empty()) {
    const cv::Rect r(f.region.x, f.region.y, f.region.width, f.region.height);
    const cv::Rect inside = r & cv::Rect(0, 0, painting.cols, painting.rows);
    if (inside.area() > 0) {
      cv::Mat crop(r.height, r.width, CV_8UC3, cv::Scalar(255, 255, 255));
      painting(inside).copyTo(crop(inside - r.tl()));
      cv::resize(crop, base, cv::Size(W, H), 0, 0, cv::INTER_AREA);
    }
  }
  // Velocity per output pixel and the noise.
  cv::Mat vx(H, W, CV_32F), vy(H, W, CV_32F), speed(H, W, CV_32F), noise(H, W, CV_32F);
  RandomStream rng(stream_key(1, kLicNoise));  // the LIC's noise: the same picture everywhere
  float vmax = 1e-6f;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Vec2 p{f.region.x + (x + 0.5) / o.scale, f.region.y + (y + 0.5) / o.scale};
      const Vec2 v = f.sample(p);
      const double s = norm(v);
      vx.at<float>(y, x) = static_cast<float>(s > 1e-9 ? v.x / s : 0);
      vy.at<float>(y, x) = static_cast<float>(s > 1e-9 ? v.y / s : 0);
      speed.at<float>(y, x) = static_cast<float>(s);
      vmax = std::max(vmax, static_cast<float>(s));
      noise.at<float>(y, x) = static_cast<float>(rng.uniform());
    }
  cv::Mat lic(H, W, CV_32F);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double sum = noise.at<float>(y, x);
      int n = 1;
      for (int dir = -1; dir <= 1; dir += 2) {
        double px = x + 0.5, py = y + 0.5;
        for (int k = 0; k < o.lic_length; ++k) {
          const int ix = static_cast<int>(px), iy = static_cast<int>(py);
          if (ix < 0 || iy < 0 || ix >= W || iy >= H) break;
          const float dx = vx.at<float>(iy, ix), dy = vy.at<float>(iy, ix);
          if (dx == 0 && dy == 0) break;
          px += dir * dx, py += dir * dy;
          const int jx = static_cast<int>(px), jy = static_cast<int>(py);
          if (jx < 0 || jy < 0 || jx >= W || jy >= H) break;
          sum += noise.at<float>(jy, jx), ++n;
        }
      }
      lic.at<float>(y, x) = static_cast<float>(sum / n);
    }
  // Contrast-stretch the LIC texture.
  cv::Scalar mean, sd;
  cv::meanStdDev(lic, mean, sd);
  cv::Mat tex = (lic - mean[0]) / std::max(1e-6, 3.0 * sd[0]) + 0.5;
  cv::Mat speed8;
  speed.convertTo(speed8, CV_8U, 255.0 / vmax);
  cv::Mat colour;
  cv::applyColorMap(speed8, colour, cv::COLORMAP_VIRIDIS);
  cv::Mat out(H, W, CV_8UC3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float t = std::clamp(tex.at<float>(y, x), 0.f, 1.f);
      const cv::Vec3b c = colour.at<cv::Vec3b>(y, x), b = base.at<cv::Vec3b>(y, x);
      cv::Vec3b& q = out.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k)
        q[k] = cv::saturate_cast<uchar>((1 - o.painting_weight) * c[k] * (0.35 + 0.9 * t) +
                                        o.painting_weight * b[k]);
    }
  // Obstacles: shaded grey with the painting showing through.
  if (!solid.empty()) {
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const Vec2 g =
            f.to_grid({f.region.x + (x + 0.5) / o.scale, f.region.y + (y + 0.5) / o.scale});
        const int i = std::clamp(static_cast<int>(std::lround(g.x)), 0, f.nx - 1);
        const int j = std::clamp(static_cast<int>(std::lround(g.y)), 0, f.ny - 1);
        if (!solid[f.index(i, j)]) continue;
        cv::Vec3b& q = out.at<cv::Vec3b>(y, x);
        const cv::Vec3b b = base.at<cv::Vec3b>(y, x);
        const bool hatch = ((x + y) / 6) % 2 == 0;
        for (int k = 0; k < 3; ++k) q[k] = cv::saturate_cast<uchar>(0.5 * b[k] + (hatch ? 40 : 70));
      }
  }
  auto to_px = [&](const Vec2& p) {
    return cv::Point(static_cast<int>(std::lround((p.x - f.region.x) * o.scale)),
                     static_cast<int>(std::lround((p.y - f.region.y) * o.scale)));
  };
  // Direction arrows.
  if (o.arrow_spacing > 0) {
    for (int y = o.arrow_spacing / 2; y < H; y += o.arrow_spacing)
      for (int x = o.arrow_spacing / 2; x < W; x += o.arrow_spacing) {
        const float dx = vx.at<float>(y, x), dy = vy.at<float>(y, x);
        if (dx == 0 && dy == 0) continue;
        const double len = 0.35 * o.arrow_spacing * (0.4 + 0.6 * speed.at<float>(y, x) / vmax);
        const cv::Point a(x - static_cast<int>(dx * len / 2), y - static_cast<int>(dy * len / 2));
        const cv::Point b(x + static_cast<int>(dx * len / 2), y + static_cast<int>(dy * len / 2));
        cv::arrowedLine(out, a, b, cv::Scalar(255, 255, 255), 3, cv::LINE_AA, 0, 0.35);
        cv::arrowedLine(out, a, b, cv::Scalar(30, 30, 30), 1, cv::LINE_AA, 0, 0.35);
      }
  }
  for (const auto& r : regions)
    cv::circle(out, to_px(r.centre), static_cast<int>(r.radius * o.scale),
               cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  for (const auto& s : singularities) {
    const cv::Point c = to_px(s.position);
    const cv::Scalar red(40, 40, 230), yellow(40, 220, 250);
    switch (s.kind) {
      case SingularityKind::kCentre:
        cv::circle(out, c, 9, red, 2, cv::LINE_AA);
        break;
      case SingularityKind::kFocus:
        cv::circle(out, c, 9, red, 2, cv::LINE_AA);
        cv::circle(out, c, 2, red, cv::FILLED, cv::LINE_AA);
        break;
      case SingularityKind::kNode:
        cv::rectangle(out, c - cv::Point(8, 8), c + cv::Point(8, 8), yellow, 2, cv::LINE_AA);
        break;
      case SingularityKind::kSaddle:
        cv::line(out, c - cv::Point(8, 8), c + cv::Point(8, 8), yellow, 2, cv::LINE_AA);
        cv::line(out, c - cv::Point(8, -8), c + cv::Point(8, -8), yellow, 2, cv::LINE_AA);
        break;
    }
  }
  return out;
}

}  // namespace inkflow
