#include "stroke_extraction/ink_masses.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {

namespace {

/// Distance (pixels) from every pixel to the nearest pixel outside the domain
/// or outside the image.
cv::Mat distance_to_domain_edge(const cv::Mat& domain, cv::Size size) {
  cv::Mat inside = domain.empty() ? cv::Mat(size, CV_8U, cv::Scalar(255)) : (domain > 0);
  cv::Mat padded;
  cv::copyMakeBorder(inside, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat d;
  cv::distanceTransform(padded, d, cv::DIST_L2, cv::DIST_MASK_5);
  return d(cv::Rect(1, 1, size.width, size.height)).clone();
}

}  // namespace

InkMasses find_ink_masses(const cv::Mat& ink_mask, const InkMassOptions& o, const cv::Mat& domain,
                          const cv::Mat& density) {
  INKFLOW_CHECK_EQ(ink_mask.type(), CV_8U);
  INKFLOW_CHECK(domain.empty() || domain.size() == ink_mask.size());
  INKFLOW_CHECK(density.empty() || (density.type() == CV_32F && density.size() == ink_mask.size()));
  InkMasses out;
  const cv::Mat to_edge = distance_to_domain_edge(domain, ink_mask.size());
  cv::Mat dist;
  cv::distanceTransform(ink_mask, dist, cv::DIST_L2, cv::DIST_MASK_5);
  const double r = o.max_stroke_width / 2.0;
  const cv::Mat core = dist > r;
  // Opening = dilate the core by r (only inside the ink).
  cv::Mat not_core, to_core;
  cv::bitwise_not(core, not_core);
  cv::distanceTransform(not_core, to_core, cv::DIST_L2, cv::DIST_MASK_5);
  cv::Mat opened = (to_core <= r + 0.5) & ink_mask;
  cv::Mat labels, stats, cents;
  const int n = cv::connectedComponentsWithStats(opened, labels, stats, cents, 8, CV_32S);
  out.mass_mask = cv::Mat::zeros(ink_mask.size(), CV_8U);
  cv::Mat removed = cv::Mat::zeros(ink_mask.size(), CV_8U);  // untrimmed masses
  int next_id = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < o.min_mass_area) continue;
    cv::Mat comp = labels == i;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(comp, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) continue;
    if (o.wash_elongation > 0) {
      std::vector<cv::Point> all;
      for (const auto& c : contours) all.insert(all.end(), c.begin(), c.end());
      const cv::RotatedRect box = cv::minAreaRect(all);
      const double length = std::max(box.size.width, box.size.height);
      const double thickness = stats.at<int>(i, cv::CC_STAT_AREA) / std::max(length, 1.0);
      double nearest_edge = 0;
      cv::minMaxLoc(to_edge, &nearest_edge, nullptr, nullptr, nullptr, comp);
      if (length >= o.wash_elongation * thickness && thickness <= o.max_wash_width &&
          nearest_edge > o.max_stroke_width / 2.0 + 2.0) {
        // The band with its tapering ends (ink within r of the thick core).
        cv::Mat grown_band;
        cv::dilate(
            comp, grown_band,
            cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * static_cast<int>(r) + 1,
                                                                  2 * static_cast<int>(r) + 1)));
        out.wash_bands.push_back(grown_band & ink_mask);
        continue;
      }
    }
    removed |= comp;
    cv::Rect bounds(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                    stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    int area = stats.at<int>(i, cv::CC_STAT_AREA);
    // The outline at the ink's half-density edge: the segmentation's
    // low threshold takes the ink's soft fringe in, a pixel or two beyond
    // where the rock's ink covers half the paper.
    if (!density.empty() && o.edge_fraction > 0) {
      // (Within the mass's box and a 3-px margin, so that a big scan with many
      // masses is not swept once per mass.)
      const cv::Rect roi =
          cv::Rect(bounds.x - 3, bounds.y - 3, bounds.width + 6, bounds.height + 6) &
          cv::Rect(0, 0, comp.cols, comp.rows);
      const cv::Mat c = comp(roi), dn = density(roi);
      std::vector<float> ds;
      for (int y = 0; y < c.rows; ++y)
        for (int x = 0; x < c.cols; ++x)
          if (c.at<uchar>(y, x)) ds.push_back(dn.at<float>(y, x));
      std::nth_element(ds.begin(), ds.begin() + ds.size() / 2, ds.end());
      const double edge = o.edge_fraction * ds[ds.size() / 2];
      cv::Mat inner;
      cv::erode(c, inner, cv::Mat(), {-1, -1}, 2);
      const cv::Mat trimmed = inner | (c & (dn >= edge));
      std::vector<std::vector<cv::Point>> tc;
      cv::findContours(trimmed.clone(), tc, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
      if (!tc.empty()) {
        comp.setTo(0);
        trimmed.copyTo(comp(roi));
        contours = std::move(tc);
        const cv::Rect tb = cv::boundingRect(trimmed);
        bounds = {tb.x + roi.x, tb.y + roi.y, tb.width, tb.height};
        area = cv::countNonZero(trimmed);
      }
    }
    out.mass_mask |= comp;
    std::size_t best = 0;
    for (std::size_t k = 1; k < contours.size(); ++k)
      if (contours[k].size() > contours[best].size()) best = k;
    std::vector<cv::Point> approx;
    cv::approxPolyDP(contours[best], approx, 1.0, true);
    InkMass m;
    m.id = next_id++;
    for (const auto& p : approx)
      m.outline.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
    m.area = area;
    double maxd = 0;
    cv::minMaxLoc(dist, nullptr, &maxd, nullptr, nullptr, comp);
    m.max_width = 2.0 * maxd;
    m.bounds = {bounds.x, bounds.y, bounds.width, bounds.height};
    out.masses.push_back(std::move(m));
  }
  cv::Mat grown;
  if (o.margin > 0) {
    cv::dilate(
        removed, grown,
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * o.margin + 1, 2 * o.margin + 1)));
  } else {
    grown = removed;
  }
  out.stroke_mask = ink_mask & ~grown;
  for (const auto& band : out.wash_bands) {
    cv::Mat g = band;
    if (o.margin > 0)
      cv::dilate(band, g,
                 cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                           cv::Size(2 * o.margin + 1, 2 * o.margin + 1)));
    out.stroke_mask &= ~g;
  }
  return out;
}

}  // namespace inkflow
