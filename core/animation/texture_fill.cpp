#include "core/animation/texture_fill.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"

namespace inkflow {

namespace {
/// SplitMix64: a seeded stream of 64-bit values (deterministic everywhere).
std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// A CV_32F image as three equal channels.
cv::Mat expand3(const cv::Mat& m) {
  cv::Mat out;
  cv::merge(std::vector<cv::Mat>{m, m, m}, out);
  return out;
}

/// The image where weight is 1, carried smoothly across where it is 0 (a
/// push-pull pyramid: the weighted image and its weight halved level by level
/// until the weight covers everything, then each level's own values blended
/// over the coarser estimate by its weight). CV_32FC3 image, CV_32F weight in
/// [0, 1] of its size. Linear in the pixels, whatever the holes' size.
cv::Mat push_pull(const cv::Mat& image, const cv::Mat& weight) {
  std::vector<cv::Mat> num{image.mul(expand3(weight))}, den{weight.clone()};
  while (std::min(num.back().cols, num.back().rows) > 4) {
    cv::Mat n, d;
    cv::pyrDown(num.back(), n);
    cv::pyrDown(den.back(), d);
    num.push_back(n);
    den.push_back(d);
  }
  // The coarsest level: its weighted mean where nothing is known.
  const cv::Scalar total = cv::sum(num.back()), w = cv::sum(den.back());
  cv::Mat est = num.back() / cv::max(expand3(den.back()), 1e-6);
  if (w[0] > 1e-9) {
    const cv::Scalar mean = total / w[0];
    for (int y = 0; y < est.rows; ++y)
      for (int x = 0; x < est.cols; ++x)
        if (den.back().at<float>(y, x) < 1e-6f)
          est.at<cv::Vec3f>(y, x) = cv::Vec3f(mean[0], mean[1], mean[2]);
  }
  for (int l = static_cast<int>(num.size()) - 2; l >= 0; --l) {
    cv::Mat up;
    cv::pyrUp(est, up, num[l].size());
    const cv::Mat a = cv::min(den[l] * 2.0, 1.0);  // half covered counts as known
    const cv::Mat a3 = expand3(a);
    const cv::Mat own = num[l] / cv::max(expand3(den[l]), 1e-6);
    est = own.mul(a3) + up.mul(cv::Scalar::all(1) - a3);
  }
  return est;
}

/// A Gaussian (sigma pixels) of the CV_32FC3 image normalised to weight
/// (CV_32F, 1 = counts, 0 = left out): sum(G w image) / sum(G w).
cv::Mat weighted_blur(const cv::Mat& image, const cv::Mat& weight, double sigma) {
  const cv::Mat w3 = expand3(weight);
  cv::Mat num, den;
  cv::GaussianBlur(image.mul(w3), num, {0, 0}, sigma);
  cv::GaussianBlur(w3, den, {0, 0}, sigma);
  return num / cv::max(den, 1e-3);
}
/// texture_fill over the whole of painting (its arguments, checked there).
cv::Mat fill_whole(const cv::Mat& painting, const cv::Mat& hole, const cv::Mat& ink,
                   const TextureFillOptions& o) {
  const cv::Mat h = hole != 0;
  // The tone across the hole: the ring round it (its boundary's tone, wash
  // or paper, as Telea takes it), carried in by push-pull.
  cv::Mat tone_f, paint_f, low;
  painting.convertTo(paint_f, CV_32FC3);
  {
    const int k = std::max(1, o.tone_ring);
    cv::Mat ring;
    cv::dilate(h, ring, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * k + 1, 2 * k + 1}));
    ring &= ~h;
    cv::Mat known;
    ring.convertTo(known, CV_32F, 1.0 / 255);
    tone_f = push_pull(paint_f, known);
  }
  // The tone low-passed over the paper alone (a Gaussian normalised to the
  // pixels that are not ink outside the hole): ink beside the hole would
  // darken it.
  {
    cv::Mat paper(painting.size(), CV_32F, cv::Scalar(1));
    if (!ink.empty()) paper.setTo(0, (ink != 0) & ~h);
    tone_f = weighted_blur(tone_f, paper, o.grain_sigma);
  }
  cv::GaussianBlur(paint_f, low, {0, 0}, o.grain_sigma);
  const cv::Mat grain = paint_f - low;
  // Where grain may come from: clean paper, away from the hole and the ink.
  cv::Mat bad = h.clone();
  if (!ink.empty()) bad |= ink != 0;
  cv::dilate(bad, bad, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  // Offsets in a seeded order on rings from min_offset to max_offset.
  std::vector<cv::Point> offsets;
  std::uint64_t state = o.seed;
  for (double r = o.min_offset; r <= o.max_offset; r *= 1.4) {
    const int n = std::max(8, static_cast<int>(2 * M_PI * r / 8));
    const double phase = (splitmix(state) >> 11) * (1.0 / 9007199254740992.0) * 2 * M_PI;
    for (int k = 0; k < n; ++k) {
      const double a = phase + 2 * M_PI * k / n;
      offsets.emplace_back(cvRound(r * std::cos(a)), cvRound(r * std::sin(a)));
    }
  }
  const int W = painting.cols, H = painting.rows;
  // The grain copied into each hole pixel (then made zero-mean, below).
  cv::Mat copied(painting.size(), CV_32FC3, cv::Scalar::all(0));
  for (int ty = 0; ty < H; ty += o.tile)
    for (int tx = 0; tx < W; tx += o.tile) {
      const cv::Rect tile = cv::Rect(tx, ty, o.tile, o.tile) & cv::Rect(0, 0, W, H);
      std::vector<cv::Point> pixels;
      for (int y = tile.y; y < tile.y + tile.height; ++y)
        for (int x = tile.x; x < tile.x + tile.width; ++x)
          if (h.at<uchar>(y, x)) pixels.emplace_back(x, y);
      if (pixels.empty()) continue;
      // The offset whose source pixels are clean paper most often (first best).
      cv::Point best(0, 0);
      std::size_t best_good = 0;
      for (const cv::Point& d : offsets) {
        std::size_t good = 0;
        for (const cv::Point& p : pixels) {
          const cv::Point q = p + d;
          good += q.x >= 0 && q.y >= 0 && q.x < W && q.y < H && !bad.at<uchar>(q);
        }
        if (good > best_good) best_good = good, best = d;
        if (good == pixels.size()) break;
      }
      auto clean = [&](const cv::Point& q) {
        return q.x >= 0 && q.y >= 0 && q.x < W && q.y < H && !bad.at<uchar>(q);
      };
      for (const cv::Point& p : pixels) {
        // The tile's offset, or for this pixel alone the first one that finds paper.
        if (clean(p + best)) {
          copied.at<cv::Vec3f>(p) = grain.at<cv::Vec3f>(p + best);
        } else {
          for (const cv::Point& d : offsets)
            if (clean(p + d)) {
              copied.at<cv::Vec3f>(p) = grain.at<cv::Vec3f>(p + d);
              break;
            }
        }
      }
    }
  // Paper just beside ink reads as grain brighter than the paper (the
  // low-pass is pulled down by the ink there); copied into a hole, it left a
  // pale rim where a stroke had been (+15 to +27 grey). The copied grain's
  // local mean over the hole (a Gaussian normalised to the hole) is taken
  // out: its texture stays, its offset goes.
  {
    cv::Mat in_hole;
    h.convertTo(in_hole, CV_32F, 1.0 / 255);
    copied -= weighted_blur(copied, in_hole, o.grain_sigma);
  }
  // The hole: tone plus the copied grain times gain, never darker than the
  // painting (lifting ink only ever lightens).
  auto compose = [&](double gain) {
    cv::Mat out = painting.clone();
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (!h.at<uchar>(y, x)) continue;
        const cv::Vec3f v = tone_f.at<cv::Vec3f>(y, x) + gain * copied.at<cv::Vec3f>(y, x);
        cv::Vec3b& d = out.at<cv::Vec3b>(y, x);
        for (int c = 0; c < 3; ++c) d[c] = std::max(d[c], cv::saturate_cast<uchar>(v[c]));
      }
    return out;
  };
  cv::Mat out = compose(1.0);
  // The grain's strength matched to the paper round the hole (its texture
  // energy, texture_energy): the source paper lies farther from the ink and
  // the clamp above takes the grain's dark half where faint ink was lifted,
  // so the copy alone reads smoother than the silk beside it.
  if (o.max_grain_gain > 1) {
    cv::Mat near, inner;
    cv::dilate(h, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {17, 17}));
    cv::dilate(h, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    cv::Mat ring = near & ~inner;
    if (!ink.empty()) ring &= ink == 0;
    if (cv::countNonZero(ring) >= 50) {
      const double target = texture_energy(painting, ring);
      double gain = 1.0;
      for (int pass = 0; pass < 3; ++pass) {
        const double now = texture_energy(out, h);
        if (now <= 0 || std::abs(now / target - 1) < 0.03) break;
        const double next = std::clamp(gain * target / now, 1.0, o.max_grain_gain);
        if (next == gain) break;
        gain = next;
        out = compose(gain);
      }
    }
  }
  return out;
}

}  // namespace

