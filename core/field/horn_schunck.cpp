#include "core/field/horn_schunck.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"

namespace inkflow {

namespace {

cv::Mat to_grey(const cv::Mat& m) {
  cv::Mat g;
  if (m.type() == CV_8UC3)
    cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
  else
    g = m;
  cv::Mat f;
  g.convertTo(f, CV_32F);
  return f;
}

/// b warped back by the flow: b(x + u(x)), bilinear, edges replicated.
cv::Mat warp(const cv::Mat& b, const cv::Mat& u, const cv::Mat& v) {
  cv::Mat mx(b.size(), CV_32F), my(b.size(), CV_32F);
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x) {
      mx.at<float>(y, x) = x + u.at<float>(y, x);
      my.at<float>(y, x) = y + v.at<float>(y, x);
    }
  cv::Mat out;
  cv::remap(b, out, mx, my, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

/// Horn–Schunck's update at x of one row (xm, xp: its left and right
/// neighbours, the image's border replicated): u, v rows above (0), at (1)
/// and below (2), the linearised equation's terms, the new values out.
/// Plain restrict pointers, no lambda: the row loop vectorises.
inline void jacobi_at(int x, int xm, int xp, const float* __restrict u0, const float* __restrict u1,
                      const float* __restrict u2, const float* __restrict v0,
                      const float* __restrict v1, const float* __restrict v2,
                      const float* __restrict gx, const float* __restrict gy,
                      const float* __restrict cc, const float* __restrict id, float* __restrict uo,
                      float* __restrict vo) {
  // The neighbour average: 1/6 at the edges, 1/12 at the corners.
  const float ub = (u0[x] + u2[x] + u1[xm] + u1[xp]) * (1.f / 6) +
                   (u0[xm] + u0[xp] + u2[xm] + u2[xp]) * (1.f / 12);
  const float vb = (v0[x] + v2[x] + v1[xm] + v1[xp]) * (1.f / 6) +
                   (v0[xm] + v0[xp] + v2[xm] + v2[xp]) * (1.f / 12);
  const float r = (gx[x] * ub + gy[x] * vb + cc[x]) * id[x];
  uo[x] = ub - gx[x] * r;
  vo[x] = vb - gy[x] * r;
}

/// One row (W values) of a Jacobi sweep; arguments as jacobi_at's. Not
/// inlined: inlined into the sweep the pointers lose restrict and the loop
/// does not vectorise.
__attribute__((noinline)) void jacobi_row(int W, const float* __restrict u0,
                                          const float* __restrict u1, const float* __restrict u2,
                                          const float* __restrict v0, const float* __restrict v1,
                                          const float* __restrict v2, const float* __restrict gx,
                                          const float* __restrict gy, const float* __restrict cc,
                                          const float* __restrict id, float* __restrict uo,
                                          float* __restrict vo) {
  jacobi_at(0, 0, std::min(1, W - 1), u0, u1, u2, v0, v1, v2, gx, gy, cc, id, uo, vo);
  for (int x = 1; x < W - 1; ++x)
    jacobi_at(x, x - 1, x + 1, u0, u1, u2, v0, v1, v2, gx, gy, cc, id, uo, vo);
  if (W > 1) jacobi_at(W - 1, W - 2, W - 1, u0, u1, u2, v0, v1, v2, gx, gy, cc, id, uo, vo);
}

void solve_level(const cv::Mat& a, const cv::Mat& b, cv::Mat& u, cv::Mat& v,
                 const HornSchunckOptions& o) {
  const float a2 = static_cast<float>(o.alpha * o.alpha);
  for (int w = 0; w < o.warps; ++w) {
    const cv::Mat bw = warp(b, u, v);
    cv::Mat ax, ay, bx, by;
    cv::Sobel(a, ax, CV_32F, 1, 0, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
    cv::Sobel(a, ay, CV_32F, 0, 1, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
    cv::Sobel(bw, bx, CV_32F, 1, 0, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
    cv::Sobel(bw, by, CV_32F, 0, 1, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
    const cv::Mat ix = 0.5 * (ax + bx), iy = 0.5 * (ay + by);
    // Linearised round the current flow (u0, v0): I_x u + I_y v + c = 0.
    const cv::Mat c = (bw - a) - ix.mul(u) - iy.mul(v);
    cv::Mat inv_den = 1.0 / (ix.mul(ix) + iy.mul(iy) + a2);
    // The Jacobi sweeps, fused (one pass a sweep, rows in parallel: every
    // pixel reads only the last sweep, so the result is the threads' any way).
    const int W = u.cols, H = u.rows;
    cv::Mat u2(u.size(), CV_32F), v2(v.size(), CV_32F);
    // Each sweep's rows in parallel only where a sweep outweighs handing it
    // to the threads (a few hundred thousand pixels; below, one thread).
    const double stripes = std::floor(W * static_cast<double>(H) / 65536.0);
    for (int it = 0; it < o.iterations; ++it) {
      auto sweep = [&](const cv::Range& rows) {
        for (int y = rows.start; y < rows.end; ++y) {
          const int ym = std::max(y - 1, 0), yp = std::min(y + 1, H - 1);
          jacobi_row(W, u.ptr<float>(ym), u.ptr<float>(y), u.ptr<float>(yp), v.ptr<float>(ym),
                     v.ptr<float>(y), v.ptr<float>(yp), ix.ptr<float>(y), iy.ptr<float>(y),
                     c.ptr<float>(y), inv_den.ptr<float>(y), u2.ptr<float>(y), v2.ptr<float>(y));
        }
      };
      if (stripes < 2)
        sweep(cv::Range(0, H));
      else
        cv::parallel_for_(cv::Range(0, H), sweep, stripes);
      std::swap(u, u2);
      std::swap(v, v2);
    }
  }
}

}  // namespace

cv::Mat horn_schunck_flow(const cv::Mat& a_in, const cv::Mat& b_in, const HornSchunckOptions& o) {
  INKFLOW_CHECK(a_in.size() == b_in.size() && !a_in.empty());
  cv::Mat a = to_grey(a_in), b = to_grey(b_in);
  if (o.sigma > 0) {
    cv::GaussianBlur(a, a, {0, 0}, o.sigma);
    cv::GaussianBlur(b, b, {0, 0}, o.sigma);
  }
  std::vector<cv::Mat> pa{a}, pb{b};
  for (int l = 1; l < o.levels; ++l) {
    if (std::min(pa.back().cols, pa.back().rows) < 32) break;
    cv::Mat da, db;
    cv::pyrDown(pa.back(), da);
    cv::pyrDown(pb.back(), db);
    pa.push_back(da);
    pb.push_back(db);
  }
  cv::Mat u = cv::Mat::zeros(pa.back().size(), CV_32F), v = u.clone();
  for (int l = static_cast<int>(pa.size()) - 1; l >= 0; --l) {
    if (u.size() != pa[l].size()) {
      cv::resize(u, u, pa[l].size(), 0, 0, cv::INTER_LINEAR);
      cv::resize(v, v, pa[l].size(), 0, 0, cv::INTER_LINEAR);
      u *= 2.0, v *= 2.0;
    }
    solve_level(pa[l], pb[l], u, v, o);
  }
  cv::Mat out;
  cv::merge(std::vector<cv::Mat>{u, v}, out);
  return out;
}

}  // namespace inkflow
