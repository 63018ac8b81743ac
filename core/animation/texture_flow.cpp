#include "core/animation/texture_flow.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/json_io.h"
#include "core/kept_components.h"
#include "core/padded_box.h"

namespace inkflow {

cv::Mat along_flow_structure(const cv::Mat& painting, const Vec2& direction, bool perpendicular,
                             double sigma) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  cv::Mat g;
  cv::cvtColor(painting, g, cv::COLOR_BGR2GRAY);
  g.convertTo(g, CV_32F);
  cv::GaussianBlur(g, g, {0, 0}, 1.0);
  cv::Mat gx, gy;
  cv::Sobel(g, gx, CV_32F, 1, 0, 3);
  cv::Sobel(g, gy, CV_32F, 0, 1, 3);
  const Vec2 f = normalized(direction);
  const Vec2 t = perpendicular ? perp(f) : f, n = perp(t);
  // Squared gradient components across (n) and along (t) the lines.
  cv::Mat gn = gx * n.x + gy * n.y, gt = gx * t.x + gy * t.y;
  cv::Mat jnn = gn.mul(gn), jtt = gt.mul(gt);
  cv::GaussianBlur(jnn, jnn, {0, 0}, 4.0);
  cv::GaussianBlur(jtt, jtt, {0, 0}, 4.0);
  cv::Mat num = jnn - jtt, den = jnn + jtt;
  cv::GaussianBlur(num, num, {0, 0}, sigma);
  cv::GaussianBlur(den, den, {0, 0}, sigma);
  cv::Mat r;
  cv::divide(num, den + 1e-3, r);
  return r;
}

cv::Mat pieces_of_one_tint(const cv::Mat& painting, const cv::Mat& domain, double max_tint) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  INKFLOW_CHECK(domain.type() == CV_8UC1 && domain.size() == painting.size());
  // Within the domain's box (a fine scan's water is a part of it): its
  // pieces, their order and their tints are the same there.
  {
    const cv::Rect db = cv::boundingRect(domain);
    if (db.empty()) return domain.clone();
    if (db.size() != domain.size()) {
      cv::Mat out = cv::Mat::zeros(domain.size(), CV_8U);
      pieces_of_one_tint(painting(db), domain(db), max_tint).copyTo(out(db));
      return out;
    }
  }
  cv::Mat labels;
  const int n = cv::connectedComponents(domain, labels, 8, CV_32S);
  if (n <= 2) return domain.clone();
  cv::Mat lab;
  cv::cvtColor(painting, lab, cv::COLOR_BGR2Lab);  // 8-bit: a, b offset by 128
  std::vector<double> area(n, 0), sa(n, 0), sb(n, 0);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const cv::Vec3b* c = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < labels.cols; ++x)
      if (l[x] > 0) area[l[x]] += 1, sa[l[x]] += c[x][1], sb[l[x]] += c[x][2];
  }
  const int largest =
      static_cast<int>(std::max_element(area.begin() + 1, area.end()) - area.begin());
  std::vector<uchar> keep(n, 0);
  for (int k = 1; k < n; ++k) {
    const double da = sa[k] / area[k] - sa[largest] / area[largest];
    const double db = sb[k] / area[k] - sb[largest] / area[largest];
    keep[k] = std::hypot(da, db) <= max_tint;
  }
  return kept_components(labels, keep);
}

