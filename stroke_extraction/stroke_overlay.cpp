#include "stroke_extraction/stroke_overlay.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace inkflow {
namespace {
cv::Scalar stroke_colour(int id) {
  // Golden-angle hues, saturated and dark enough to read on paper.
  const double h = std::fmod(id * 137.50776, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(h / 2.0, 230, 200)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}
std::vector<cv::Point> pts(const Polyline& line, double scale) {
  std::vector<cv::Point> out;
  for (const auto& p : line)
    out.emplace_back(cvRound(((p.x + 0.5) * scale - 0.5) * 16),
                     cvRound(((p.y + 0.5) * scale - 0.5) * 16));
  return out;
}
}  // namespace

cv::Mat render_stroke_overlay(const cv::Mat& painting, const StrokeSet& set,
                              const OverlayOptions& o) {
  cv::Mat base;
  if (o.scale != 1.0) {
    cv::resize(painting, base, cv::Size(), o.scale, o.scale, cv::INTER_AREA);
  } else {
    base = painting.clone();
  }
  cv::Mat out;
  cv::addWeighted(base, 0.45, cv::Mat(base.size(), base.type(), cv::Scalar(255, 255, 255)), 0.55, 0,
                  out);
  const int shift = 4;  // 1/16 pixel precision
  for (const auto& ob : set.obstacles) {
    std::vector<std::vector<cv::Point>> poly{pts(ob.outline, o.scale)};
    cv::Mat layer = out.clone();
    cv::fillPoly(layer, poly, cv::Scalar(200, 120, 40), cv::LINE_AA, shift);
    cv::addWeighted(layer, 0.35, out, 0.65, 0, out);
    cv::polylines(out, poly, true, cv::Scalar(160, 60, 0), 2, cv::LINE_AA, shift);
  }
  for (const auto& r : set.regions)
    cv::rectangle(out,
                  cv::Rect(cvRound(r.x * o.scale), cvRound(r.y * o.scale),
                           cvRound(r.width * o.scale), cvRound(r.height * o.scale)),
                  cv::Scalar(0, 160, 0), 1, cv::LINE_AA);
  for (const auto& p : set.polygons)
    cv::polylines(out, std::vector<std::vector<cv::Point>>{pts(p, o.scale)}, true,
                  cv::Scalar(0, 160, 0), 1, cv::LINE_AA, shift);
  for (const auto& s : set.strokes) {
    const cv::Scalar col = stroke_colour(s.id);
    const auto sk = pts(s.skeleton, o.scale);
    for (std::size_t i = 0; i + 1 < sk.size(); ++i) {
      const int th = std::max(1, cvRound(0.5 * s.width[i] * o.scale));
      cv::line(out, sk[i], sk[i + 1], col, th, cv::LINE_AA, shift);
    }
    if (o.draw_flow_paths) {
      const auto fp = pts(s.flow_path.sample(24), o.scale);
      cv::polylines(out, std::vector<std::vector<cv::Point>>{fp}, false, cv::Scalar(0, 0, 220), 1,
                    cv::LINE_AA, shift);
    }
    if (o.draw_connection_points) {
      for (int k : s.connection_points)
        cv::circle(out, sk[k], 2 * 16, cv::Scalar(40, 40, 40), 1, cv::LINE_AA, shift);
    }
  }
  return out;
}

std::string render_stroke_svg(const StrokeSet& set) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(2);
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
        "width=\""
     << set.image_width << "\" height=\"" << set.image_height << "\" viewBox=\"0 0 "
     << set.image_width << " " << set.image_height << "\">\n";
  os << "<g id=\"obstacles\" fill=\"#2878c8\" fill-opacity=\"0.35\" stroke=\"#003ca0\">\n";
  for (const auto& ob : set.obstacles) {
    os << "<polygon points=\"";
    for (const auto& p : ob.outline) os << p.x + 0.5 << "," << p.y + 0.5 << " ";
    os << "\"/>\n";
  }
  os << "</g>\n<g id=\"skeletons\" fill=\"none\" stroke=\"#202020\" stroke-linecap=\"round\">\n";
  for (const auto& s : set.strokes) {
    os << "<polyline id=\"stroke-" << s.id << "\" stroke-width=\"" << s.mean_width
       << "\" points=\"";
    for (const auto& p : s.skeleton) os << p.x + 0.5 << "," << p.y + 0.5 << " ";
    os << "\"/>\n";
  }
  os << "</g>\n<g id=\"flow-paths\" fill=\"none\" stroke=\"#dc0000\" stroke-width=\"1\">\n";
  for (const auto& s : set.strokes) {
    os << "<polyline points=\"";
    for (const auto& p : s.flow_path.sample(24)) os << p.x + 0.5 << "," << p.y + 0.5 << " ";
    os << "\"/>\n";
  }
  os << "</g>\n</svg>\n";
  return os.str();
}

}  // namespace inkflow
