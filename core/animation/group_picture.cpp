#include "core/animation/group_picture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/animation/snake_advection.h"
#include "core/error.h"

namespace inkflow {

namespace {
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
double font_scale(const cv::Size& picture) {
  return std::clamp(picture.height / 900.0, 0.45, 1.2);
}
}  // namespace

std::vector<GroupLabel> group_labels(const std::vector<SkeletalStroke>& strokes,
                                     const PatternGroups& groups, const cv::Size& picture,
                                     double scale) {
  const double fs = font_scale(picture);
  const int pad = 3;
  std::vector<GroupLabel> out;
  for (std::size_t g = 0; g < groups.groups.size(); ++g) {
    const int main = groups.groups[g].main;
    if (main < 0 || main >= static_cast<int>(strokes.size())) continue;
    const Polyline path = strokes[main].flow_path.sample(24);
    if (path.empty()) continue;
    int base = 0;
    const cv::Size text = cv::getTextSize(std::to_string(g), kFont, fs, 1, &base);
    const cv::Size size(text.width + 2 * pad, text.height + base + 2 * pad);
    // Candidates: the path's middle, then along it, then across it.
    std::vector<cv::Point> centres;
    for (double f : {0.5, 0.35, 0.65, 0.2, 0.8, 0.05, 0.95}) {
      const Vec2 p =
          path[std::min(path.size() - 1, static_cast<std::size_t>(f * (path.size() - 1)))];
      centres.emplace_back(static_cast<int>(std::lround(p.x * scale)),
                           static_cast<int>(std::lround(p.y * scale)));
    }
    const std::size_t along = centres.size();
    for (std::size_t k = 0; k < along; ++k)
      for (int dy : {-1, 1, -2, 2}) centres.push_back(centres[k] + cv::Point(0, dy * size.height));
    GroupLabel best{static_cast<int>(g), {}};
    bool placed = false;
    for (const cv::Point& c : centres) {
      cv::Rect r(c.x - size.width / 2, c.y - size.height / 2, size.width, size.height);
      r.x = std::clamp(r.x, 0, std::max(0, picture.width - r.width));
      r.y = std::clamp(r.y, 0, std::max(0, picture.height - r.height));
      if (!placed) best.box = r;  // the fallback: the first candidate
      bool clear = true;
      for (const auto& o : out) clear = clear && (r & o.box).area() == 0;
      if (clear) {
        best.box = r;
        placed = true;
        break;
      }
    }
    out.push_back(best);
  }
  return out;
}

cv::Mat render_group_picture(const cv::Mat& painting, const std::vector<SkeletalStroke>& strokes,
                             const PatternGroups& groups, const FlowGrid& field, double scale) {
  INKFLOW_CHECK(scale > 0);
  cv::Mat out;
  cv::resize(painting, out, cv::Size(), scale, scale, cv::INTER_AREA);
  out = out * 0.55 + cv::Scalar(255, 255, 255) * 0.45;
  auto px = [&](const Vec2& p) {
    return cv::Point(static_cast<int>(std::lround(p.x * scale * 4)),
                     static_cast<int>(std::lround(p.y * scale * 4)));
  };
  auto draw = [&](int k, const cv::Scalar& colour, int thickness) {
    const Polyline path = orient_downstream(strokes[k].flow_path.sample(24), field);
    std::vector<cv::Point> pts;
    for (const auto& p : path) pts.push_back(px(p));
    cv::polylines(out, pts, false, colour, thickness, cv::LINE_AA, 2);
    if (pts.size() >= 2)
      cv::arrowedLine(out, pts[pts.size() - 2], pts.back(), colour, thickness, cv::LINE_AA, 2, 4.0);
  };
  for (std::size_t g = 0; g < groups.groups.size(); ++g) {
    // Distinct hues round the colour wheel.
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((g * 47) % 180, 220, 200)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    const cv::Scalar colour(c[0], c[1], c[2]);
    for (int k : groups.groups[g].decoration) draw(k, colour, 1);
    for (int k : groups.groups[g].transition) draw(k, colour, 2);
    draw(groups.groups[g].main, colour, 4);
  }
  for (const auto& c : groups.circulating)
    for (int k : c.strokes)
      draw(k, c.ripples ? cv::Scalar(230, 220, 40) : cv::Scalar(255, 255, 255), 3);
  // Every group's id, black on a white box edged in the group's colour.
  const double fs = font_scale(out.size());
  for (const GroupLabel& l : group_labels(strokes, groups, out.size(), scale)) {
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((l.group * 47) % 180, 220, 200)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    cv::rectangle(out, l.box, cv::Scalar(255, 255, 255), cv::FILLED);
    cv::rectangle(out, l.box, cv::Scalar(c[0], c[1], c[2]), 2);
    int base = 0;
    const std::string id = std::to_string(l.group);
    const cv::Size text = cv::getTextSize(id, kFont, fs, 1, &base);
    cv::putText(
        out, id,
        {l.box.x + (l.box.width - text.width) / 2, l.box.y + (l.box.height + text.height) / 2 - 1},
        kFont, fs, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace inkflow