cv::Mat off_the_shore(const cv::Mat& water, const TextureFlowOptions& options) {
  INKFLOW_CHECK_EQ(water.type(), CV_8UC1);
  const double m = options.shore_margin;
  if (m <= 0) return cv::Mat(water.size(), CV_8U, cv::Scalar(255));
  // The land's box and room round it: beyond 2 x margin of the land every
  // pixel is off the shore, and within that room the half-width's square
  // lies in the box wherever it decides (a fine scan's lake is a part of it).
  {
    const cv::Rect lb = cv::boundingRect(water == 0);
    if (lb.empty()) return cv::Mat(water.size(), CV_8U, cv::Scalar(255));
    const int room = 2 * static_cast<int>(std::ceil(2 * m)) + 4;
    const cv::Rect box = padded_box(lb, room, water.size());
    if (box.size() != water.size()) {
      cv::Mat out(water.size(), CV_8U, cv::Scalar(255));
      off_the_shore(water(box), options).copyTo(out(box));
      return out;
    }
  }
  // The land's pieces: shores (at least a disc of the margin's radius, or
  // running on past the frame) and small islands standing in the water.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(water == 0, labels, stats, centroids, 8, CV_32S);
  std::vector<uchar> shore(n, 0);
  for (int c = 1; c < n; ++c) {
    const int x = stats.at<int>(c, cv::CC_STAT_LEFT), y = stats.at<int>(c, cv::CC_STAT_TOP);
    const int w = stats.at<int>(c, cv::CC_STAT_WIDTH), h = stats.at<int>(c, cv::CC_STAT_HEIGHT);
    shore[c] = stats.at<int>(c, cv::CC_STAT_AREA) >= M_PI * m * m || x == 0 || y == 0 ||
               x + w == water.cols || y + h == water.rows;
  }
  const cv::Mat shore_land = kept_components(labels, shore);
  // Distance to the shores; the frame's edge is not land (the water runs on
  // past it), so the border repeats what is there.
  const int b = static_cast<int>(std::ceil(2 * m)) + 1;
  cv::Mat bordered;
  cv::copyMakeBorder(shore_land == 0, bordered, b, b, b, b, cv::BORDER_REPLICATE);
  cv::Mat d;
  cv::distanceTransform(bordered, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  d = d(cv::Rect(b, b, water.cols, water.rows)).clone();
  const int r = static_cast<int>(std::ceil(2 * m));
  cv::Mat half_width;
  // The largest distance within a square of half-side 2 x margin (a
  // square, not a disc: separable, so fast on a whole scan).
  cv::dilate(d, half_width, cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1}));
  cv::Mat out(water.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < water.rows; ++y) {
    const float* pd = d.ptr<float>(y);
    const float* ph = half_width.ptr<float>(y);
    uchar* po = out.ptr<uchar>(y);
    for (int x = 0; x < water.cols; ++x)
      po[x] = pd[x] > std::min(m, options.shore_share * ph[x]) ? 255 : 0;
  }
  // An island keeps a narrower still ring: a boat or a stake does not
  // freeze a disc of the lake.
  for (int c = 1; c < n; ++c) {
    if (shore[c]) continue;
    const double mc = std::min(m, options.island_margin);
    if (mc <= 0) continue;
    const int g = static_cast<int>(std::ceil(mc)) + 1;
    const cv::Rect box =
        cv::Rect(stats.at<int>(c, cv::CC_STAT_LEFT) - g, stats.at<int>(c, cv::CC_STAT_TOP) - g,
                 stats.at<int>(c, cv::CC_STAT_WIDTH) + 2 * g,
                 stats.at<int>(c, cv::CC_STAT_HEIGHT) + 2 * g) &
        cv::Rect(0, 0, water.cols, water.rows);
    cv::Mat ring;
    const int k = static_cast<int>(std::lround(mc));
    cv::dilate(labels(box) == c, ring,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * k + 1, 2 * k + 1}));
    out(box).setTo(0, ring);
  }
  return out;
}

