#include "core/painterly/paint_regions.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {

namespace {

/// Consecutive ids in raster order of first appearance.
RegionLabels renumber(const cv::Mat& labels) {
  RegionLabels out;
  out.labels = cv::Mat(labels.size(), CV_32S);
  double lo = 0, hi = 0;
  cv::minMaxLoc(labels, &lo, &hi);
  INKFLOW_CHECK(lo >= 0);
  std::vector<int> id(static_cast<std::size_t>(hi) + 1, -1);
  int next = 0;
  for (int y = 0; y < labels.rows; ++y) {
    const int* in = labels.ptr<int>(y);
    int* o = out.labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) {
      int& v = id[in[x]];
      if (v < 0) v = next++;
      o[x] = v;
    }
  }
  out.count = next;
  return out;
}

int find(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

/// Merges every segment below min_px into the neighbour nearest to it in
/// mean (filtered) colour, until none is left (or no neighbour remains).
cv::Mat merge_small(const cv::Mat& labels, const cv::Mat& colours, int count, double min_px) {
  std::vector<int> parent(count);
  std::iota(parent.begin(), parent.end(), 0);
  for (int pass = 0; pass < 8; ++pass) {
    std::vector<double> area(count, 0);
    std::vector<cv::Vec3d> sum(count, cv::Vec3d(0, 0, 0));
    std::vector<std::map<int, int>> border(count);  // per root: neighbour root -> shared edges
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x) {
        const int a = find(parent, labels.at<int>(y, x));
        area[a] += 1;
        const cv::Vec3b c = colours.at<cv::Vec3b>(y, x);
        sum[a] += cv::Vec3d(c[0], c[1], c[2]);
        for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
          if (x + dx >= labels.cols || y + dy >= labels.rows) continue;
          const int b = find(parent, labels.at<int>(y + dy, x + dx));
          if (a != b) ++border[a][b], ++border[b][a];
        }
      }
    std::vector<int> order;
    for (int r = 0; r < count; ++r)
      if (find(parent, r) == r && area[r] > 0 && area[r] < min_px) order.push_back(r);
    if (order.empty()) break;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return area[a] < area[b]; });
    bool merged = false;
    for (int r : order) {
      if (find(parent, r) != r) continue;
      // The neighbour nearest in mean colour (a speckle joins what it sits in).
      int best = -1;
      double nearest = 1e300;
      const cv::Vec3d mine = sum[r] / std::max(1.0, area[r]);
      for (const auto& [other, n] : border[r]) {
        const int o = find(parent, other);
        if (o == r || area[o] <= 0) continue;
        const double d = cv::norm(mine - sum[o] / area[o]) - 1e-3 * n;
        if (d < nearest) nearest = d, best = o;
      }
      if (best < 0) continue;
      parent[r] = best, merged = true;
      area[best] += area[r], sum[best] += sum[r];
      // r's borders are best's now (counts only guide the choice: approximate).
      for (const auto& [other, n] : border[r]) {
        const int o = find(parent, other);
        if (o != best) border[best][o] += n;
      }
    }
    if (!merged) break;
  }
  cv::Mat out(labels.size(), CV_32S);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) out.at<int>(y, x) = find(parent, labels.at<int>(y, x));
  return out;
}

}  // namespace

RegionLabels mean_shift_regions(const cv::Mat& image, const MeanShiftOptions& o) {
  INKFLOW_CHECK(image.type() == CV_8UC3 && !image.empty());
  const double s = std::min(1.0, static_cast<double>(o.work_width) / image.cols);
  cv::Mat work;
  if (s < 1)
    cv::resize(image, work, {}, s, s, cv::INTER_AREA);
  else
    work = image.clone();
  cv::Mat filtered;
  cv::pyrMeanShiftFiltering(work, filtered, o.spatial_radius, o.colour_radius, 1);
  // Connected pixels of one filtered colour: flood fills in raster order.
  cv::Mat mask = cv::Mat::zeros(work.rows + 2, work.cols + 2, CV_8U);
  cv::Mat labels(work.size(), CV_32S, cv::Scalar(-1));
  int count = 0;
  const cv::Scalar tol = cv::Scalar::all(o.colour_tolerance);
  for (int y = 0; y < work.rows; ++y)
    for (int x = 0; x < work.cols; ++x) {
      if (labels.at<int>(y, x) >= 0) continue;
      cv::Rect box;
      const int flags =
          4 | cv::FLOODFILL_MASK_ONLY | (255 << 8);  // floating range: a gradient is one segment
      cv::floodFill(filtered, mask, {x, y}, cv::Scalar(), &box, tol, tol, flags);
      const cv::Mat now = mask(cv::Rect(1, 1, work.cols, work.rows));
      for (int yy = box.y; yy < box.y + box.height; ++yy)
        for (int xx = box.x; xx < box.x + box.width; ++xx)
          if (now.at<uchar>(yy, xx) && labels.at<int>(yy, xx) < 0)  // filled by this fill
            labels.at<int>(yy, xx) = count;
      if (labels.at<int>(y, x) < 0) labels.at<int>(y, x) = count;
      ++count;
    }
  cv::Mat merged = merge_small(labels, filtered, count, o.min_area * work.total());
  cv::Mat full;
  if (s < 1)
    cv::resize(merged, full, image.size(), 0, 0, cv::INTER_NEAREST);
  else
    full = merged;
  return renumber(full);
}