cv::Mat texture_fill(const cv::Mat& painting, const cv::Mat& hole, const cv::Mat& ink,
                     const TextureFillOptions& o) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  INKFLOW_CHECK(hole.type() == CV_8UC1 && hole.size() == painting.size());
  INKFLOW_CHECK(ink.empty() || (ink.type() == CV_8UC1 && ink.size() == painting.size()));
  INKFLOW_CHECK(o.tile > 0 && o.max_offset >= o.min_offset && o.min_offset > 0);
  const cv::Rect hole_box = cv::boundingRect(hole);
  if (hole_box.empty()) return painting.clone();
  // Everything a hole pixel reads lies within the search's reach of it: the
  // grain's low-pass (4 sigma) at max_offset, the tone's ring and blur, the
  // gain's rings (8 px and their 2.5 px energy blur); the push-pull's pyramid
  // reaches farther but weighs the ring round the hole most. So the fill
  // works on the holes' box and a margin (its corner on the tiles' and the
  // pyramid's 64-px grid), not on a whole scan most of which no stroke left.
  const int margin =
      static_cast<int>(std::ceil(o.max_offset + 8 * o.grain_sigma)) + 2 * o.tone_ring + 64;
  const int x0 = std::max(0, (hole_box.x - margin) / 64 * 64);
  const int y0 = std::max(0, (hole_box.y - margin) / 64 * 64);
  const cv::Rect box =
      cv::Rect(x0, y0, hole_box.br().x + margin - x0, hole_box.br().y + margin - y0) &
      cv::Rect(0, 0, painting.cols, painting.rows);
  if (static_cast<std::size_t>(box.area()) >= painting.total())
    return fill_whole(painting, hole, ink, o);
  cv::Mat out = painting.clone();
  fill_whole(painting(box), hole(box), ink.empty() ? ink : ink(box), o).copyTo(out(box));
  return out;
}

double texture_energy(const cv::Mat& image, const cv::Mat& mask, double sigma) {
  INKFLOW_CHECK(mask.type() == CV_8UC1 && mask.size() == image.size());
  cv::Mat g, f, low;
  if (image.channels() == 3)
    cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  else
    g = image;
  g.convertTo(f, CV_32F);
  cv::GaussianBlur(f, low, {0, 0}, sigma);
  cv::Scalar mean, sd;
  cv::meanStdDev(f - low, mean, sd, mask);
  return sd[0];
}

}  // namespace inkflow