NetStructure net_structure(const cv::Mat& painting, const cv::Mat& water, const cv::Mat& ink,
                           const Vec2& direction, bool perpendicular, double sigma, double margin) {
  INKFLOW_CHECK(water.size() == painting.size() && ink.size() == painting.size());
  NetStructure out;
  const cv::Rect image(0, 0, painting.cols, painting.rows);
  // The paper lies in the water: its masks within the water's box and the
  // margins' room round it are the whole painting's (a fine scan's water is
  // a part of it).
  const int m = std::max(0, static_cast<int>(std::lround(margin)));
  const cv::Rect wb = cv::boundingRect(water);
  const int room = std::max(m, 2) + 1;
  const cv::Rect wbox = wb.empty() ? image : padded_box(wb, room, painting.size());
  cv::Mat near_ink, near_land;
  cv::dilate(ink(wbox), near_ink, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  cv::dilate(~water(wbox), near_land,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * m + 1, 2 * m + 1}));
  out.paper = cv::Mat::zeros(painting.size(), CV_8U);
  cv::Mat(water(wbox) & ~near_ink & ~near_land).copyTo(out.paper(wbox));
  // The structure within its blurs' reach of the paper (the radii of
  // OpenCV's float Gaussian kernels, 4 sigma, and the Sobel's pixel), where
  // it is the whole painting's to the bit.
  const int reach = 4 + 1 + 16 + static_cast<int>(std::ceil(4 * sigma)) + 2;
  const cv::Rect pb = cv::boundingRect(out.paper);
  const cv::Rect box = pb.empty() ? image : padded_box(pb, reach, painting.size());
  out.structure = cv::Mat::zeros(painting.size(), CV_32F);
  along_flow_structure(painting(box), direction, perpendicular, sigma).copyTo(out.structure(box));
  if (!pb.empty()) out.mean = cv::mean(out.structure(box), out.paper(box))[0];
  return out;
}

