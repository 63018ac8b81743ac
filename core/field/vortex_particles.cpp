#include "core/field/vortex_particles.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/random_stream.h"

namespace inkflow {

Vec2 vortex_velocity(const std::vector<VortexParticle>& particles, const Vec2& x,
                     double core_radius) {
  const double a2 = core_radius * core_radius;
  Vec2 u{0, 0};
  for (const auto& p : particles) {
    const double dx = x.x - p.position.x, dy = x.y - p.position.y;
    const double k = p.strength / (dx * dx + dy * dy + a2);
    u = u + Vec2{-dy * k, dx * k};
  }
  return u;
}

FlowGrid vortex_force(const std::vector<VortexParticle>& particles, int nx, int ny,
                      const Rect& region, double epsilon, double core_radius) {
  FlowGrid f(nx, ny, region);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      f.set(i, j, epsilon * vortex_velocity(particles, f.cell_centre(i, j), core_radius));
  return f;
}

std::vector<VortexParticle> seed_vortex_particles(const cv::Mat& mask, const VortexOptions& o) {
  INKFLOW_CHECK(mask.type() == CV_8UC1);
  std::vector<VortexParticle> out;
  const cv::Rect box = cv::boundingRect(mask != 0);
  if (!o.particles.empty()) {
    for (const VortexParticle& q : o.particles) {
      const int x = static_cast<int>(q.position.x), y = static_cast<int>(q.position.y);
      if (x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x))
        out.push_back(q);
    }
    return out;
  }
  if (box.area() == 0 || o.count <= 0) return out;
  RandomStream rng(stream_key(o.seed, 0x766f7274ULL /* "vort" */));
  for (int tries = 0; static_cast<int>(out.size()) < o.count && tries < 100000; ++tries) {
    const Vec2 p{box.x + rng.uniform() * box.width, box.y + rng.uniform() * box.height};
    if (!mask.at<uchar>(static_cast<int>(p.y), static_cast<int>(p.x))) continue;
    const double sign = o.mixed_signs && out.size() % 2 == 1 ? -1.0 : 1.0;
    out.push_back({p, sign * o.strength});
  }
  return out;
}

void step_vortex_particles(std::vector<VortexParticle>& particles, const FlowGrid& flow,
                           const cv::Mat& dist, const cv::Mat& mask, double dt,
                           const VortexOptions& o) {
  INKFLOW_CHECK(dist.type() == CV_32FC1 && mask.type() == CV_8UC1 && dist.size() == mask.size());
  const double n = o.repulsion_power;
  std::vector<Vec2> move(particles.size(), Vec2{0, 0});
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Vec2 p = particles[k].position;
    Vec2 v = o.advect ? flow.sample(p) : Vec2{0, 0};
    for (std::size_t m = 0; m < particles.size(); ++m) {
      if (m == k) continue;
      const Vec2 d = p - particles[m].position;
      const double r = std::max(1.0, norm(d));
      v = v + (o.repulsion / std::pow(r, n)) * (d * (1.0 / r));
    }
    // Away from the border: up the distance transform's gradient.
    const int x = std::clamp(static_cast<int>(p.x), 1, dist.cols - 2);
    const int y = std::clamp(static_cast<int>(p.y), 1, dist.rows - 2);
    const Vec2 g{0.5 * (dist.at<float>(y, x + 1) - dist.at<float>(y, x - 1)),
                 0.5 * (dist.at<float>(y + 1, x) - dist.at<float>(y - 1, x))};
    const double d = std::max(1.0, static_cast<double>(dist.at<float>(y, x)));
    if (norm(g) > 1e-6) v = v + (o.border_repulsion / std::pow(d, n)) * normalized(g);
    move[k] = v * dt;
  }
  for (std::size_t k = 0; k < particles.size(); ++k) {
    // At most a few pixels a step, and never out of the region.
    Vec2 step = move[k];
    const double len = norm(step);
    if (len > 4) step = step * (4 / len);
    const Vec2 q = particles[k].position + step;
    const int qx = static_cast<int>(q.x), qy = static_cast<int>(q.y);
    if (qx >= 0 && qy >= 0 && qx < mask.cols && qy < mask.rows && mask.at<uchar>(qy, qx))
      particles[k].position = q;
  }
}

}  // namespace inkflow