RegionLabels merge_regions(const RegionLabels& in, const std::vector<std::vector<int>>& sets,
                           const std::string& source) {
  std::vector<int> to(in.count);
  std::iota(to.begin(), to.end(), 0);
  for (const auto& set : sets) {
    if (set.empty()) continue;
    for (int id : set)
      if (id < 0 || id >= in.count)
        throw InputError(source, "no region " + std::to_string(id) + ": the regions are 0.." +
                                     std::to_string(in.count - 1));
    for (int id : set) to[id] = to[set.front()];
  }
  cv::Mat l(in.labels.size(), CV_32S);
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x) l.at<int>(y, x) = to[in.labels.at<int>(y, x)];
  return renumber(l);
}

cv::Mat grow_region(const cv::Mat& cleaned, const std::vector<cv::Point>& seeds, double g,
                    const std::string& source) {
  INKFLOW_CHECK(cleaned.type() == CV_32FC1);
  cv::Mat open = cleaned <= g;
  cv::Mat out = cv::Mat::zeros(cleaned.size(), CV_8U);
  for (const auto& s : seeds) {
    if (s.x < 0 || s.y < 0 || s.x >= cleaned.cols || s.y >= cleaned.rows)
      throw InputError(source, "seed pixel (" + std::to_string(s.x) + ", " + std::to_string(s.y) +
                                   ") is off the image (" + std::to_string(cleaned.cols) + "x" +
                                   std::to_string(cleaned.rows) + ")");
    if (!open.at<uchar>(s)) {
      out.at<uchar>(s) = 255;  // a seed on an edge is its own pixel
      continue;
    }
    cv::Mat mask = cv::Mat::zeros(cleaned.rows + 2, cleaned.cols + 2, CV_8U);
    cv::Mat closed = ~open;
    closed.copyTo(mask(cv::Rect(1, 1, cleaned.cols, cleaned.rows)));
    cv::Mat work = cv::Mat::zeros(cleaned.size(), CV_8U);
    cv::floodFill(work, mask, s, cv::Scalar(255), nullptr, cv::Scalar(), cv::Scalar(), 4);
    out |= work;
  }
  return out;
}

cv::Mat region_picture(const cv::Mat& image, const RegionLabels& r) {
  INKFLOW_CHECK(image.type() == CV_8UC3 && r.labels.size() == image.size());
  cv::Mat out = image.clone();
  std::vector<cv::Vec3b> colour(r.count);
  for (int k = 0; k < r.count; ++k) {
    // Golden-angle hues, alternating brightness.
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((k * 137) % 180, 200, k % 2 ? 255 : 190)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    colour[k] = bgr.at<cv::Vec3b>(0, 0);
  }
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const int l = r.labels.at<int>(y, x);
      cv::Vec3b& p = out.at<cv::Vec3b>(y, x);
      const bool edge = (x + 1 < out.cols && r.labels.at<int>(y, x + 1) != l) ||
                        (y + 1 < out.rows && r.labels.at<int>(y + 1, x) != l);
      p = edge ? cv::Vec3b(0, 0, 0)
               : cv::Vec3b((p[0] + colour[l][0]) / 2, (p[1] + colour[l][1]) / 2,
                           (p[2] + colour[l][2]) / 2);
    }
  const double font = std::max(0.4, image.cols / 1600.0);
  for (int k = 0; k < r.count; ++k) {
    cv::Mat m = r.labels == k, dist;
    cv::distanceTransform(m, dist, cv::DIST_L2, 3);
    cv::Point at;
    double best = 0;
    cv::minMaxLoc(dist, nullptr, &best, nullptr, &at);
    const std::string t = std::to_string(k);
    int base = 0;
    const cv::Size ts = cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, font, 1, &base);
    const cv::Point o(at.x - ts.width / 2, at.y + ts.height / 2);
    cv::rectangle(out, o + cv::Point(-2, 2), o + cv::Point(ts.width + 2, -ts.height - 2),
                  cv::Scalar(255, 255, 255), cv::FILLED);
    cv::putText(out, t, o, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace inkflow
