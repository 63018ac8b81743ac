#include "stroke_extraction/ink_masses.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/padded_box.h"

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

/// Blob i's bounding box (connectedComponentsWithStats row) with pad pixels
/// round it, within size.
cv::Rect blob_box(const cv::Mat& stats, int i, int pad, cv::Size size) {
  return cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT) - pad, stats.at<int>(i, cv::CC_STAT_TOP) - pad,
                  stats.at<int>(i, cv::CC_STAT_WIDTH) + 2 * pad,
                  stats.at<int>(i, cv::CC_STAT_HEIGHT) + 2 * pad) &
         cv::Rect(0, 0, size.width, size.height);
}

/// mask dilated by a disc of radius r (truncated to whole pixels).
cv::Mat grown_by(const cv::Mat& mask, double r) {
  const int k = 2 * static_cast<int>(r) + 1;
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  return out;
}

/// Long side of a point set's minimum-area rectangle and its direction.
struct Axis {
  double length = 0;
  double tx = 1, ty = 0;  ///< unit vector along the long side
};

Axis long_axis(const std::vector<cv::Point>& points) {
  const cv::RotatedRect box = cv::minAreaRect(points);
  const bool wide = box.size.width >= box.size.height;
  const double a = (wide ? box.angle : box.angle + 90.0) * CV_PI / 180.0;
  return {std::max(box.size.width, box.size.height), std::cos(a), std::sin(a)};
}

std::vector<cv::Point> outline_points(const cv::Mat& comp, cv::Point offset = {}) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(comp, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, offset);
  std::vector<cv::Point> all;
  for (const auto& c : contours) all.insert(all.end(), c.begin(), c.end());
  return all;
}

/// Streak of a blob: (G_across - G_along) / (G_across + G_along), the
/// density gradient's energy across and along the axis (tx, ty) over the
/// blob's interior (eroded by 8 / 3 gradient_sigma, 4 px at the default, clear
/// of its own outline's edge), after a Gaussian of gradient_sigma.
/// comp: the blob's mask over roi of density.
double streak(const cv::Mat& comp, const cv::Rect& roi, const cv::Mat& density, double tx,
              double ty, double gradient_sigma) {
  cv::Mat blurred, gx, gy, inner;
  cv::GaussianBlur(density(roi), blurred, cv::Size(), gradient_sigma);
  cv::Sobel(blurred, gx, CV_32F, 1, 0);
  cv::Sobel(blurred, gy, CV_32F, 0, 1);
  const int inset = std::max(1, static_cast<int>(std::lround(gradient_sigma * 8.0 / 3.0)));
  cv::erode(comp, inner, cv::Mat(), {-1, -1}, inset);
  double along = 0, across = 0;
  for (int y = 0; y < inner.rows; ++y)
    for (int x = 0; x < inner.cols; ++x) {
      if (!inner.at<uchar>(y, x)) continue;
      const double u = gx.at<float>(y, x), w = gy.at<float>(y, x);
      const double gt = u * tx + w * ty, gn = -u * ty + w * tx;
      along += gt * gt;
      across += gn * gn;
    }
  return along + across > 0 ? (across - along) / (across + along) : 0.0;
}