namespace {
/// A Gaussian of sigma px over a CV_32F image, for a sigma so wide that the
/// result is smooth at a tenth of it: the image area-averaged by an integer
/// factor f (sigma / 8, the image first extended by reflection to a multiple
/// of f), blurred there with sigma / f and resized back (bilinear). Within
/// 0.4 % of the blur's range of cv::GaussianBlur, 50 to 100 times faster: at
/// 60 px (the net's local measure, 120 px at extraction.scale 2) over a fine
/// scan's 3740 x 2000 rectangle the direct kernel of 8 sigma + 1 taps per
/// axis took 0.7-1.6 s a blur. Narrower sigmas (f < 2) are cv::GaussianBlur.
cv::Mat wide_gaussian_blur(const cv::Mat& src, double sigma) {
  INKFLOW_CHECK_EQ(src.type(), CV_32F);
  const int f = static_cast<int>(sigma / 8.0);
  cv::Mat out;
  if (f < 2 || src.cols < 2 * f || src.rows < 2 * f) {
    cv::GaussianBlur(src, out, {0, 0}, sigma);
    return out;
  }
  const int w = (src.cols + f - 1) / f, h = (src.rows + f - 1) / f;
  cv::Mat padded, small;
  cv::copyMakeBorder(src, padded, 0, h * f - src.rows, 0, w * f - src.cols, cv::BORDER_REFLECT_101);
  cv::resize(padded, small, {w, h}, 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(small, small, {0, 0}, sigma / f);
  cv::resize(small, out, padded.size(), 0, 0, cv::INTER_LINEAR);
  return out(cv::Rect(0, 0, src.cols, src.rows)).clone();
}
}  // namespace

cv::Mat local_net_structure(const NetStructure& net, double sigma) {
  INKFLOW_CHECK(net.structure.type() == CV_32F && net.paper.size() == net.structure.size());
  INKFLOW_CHECK_GT(sigma, 0);
  // Within the blur's reach of the paper (4 sigma, the area-averaging
  // factor's blocks and the upsampling's) with the box's corner on that
  // factor's grid: beyond it no paper is within reach and the measure is 0.
  const int f = std::max(1, static_cast<int>(sigma / 8.0));
  const int reach = static_cast<int>(std::ceil(4 * sigma)) + 3 * f + 8;
  const cv::Rect image(0, 0, net.paper.cols, net.paper.rows);
  const cv::Rect pb = cv::boundingRect(net.paper);
  cv::Mat out = cv::Mat::zeros(net.paper.size(), CV_32F);
  if (pb.empty()) return out;
  const int x0 = std::max(0, (pb.x - reach) / f * f), y0 = std::max(0, (pb.y - reach) / f * f);
  const cv::Rect box = cv::Rect(x0, y0, pb.br().x + reach - x0, pb.br().y + reach - y0) & image;
  cv::Mat paper;
  net.paper(box).convertTo(paper, CV_32F, 1.0 / 255);
  const cv::Mat num = wide_gaussian_blur(net.structure(box).mul(paper), sigma);
  const cv::Mat den = wide_gaussian_blur(paper, sigma);
  cv::Mat local;
  cv::divide(num, cv::max(den, 1e-3), local);
  local.setTo(0, den < 1e-3);
  local.copyTo(out(box));
  return out;
}

namespace {
/// Gaussian blur of image over mask's pixels only (normalised by the mask's blur).
cv::Mat masked_blur(const cv::Mat& image, const cv::Mat& mask01, double sigma) {
  cv::Mat num, den;
  cv::Mat m3;
  cv::merge(std::vector<cv::Mat>{mask01, mask01, mask01}, m3);
  cv::GaussianBlur(image.mul(m3), num, {0, 0}, sigma);
  cv::GaussianBlur(mask01, den, {0, 0}, sigma);
  cv::Mat den3;
  cv::merge(std::vector<cv::Mat>{den, den, den}, den3);
  cv::Mat out;
  cv::divide(num, cv::max(den3, 1e-4), out);
  return out;
}
}  // namespace

TextureFlow::TextureFlow(const cv::Mat& painting, const cv::Mat& domain, const FlowGrid& field,
                         int loop_frames, const TextureFlowOptions& o) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  INKFLOW_CHECK(domain.type() == CV_8UC1 && domain.size() == painting.size());
  period_ = o.period;
  if (loop_frames > 0)  // a whole number of periods in the loop
    period_ = static_cast<double>(loop_frames) /
              std::max(1L, std::lround(loop_frames / std::max(1.0, o.period)));
  box_ = cv::boundingRect(domain);
  if (box_.empty()) return;
  domain_ = domain(box_).clone();
  cv::Mat m01;
  cv::Mat(domain_ != 0).convertTo(m01, CV_32F, 1.0 / 255);
  cv::Mat p;
  painting(box_).convertTo(p, CV_32FC3);
  tone_ = masked_blur(p, m01, o.tone_sigma);
  cv::divide(p, cv::max(tone_, 1.0), ratio_);
  ratio_.setTo(cv::Scalar(1, 1, 1), domain_ == 0);  // nothing outside the water is carried in
  cv::GaussianBlur(ratio_, mean_, {0, 0}, o.contrast_sigma);
  // The flow at every pixel, faded in from the water's edge and capped so
  // that a phase's largest shift never reaches past the edge.
  cv::Mat dist;
  cv::distanceTransform(domain_, dist, cv::DIST_L2, 3);
  velocity_ = cv::Mat(box_.size(), CV_32FC2, cv::Scalar(0, 0));
  const double half = 0.5 * period_;
  for (int y = 0; y < box_.height; ++y)
    for (int x = 0; x < box_.width; ++x) {
      if (!domain_.at<uchar>(y, x)) continue;
      Vec2 u = field.sample({static_cast<double>(x + box_.x), static_cast<double>(y + box_.y)});
      const double d = dist.at<float>(y, x);
      u = u * std::min(1.0, d / o.edge);
      const double reach = norm(u) * half;
      if (reach > d - 1) u = reach > 0 ? u * (std::max(0.0, d - 1) / reach) : u;
      velocity_.at<cv::Vec2f>(y, x) = {static_cast<float>(u.x), static_cast<float>(u.y)};
    }
}

cv::Mat TextureFlow::moving_mask(cv::Size size) const {
  cv::Mat out(size, CV_8U, cv::Scalar(0));
  if (box_.empty()) return out;
  cv::Mat roi = out(box_);
  for (int y = 0; y < box_.height; ++y)
    for (int x = 0; x < box_.width; ++x) {
      const cv::Vec2f v = velocity_.at<cv::Vec2f>(y, x);
      if (domain_.at<uchar>(y, x) && std::hypot(v[0], v[1]) * period_ >= 1.0)
        roi.at<uchar>(y, x) = 255;
    }
  return out;
}

