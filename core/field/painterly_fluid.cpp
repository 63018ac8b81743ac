#include "core/field/painterly_fluid.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/random_stream.h"

namespace inkflow {

namespace {

/// Seeded noise of correlation length scale (px), each component of unit
/// standard deviation before scaling by speed.
FlowGrid smooth_noise(int nx, int ny, const Rect& region, double scale, double speed,
                      std::uint64_t seed) {
  FlowGrid g(nx, ny, region);
  RandomStream rng(stream_key(seed, 0x6e6f6973ULL /* "nois" */));
  cv::Mat u(ny, nx, CV_32F), v(ny, nx, CV_32F);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      u.at<float>(j, i) = static_cast<float>(rng.normal()),
                     v.at<float>(j, i) = static_cast<float>(rng.normal());
  const double sigma = std::max(0.5, scale / g.cell_width());
  for (cv::Mat* m : {&u, &v}) {
    cv::GaussianBlur(*m, *m, {0, 0}, sigma, sigma, cv::BORDER_REFLECT);
    cv::Scalar mean, sd;
    cv::meanStdDev(*m, mean, sd);
    if (sd[0] > 1e-9) *m = (*m - mean[0]) * (speed / sd[0]);
  }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) g.set(i, j, {u.at<float>(j, i), v.at<float>(j, i)});
  return g;
}

}  // namespace

FlowGrid painterly_fluid_field(const cv::Mat& mask, int nx, int ny, const Rect& region,
                               const PainterlyFluidOptions& o, const FlowGrid* drive,
                               const VortexOptions* vortices) {
  INKFLOW_CHECK(mask.type() == CV_8UC1 && nx > 0 && ny > 0);
  const cv::Mat outside = mask == 0;
  const std::vector<unsigned char> solid =
      o.barrier ? rasterize_obstacles(outside, nx, ny, region)
                : std::vector<unsigned char>(static_cast<std::size_t>(nx) * ny, 0);
  FluidOptions fo;
  fo.viscosity = o.viscosity;
  fo.vorticity_epsilon = o.epsilon;
  fo.drive_rate = drive ? o.drive_rate : 0.0;
  fo.scribble_rate = 0;
  OpenSides closed;
  closed.left = closed.right = closed.top = closed.bottom = false;
  FluidSolver solver(nx, ny, region, solid, closed, fo);
  FlowGrid start = smooth_noise(nx, ny, region, o.noise_scale, o.noise, o.seed);
  if (drive) {
    INKFLOW_CHECK(drive->nx == nx && drive->ny == ny);
    for (std::size_t k = 0; k < start.size(); ++k)
      start.u[k] += drive->u[k], start.v[k] += drive->v[k];
    solver.set_drive(*drive);
  }
  solver.set_velocity(start);
  solver.project();
  std::vector<VortexParticle> particles;
  cv::Mat dist;
  if (vortices) {
    particles = seed_vortex_particles(mask, *vortices);
    cv::distanceTransform(mask != 0, dist, cv::DIST_L2, cv::DIST_MASK_5);
  }
  for (int s = 0; s < o.steps; ++s) {
    if (!particles.empty())
      solver.set_force(
          vortex_force(particles, nx, ny, region, vortices->epsilon, vortices->core_radius));
    solver.step();
    if (!particles.empty() && vortices->advect)
      step_vortex_particles(particles, solver.velocity(), dist, mask, 1.0, *vortices);
  }
  FlowGrid out = solver.velocity();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = out.cell_centre(i, j);
      const int x = std::clamp(static_cast<int>(c.x), 0, mask.cols - 1);
      const int y = std::clamp(static_cast<int>(c.y), 0, mask.rows - 1);
      if (!mask.at<uchar>(y, x)) out.set(i, j, {0, 0});
    }
  return out;
}

}  // namespace inkflow