/// Which thick blobs (labels 1..n-1) are broad wash strokes: 0 = a mass,
/// otherwise the band (a group id) the blob belongs to.
std::vector<int> wash_groups(const cv::Mat& labels, const cv::Mat& stats, int n,
                             const cv::Mat& ink_mask, const cv::Mat& to_edge,
                             const cv::Mat& density, const InkMassOptions& o) {
  std::vector<int> group(n, 0);
  if (o.wash_elongation <= 0 && (o.min_streak <= 0 || density.empty())) return group;
  const double r = o.max_stroke_width / 2.0;
  std::vector<bool> plain(n, false), streaky(n, false);
  std::vector<std::vector<cv::Point>> outlines(n);
  std::vector<cv::Rect> boxes(n);
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < o.min_mass_area) continue;
    // (Within the blob's box and a margin: a big scan has many blobs.)
    const cv::Rect roi = blob_box(stats, i, 6, labels.size());
    const cv::Mat comp = labels(roi) == i;
    double nearest_edge = 0;
    cv::minMaxLoc(to_edge(roi), &nearest_edge, nullptr, nullptr, nullptr, comp);
    if (nearest_edge <= 2.0) continue;  // a bank: it runs off the region
    outlines[i] = outline_points(comp, roi.tl());
    if (outlines[i].empty()) continue;
    const Axis axis = long_axis(outlines[i]);
    const double thickness = area / std::max(axis.length, 1.0);
    if (thickness > o.max_wash_width) continue;
    plain[i] = o.wash_elongation > 0 && axis.length >= o.wash_elongation * thickness;
    if (o.min_streak > 0 && !density.empty())
      streaky[i] = streak(comp, roi, density, axis.tx, axis.ty, o.gradient_sigma) >= o.min_streak;
    if (streaky[i]) boxes[i] = roi;
  }
  int next = 1;
  // Streaky blobs within r of each other form one band when, together, they
  // are streak_elongation times longer than thick.
  cv::Rect span;  // round all streaky blobs, with room to join them
  for (int i = 1; i < n; ++i)
    if (streaky[i]) span = span.empty() ? boxes[i] : span | boxes[i];
  if (!span.empty()) {
    // Joined when the ink between them lies within r of them (a neck up to
    // 2 r long).
    const int k = static_cast<int>(std::ceil(r));
    span = cv::Rect(span.x - k, span.y - k, span.width + 2 * k, span.height + 2 * k) &
           cv::Rect(0, 0, labels.cols, labels.rows);
    cv::Mat streaks = cv::Mat::zeros(span.size(), CV_8U);
    for (int i = 1; i < n; ++i)
      if (streaky[i]) {
        const cv::Rect b = boxes[i] - span.tl();
        streaks(b).setTo(255, labels(boxes[i]) == i);
      }
    cv::Mat near, near_labels;
    cv::dilate(streaks, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * k + 1, 2 * k + 1}));
    near = (near & ink_mask(span)) | streaks;
    const int groups = cv::connectedComponents(near, near_labels, 8, CV_32S);
    std::vector<std::vector<int>> members(groups);
    for (int i = 1; i < n; ++i) {
      if (!streaky[i]) continue;
      const cv::Point p = outlines[i].front() - span.tl();
      members[near_labels.at<int>(p)].push_back(i);
    }
    for (int g = 1; g < groups; ++g) {
      if (members[g].empty()) continue;
      std::vector<cv::Point> all;
      double area = 0;
      for (int i : members[g]) {
        all.insert(all.end(), outlines[i].begin(), outlines[i].end());
        area += stats.at<int>(i, cv::CC_STAT_AREA);
      }
      const Axis axis = long_axis(all);
      const double thickness = area / std::max(axis.length, 1.0);
      if (axis.length < o.streak_elongation * thickness || thickness > o.max_wash_width) continue;
      for (int i : members[g]) group[i] = next;
      ++next;
    }
  }
  for (int i = 1; i < n; ++i)
    if (plain[i] && group[i] == 0) group[i] = next++;
  return group;
}

