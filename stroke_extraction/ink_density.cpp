#include "stroke_extraction/ink_density.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"

namespace inkflow {

cv::Mat ink_grey(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::transform(image, grey, cv::Matx13f(0.25f, 0.35f, 0.40f));
    grey.convertTo(grey, CV_32F);
  } else {
    INKFLOW_CHECK_EQ(image.channels(), 1);
    image.convertTo(grey, CV_32F);
  }
  return grey;
}

namespace {

/// Robust fit of a quadratic surface to the block brightness grid: blocks much
/// darker than the current fit (ink) are dropped and the fit repeated.
cv::Mat quadratic_paper_model(const cv::Mat& grid) {
  const int by = grid.rows, bx = grid.cols;
  std::vector<char> use(static_cast<std::size_t>(bx) * by, 1);
  cv::Mat model(by, bx, CV_32F, cv::Scalar(0));
  auto basis = [&](int i, int j, double* b) {
    const double x = bx > 1 ? 2.0 * i / (bx - 1) - 1.0 : 0.0,
                 y = by > 1 ? 2.0 * j / (by - 1) - 1.0 : 0.0;
    b[0] = 1;
    b[1] = x;
    b[2] = y;
    b[3] = x * x;
    b[4] = x * y;
    b[5] = y * y;
  };
  const int terms = (bx >= 3 && by >= 3) ? 6 : 1;
  for (int iter = 0; iter < 4; ++iter) {
    cv::Mat A = cv::Mat::zeros(terms, terms, CV_64F), rhs = cv::Mat::zeros(terms, 1, CV_64F);
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i) {
        if (!use[static_cast<std::size_t>(j) * bx + i]) continue;
        double b[6];
        basis(i, j, b);
        for (int r = 0; r < terms; ++r) {
          for (int c = 0; c < terms; ++c) A.at<double>(r, c) += b[r] * b[c];
          rhs.at<double>(r) += b[r] * grid.at<float>(j, i);
        }
      }
    cv::Mat coef;
    if (!cv::solve(A, rhs, coef, cv::DECOMP_SVD)) break;
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i) {
        double b[6], v = 0;
        basis(i, j, b);
        for (int r = 0; r < terms; ++r) v += coef.at<double>(r) * b[r];
        model.at<float>(j, i) = static_cast<float>(v);
      }
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i)
        use[static_cast<std::size_t>(j) * bx + i] =
            grid.at<float>(j, i) >= 0.93f * model.at<float>(j, i);
  }
  return model;
}

}  // namespace