void TextureFlow::apply(double frame, cv::Mat& image) const {
  INKFLOW_CHECK_EQ(image.type(), CV_8UC3);
  if (box_.empty()) return;
  // Phase A is undisplaced at full weight at frame 0; B runs half a period off.
  const double P = period_;
  auto phase = [&](double offset) {
    // In [0, P): displacement u (t - P/2), weight 1 - |2t/P - 1|.
    return wrap_into_period(frame + offset, P);
  };
  const double ta = phase(0.5 * P), tb = phase(0.0);
  const double wa = 1 - std::abs(2 * ta / P - 1), wb = 1 - std::abs(2 * tb / P - 1);
  const double norm_w = std::sqrt(wa * wa + wb * wb);
  // One pass over the domain: each phase's texture sampled upstream at
  // p - u s (bilinear, edges replicated), then r = mean + (sum_k w_k ratio_k
  // - mean sum_k w_k) / sqrt(sum_k w_k^2) and the pixel r * tone.
  float travel[2] = {0, 0}, weight[2] = {0, 0};
  int phases = 0;
  for (const auto& [t, w] : {std::pair{ta, wa}, std::pair{tb, wb}})
    if (w > 0)
      travel[phases] = static_cast<float>(t - 0.5 * P), weight[phases++] = static_cast<float>(w);
  const float wsum = weight[0] + weight[1];
  const float inv_norm = static_cast<float>(1.0 / norm_w);
  const int bw = box_.width, bh = box_.height;
  const float xmax = static_cast<float>(bw - 1), ymax = static_cast<float>(bh - 1);
  const int x0max = std::max(0, bw - 2), y0max = std::max(0, bh - 2);  // so x0 + 1 stays inside
  cv::Mat roi = image(box_);
  cv::parallel_for_(cv::Range(0, bh), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const uchar* d = domain_.ptr<uchar>(y);
      const cv::Vec2f* v = velocity_.ptr<cv::Vec2f>(y);
      const cv::Vec3f* mean = mean_.ptr<cv::Vec3f>(y);
      const cv::Vec3f* tone = tone_.ptr<cv::Vec3f>(y);
      cv::Vec3b* out = roi.ptr<cv::Vec3b>(y);
      for (int x = 0; x < bw; ++x) {
        if (!d[x]) continue;
        float sum[3] = {0, 0, 0};
        for (int k = 0; k < phases; ++k) {
          const float sx = std::clamp(static_cast<float>(x) - v[x][0] * travel[k], 0.f, xmax);
          const float sy = std::clamp(static_cast<float>(y) - v[x][1] * travel[k], 0.f, ymax);
          const int x0 = std::min(static_cast<int>(sx), x0max);
          const int y0 = std::min(static_cast<int>(sy), y0max);
          const int x1 = std::min(x0 + 1, bw - 1), y1 = std::min(y0 + 1, bh - 1);
          const float fx = sx - x0, fy = sy - y0;
          const cv::Vec3f* r0 = ratio_.ptr<cv::Vec3f>(y0);
          const cv::Vec3f* r1 = ratio_.ptr<cv::Vec3f>(y1);
          for (int c = 0; c < 3; ++c) {
            const float top = r0[x0][c] + fx * (r0[x1][c] - r0[x0][c]);
            const float bot = r1[x0][c] + fx * (r1[x1][c] - r1[x0][c]);
            sum[c] += weight[k] * (top + fy * (bot - top));
          }
        }
        for (int c = 0; c < 3; ++c) {
          const float r = mean[x][c] + (sum[c] - mean[x][c] * wsum) * inv_norm;
          out[x][c] = cv::saturate_cast<uchar>(r * tone[x][c]);
        }
      }
    }
  });
}

}  // namespace inkflow