/// The wash bands painted against a mass (a lake's bands laid along a rock's
/// foot, joined to it by their ink): the parts of the blob comp (a mask over
/// roi of density) where the density streaks along one direction, i.e. the
/// structure tensor (Gaussian max_stroke_width / 2) is at least peel_streak
/// coherent at each pixel and over the whole piece, each piece at least
/// min_mass_area, streak_elongation times longer than thick along its lines
/// (within 20 deg), clear of the region's edge and with open paper along it
/// (at least peel_paper of the ring max_stroke_width / 2 + 2 px round it:
/// not a stratum inside the rock). Empty when too little mass would remain
/// (less than min_mass_area or a quarter of the blob).
std::vector<cv::Mat> peel_bands(const cv::Mat& comp, const cv::Rect& roi, const cv::Mat& density,
                                const cv::Mat& ink_mask, const cv::Mat& to_edge,
                                const InkMassOptions& o) {
  std::vector<cv::Mat> out;
  cv::Mat blurred, gx, gy;
  cv::GaussianBlur(density(roi), blurred, cv::Size(), o.gradient_sigma);
  cv::Sobel(blurred, gx, CV_32F, 1, 0);
  cv::Sobel(blurred, gy, CV_32F, 0, 1);
  // The structure tensor at each pixel (over about a band's thickness) and
  // its coherence: the streak along the pixel's own line direction.
  cv::Mat jxx = gx.mul(gx), jxy = gx.mul(gy), jyy = gy.mul(gy);
  const double sigma = o.max_stroke_width / 2.0;
  cv::GaussianBlur(jxx, jxx, cv::Size(), sigma);
  cv::GaussianBlur(jxy, jxy, cv::Size(), sigma);
  cv::GaussianBlur(jyy, jyy, cv::Size(), sigma);
  cv::Mat diff = jxx - jyy, root, coherence;
  cv::sqrt(diff.mul(diff) + 4 * jxy.mul(jxy), root);
  cv::divide(root, jxx + jyy + 1e-6, coherence);
  cv::Mat streaky = comp & (coherence >= o.peel_streak);
  const int k = std::max(1, static_cast<int>(std::lround(o.max_stroke_width / 4.0)));
  cv::morphologyEx(streaky, streaky, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * k + 1, 2 * k + 1}));
  const int area = cv::countNonZero(comp);
  const int rest = area - cv::countNonZero(streaky);
  if (rest < o.min_mass_area || rest < 0.25 * area) return out;
  cv::Mat labels, stats, cents;
  const int n = cv::connectedComponentsWithStats(streaky, labels, stats, cents, 8, CV_32S);
  // Each piece is looked at within its box and the ring's room round it (a
  // big rock holds hundreds of pieces: a sweep of the blob's box each was
  // most of a fine scan's extraction).
  const int g = static_cast<int>(std::ceil(o.max_stroke_width / 2.0)) + 2;
  const cv::Mat edge = to_edge(roi);
  for (int i = 1; i < n; ++i) {
    const int a = stats.at<int>(i, cv::CC_STAT_AREA);
    if (a < o.min_mass_area) continue;
    const cv::Rect pb = blob_box(stats, i, g + 1, labels.size());
    const cv::Mat band = labels(pb) == i;
    double nearest_edge = 0;
    cv::minMaxLoc(edge(pb), &nearest_edge, nullptr, nullptr, nullptr, band);
    if (nearest_edge <= 2.0) continue;  // a bank's own edge
    // Laid along the mass, not through it: open paper lies along the piece
    // (beyond its soft fringe), not ink all round (a rock's own stratum).
    {
      const cv::Mat ring = grown_by(band, g) & ~band & (edge(pb) > 0);
      const int around = cv::countNonZero(ring);
      const int paper = cv::countNonZero(ring & (ink_mask(roi)(pb) == 0));
      if (around == 0 || paper < o.peel_paper * around) continue;
    }
    // One direction over the whole piece: its summed tensor is coherent too.
    cv::Mat w;
    band.convertTo(w, CV_32F, 1.0 / 255);
    const double sxx = cv::sum(jxx(pb).mul(w))[0], sxy = cv::sum(jxy(pb).mul(w))[0],
                 syy = cv::sum(jyy(pb).mul(w))[0];
    const double c = std::sqrt((sxx - syy) * (sxx - syy) + 4 * sxy * sxy) / (sxx + syy + 1e-9);
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);  // across the lines
    const double tx = -std::sin(theta), ty = std::cos(theta);   // along them
    const std::vector<cv::Point> pts = outline_points(band, pb.tl());
    if (pts.empty()) continue;
    const Axis axis = long_axis(pts);
    const double thickness = a / std::max(axis.length, 1.0);
    if (c < o.peel_streak) continue;
    if (std::abs(axis.tx * tx + axis.ty * ty) < std::cos(CV_PI / 9)) continue;  // 20 deg
    if (axis.length < o.streak_elongation * thickness || thickness > o.max_wash_width) continue;
    cv::Mat whole = cv::Mat::zeros(labels.size(), CV_8U);
    band.copyTo(whole(pb));
    out.push_back(whole);
  }
  return out;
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
  const std::vector<int> wash = wash_groups(labels, stats, n, ink_mask, to_edge, density, o);
  std::vector<bool> band_made(n, false);
  // Each band's box in band_boxes, grown by the margin below. Every mask of
  // a blob is made within its box and enough room for the dilations that
  // follow (a big scan has hundreds of blobs: one sweep of the image each
  // was most of the extraction's time).
  std::vector<cv::Rect> band_boxes;
  const cv::Rect image(0, 0, ink_mask.cols, ink_mask.rows);
  const int grow = static_cast<int>(r) + 1;
  auto padded = [&](const cv::Rect& b, int pad) { return padded_box(b, pad, image.size()); };
  /// A full-size band from its mask over box, and its box.
  auto add_band = [&](const cv::Mat& band, const cv::Rect& box) {
    cv::Mat full = cv::Mat::zeros(ink_mask.size(), CV_8U);
    band.copyTo(full(box));
    out.wash_bands.push_back(full);
    band_boxes.push_back(box);
  };
  int next_id = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < o.min_mass_area) continue;
    if (wash[i] > 0) {
      if (band_made[wash[i]]) continue;
      band_made[wash[i]] = true;
      // The band (all its blobs) with its tapering ends: ink within r of the
      // thick core.
      cv::Rect box = blob_box(stats, i, 0, labels.size());
      for (int j = i + 1; j < n; ++j)
        if (wash[j] == wash[i]) box |= blob_box(stats, j, 0, labels.size());
      box = padded(box, grow);
      cv::Mat band = cv::Mat::zeros(box.size(), CV_8U);
      for (int j = i; j < n; ++j)
        if (wash[j] == wash[i]) band.setTo(255, labels(box) == j);
      add_band(grown_by(band, r) & ink_mask(box), box);
      continue;
    }
    // The blob over box (its own box and room for the peeled bands' growth
    // and the outline's trim).
    const cv::Rect box = blob_box(stats, i, std::max(6, grow), labels.size());
    cv::Mat comp = labels(box) == i;
    // Wash bands laid against the mass leave it.
    if (o.peel_streak > 0 && !density.empty()) {
      const cv::Rect roi = blob_box(stats, i, 6, labels.size());
      const cv::Rect in_box = roi - box.tl();
      const std::vector<cv::Mat> bands =
          peel_bands(comp(in_box), roi, density, ink_mask, to_edge, o);
      for (const cv::Mat& b : bands) comp(in_box).setTo(0, b);  // all bands leave it first
      for (const cv::Mat& b : bands) {
        const cv::Rect bb = padded(roi, grow);
        cv::Mat band = cv::Mat::zeros(bb.size(), CV_8U);
        b.copyTo(band(roi - bb.tl()), b);
        // (comp is zero outside box.)
        cv::Mat off_comp(bb.size(), CV_8U, cv::Scalar(255));
        const cv::Rect common = bb & box;
        cv::Mat(~comp(common - box.tl())).copyTo(off_comp(common - bb.tl()));
        add_band(grown_by(band, r) & ink_mask(bb) & off_comp, bb);
      }
      if (!bands.empty()) {
        // What is left of the mass: its largest piece, when big enough.
        cv::Mat pl, ps, pc;
        const int pn = cv::connectedComponentsWithStats(comp, pl, ps, pc, 8, CV_32S);
        int best = 0;
        for (int q = 1; q < pn; ++q)
          if (best == 0 || ps.at<int>(q, cv::CC_STAT_AREA) > ps.at<int>(best, cv::CC_STAT_AREA))
            best = q;
        comp = best > 0 && ps.at<int>(best, cv::CC_STAT_AREA) >= o.min_mass_area
                   ? cv::Mat(pl == best)
                   : cv::Mat::zeros(box.size(), CV_8U);
        if (cv::countNonZero(comp) == 0) continue;  // smaller pieces stay stroke ink
      }
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(comp.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, box.tl());
    if (contours.empty()) continue;
    removed(box) |= comp;
    cv::Rect bounds(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                    stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    int area = stats.at<int>(i, cv::CC_STAT_AREA);
    // The outline at the ink's half-density edge: the segmentation's
    // low threshold takes the ink's soft fringe in, a pixel or two beyond
    // where the rock's ink covers half the paper.
    if (!density.empty() && o.edge_fraction > 0) {
      // (Within the mass's box and a 3-px margin, so that a big scan with many
      // masses is not swept once per mass.)
      const cv::Rect roi = padded(bounds, 3);
      const cv::Mat c = comp(roi - box.tl()), dn = density(roi);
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
        trimmed.copyTo(comp(roi - box.tl()));
        contours = std::move(tc);
        const cv::Rect tb = cv::boundingRect(trimmed);
        bounds = {tb.x + roi.x, tb.y + roi.y, tb.width, tb.height};
        area = cv::countNonZero(trimmed);
      }
    }
    out.mass_mask(box) |= comp;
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
    cv::minMaxLoc(dist(box), nullptr, &maxd, nullptr, nullptr, comp);
    m.max_width = 2.0 * maxd;
    m.bounds = {bounds.x, bounds.y, bounds.width, bounds.height};
    out.masses.push_back(std::move(m));
  }
  out.stroke_mask = ink_mask & ~(o.margin > 0 ? grown_by(removed, o.margin) : removed);
  // The bands take the margin too, into their own masks (fit_wash_stroke
  // fits them so; this used to happen by a dilation in place).
  for (std::size_t b = 0; b < out.wash_bands.size(); ++b) {
    cv::Mat& band = out.wash_bands[b];
    const cv::Rect box = o.margin > 0 ? padded(band_boxes[b], o.margin + 1) : band_boxes[b];
    if (o.margin > 0) {
      cv::Mat grown = grown_by(band(box), o.margin);
      grown.copyTo(band(box));
    }
    out.stroke_mask(box) &= ~band(box);
  }
  return out;
}

}  // namespace inkflow