InkDensity compute_ink_density(const cv::Mat& image, const InkDensityOptions& o) {
  INKFLOW_CHECK(!image.empty());
  INKFLOW_CHECK_GE(o.block, 4);
  cv::Mat grey = ink_grey(image);
  if (o.denoise_sigma > 0) cv::GaussianBlur(grey, grey, cv::Size(0, 0), o.denoise_sigma);
  const int W = grey.cols, H = grey.rows;
  const int bx = std::max(1, (W + o.block - 1) / o.block),
            by = std::max(1, (H + o.block - 1) / o.block);
  cv::Mat grid(by, bx, CV_32F);
  std::vector<float> vals;
  for (int j = 0; j < by; ++j) {
    for (int i = 0; i < bx; ++i) {
      const cv::Rect r(i * o.block, j * o.block, std::min(o.block, W - i * o.block),
                       std::min(o.block, H - j * o.block));
      vals.clear();
      for (int y = r.y; y < r.y + r.height; ++y) {
        const float* row = grey.ptr<float>(y);
        vals.insert(vals.end(), row + r.x, row + r.x + r.width);
      }
      const std::size_t k =
          std::min(vals.size() - 1, static_cast<std::size_t>(o.paper_percentile * vals.size()));
      std::nth_element(vals.begin(), vals.begin() + k, vals.end());
      grid.at<float>(j, i) = vals[k];
    }
  }
  // Paper blocks: near a smooth lighting model (a quadratic surface fitted to
  // the blocks, refitted without blocks far darker than it: those hold ink).
  cv::Mat model = quadratic_paper_model(grid);
  cv::Mat valid = cv::Mat::zeros(by, bx, CV_32F);
  // A block darker than the model is still paper when its neighbourhood's
  // paper is as dark (the 90th-percentile block within local_paper_radius):
  // one quadratic over the whole area bends to a bright band at one side and
  // overshoots at the far corner, where aged or shaded silk then read as
  // ink-covered blocks filled from brighter paper (and its faint ripples as
  // ink). A rock or bank leaves paper in its neighbourhood, so it stays ink;
  // and no shading is taken for paper below kShadeFloor of the model, so a
  // mass wider than the neighbourhood stays ink too.
  constexpr double kLocalPercentile = 0.9;
  constexpr double kShadeFloor = 0.75;
  const int lr = o.local_paper_radius;
  std::vector<float> near;
  for (int j = 0; j < by; ++j)
    for (int i = 0; i < bx; ++i) {
      const float v = grid.at<float>(j, i);
      bool paper = v >= o.paper_tolerance * model.at<float>(j, i);
      if (!paper && lr > 0 && v >= kShadeFloor * model.at<float>(j, i)) {
        near.clear();
        for (int jj = std::max(0, j - lr); jj <= std::min(by - 1, j + lr); ++jj)
          for (int ii = std::max(0, i - lr); ii <= std::min(bx - 1, i + lr); ++ii)
            near.push_back(grid.at<float>(jj, ii));
        const std::size_t k =
            std::min(near.size() - 1, static_cast<std::size_t>(kLocalPercentile * near.size()));
        std::nth_element(near.begin(), near.begin() + k, near.end());
        paper = v >= o.paper_tolerance * near[k];
      }
      if (paper) valid.at<float>(j, i) = 1.f;
    }
  // Fill ink-covered blocks from the paper around them (normalised convolution, growing outward).
  cv::Mat filled = grid.mul(valid), known = valid.clone();
  for (int iter = 0; iter < bx + by; ++iter) {
    if (cv::countNonZero(known < 0.5f) == 0) break;
    cv::Mat num, den;
    cv::blur(filled, num, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_REPLICATE);
    cv::blur(known, den, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_REPLICATE);
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i)
        if (known.at<float>(j, i) < 0.5f && den.at<float>(j, i) > 0.f) {
          filled.at<float>(j, i) = num.at<float>(j, i) / den.at<float>(j, i);
          known.at<float>(j, i) = 1.f;
        }
  }
  if (bx >= 3 && by >= 3)
    cv::GaussianBlur(filled, filled, cv::Size(3, 3), 0.8, 0.8, cv::BORDER_REPLICATE);
  // Enlarge so block centres map to block centres.
  cv::Mat padded;
  cv::copyMakeBorder(filled, padded, 1, 1, 1, 1, cv::BORDER_REPLICATE);
  cv::Mat bg(H, W, CV_32F);
  {
    cv::Mat mapx(H, W, CV_32F), mapy(H, W, CV_32F);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        mapx.at<float>(y, x) = (x + 0.5f) / o.block - 0.5f + 1.f;
        mapy.at<float>(y, x) = (y + 0.5f) / o.block - 0.5f + 1.f;
      }
    cv::remap(padded, bg, mapx, mapy, cv::INTER_CUBIC, cv::BORDER_REPLICATE);
  }
  InkDensity out;
  out.background = bg;
  out.density.create(H, W, CV_32F);
  for (int y = 0; y < H; ++y) {
    const float* g = grey.ptr<float>(y);
    const float* b = bg.ptr<float>(y);
    float* d = out.density.ptr<float>(y);
    for (int x = 0; x < W; ++x) d[x] = std::clamp(1.f - g[x] / std::max(1.f, b[x]), 0.f, 1.f);
  }
  // Paper noise: ink only darkens, so the residuals brighter than the paper
  // model are paper grain alone; their half-normal median gives sigma.
  const int step = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(W) * H / 200000.0)));
  std::vector<float> s;
  for (int y = 0; y < H; y += step) {
    const float* g = grey.ptr<float>(y);
    const float* b = bg.ptr<float>(y);
    for (int x = 0; x < W; x += step) {
      const float r = 1.f - g[x] / std::max(1.f, b[x]);
      if (r < 0.f) s.push_back(-r);
    }
  }
  if (!s.empty()) {
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    out.noise = s[s.size() / 2] / 0.6745;
  }
  return out;
}

double scan_darkest_ink(const cv::Mat& painting, const InkDensityOptions& o, double max_pixels) {
  INKFLOW_CHECK(!painting.empty());
  INKFLOW_CHECK_GT(max_pixels, 0.0);
  cv::Mat small = painting;
  InkDensityOptions at = o;
  const double k = std::sqrt(max_pixels / (static_cast<double>(painting.cols) * painting.rows));
  if (k < 1) {
    const cv::Size size(std::max(1, cvRound(painting.cols * k)),
                        std::max(1, cvRound(painting.rows * k)));
    cv::resize(painting, small, size, 0, 0, cv::INTER_AREA);
    at.block = std::max(4, cvRound(o.block * k));
  }
  const cv::Mat d = compute_ink_density(small, at).density;
  std::vector<float> v(d.begin<float>(), d.end<float>());
  const std::size_t n = std::min(v.size() - 1, static_cast<std::size_t>(0.9999 * v.size()));
  std::nth_element(v.begin(), v.begin() + n, v.end());
  return v[n];
}

double contrast_gain(double darkest, const InkDensityOptions& o) {
  if (o.contrast_reference <= 0 || darkest <= 0) return 1.0;
  return std::clamp(o.contrast_reference / darkest, 1.0, 2.0);
}

void apply_contrast_gain(InkDensity& ink, double gain) {
  INKFLOW_CHECK_GE(gain, 1.0);
  if (gain == 1.0) return;
  ink.density.convertTo(ink.density, CV_32F, gain);
  cv::min(ink.density, 1.0, ink.density);
  ink.noise *= gain;
}

}  // namespace inkflow
