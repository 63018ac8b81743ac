#include "core/field/painterly_fluid.h"

#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>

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

struct PainterlyFluid::Impl {
  cv::Mat mask;
  int nx, ny;
  Rect region;
  PainterlyFluidOptions o;
  std::optional<FlowGrid> drive;
  std::optional<VortexOptions> vortices;
  std::vector<unsigned char> solid;
  std::unique_ptr<FluidSolver> solver;
  std::vector<VortexParticle> particles;
  cv::Mat dist;

  std::vector<unsigned char> solids_of(const cv::Mat& m) const {
    return o.barrier ? rasterize_obstacles(m == 0, nx, ny, region)
                     : std::vector<unsigned char>(static_cast<std::size_t>(nx) * ny, 0);
  }
  void make_solver() {
    FluidOptions fo;
    fo.viscosity = o.viscosity;
    fo.vorticity_epsilon = o.epsilon;
    fo.drive_rate = drive ? o.drive_rate : 0.0;
    fo.scribble_rate = 0;
    OpenSides closed;
    closed.left = closed.right = closed.top = closed.bottom = false;
    solver = std::make_unique<FluidSolver>(nx, ny, region, solid, closed, fo);
    if (drive) solver->set_drive(*drive);
  }
};

PainterlyFluid::PainterlyFluid(const cv::Mat& mask, int nx, int ny, const Rect& region,
                               const PainterlyFluidOptions& o, const FlowGrid* drive,
                               const VortexOptions* vortices)
    : impl_(std::make_unique<Impl>()) {
  INKFLOW_CHECK(mask.type() == CV_8UC1 && nx > 0 && ny > 0);
  Impl& m = *impl_;
  m.mask = mask.clone();
  m.nx = nx, m.ny = ny, m.region = region, m.o = o;
  if (drive) {
    INKFLOW_CHECK(drive->nx == nx && drive->ny == ny);
    m.drive = *drive;
  }
  if (vortices) m.vortices = *vortices;
  m.solid = m.solids_of(mask);
  m.make_solver();
  FlowGrid start = smooth_noise(nx, ny, region, o.noise_scale, o.noise, o.seed);
  if (drive)
    for (std::size_t k = 0; k < start.size(); ++k)
      start.u[k] += drive->u[k], start.v[k] += drive->v[k];
  m.solver->set_velocity(start);
  m.solver->project();
  if (vortices) {
    m.particles = seed_vortex_particles(mask, *vortices);
    cv::distanceTransform(mask != 0, m.dist, cv::DIST_L2, cv::DIST_MASK_5);
  }
}

PainterlyFluid::~PainterlyFluid() = default;

void PainterlyFluid::step() {
  Impl& m = *impl_;
  if (!m.particles.empty())
    m.solver->set_force(vortex_force(m.particles, m.nx, m.ny, m.region, m.vortices->epsilon,
                                     m.vortices->core_radius));
  m.solver->clear_scratch();  // the step depends on the state alone (checkpoints)
  m.solver->step();
  if (!m.particles.empty() && m.vortices->advect)
    step_vortex_particles(m.particles, m.solver->velocity(), m.dist, m.mask, 1.0, *m.vortices);
}

FlowGrid PainterlyFluid::field() const {
  const Impl& m = *impl_;
  FlowGrid out = m.solver->velocity();
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const Vec2 c = out.cell_centre(i, j);
      const int x = std::clamp(static_cast<int>(c.x), 0, m.mask.cols - 1);
      const int y = std::clamp(static_cast<int>(c.y), 0, m.mask.rows - 1);
      if (!m.mask.at<uchar>(y, x)) out.set(i, j, {0, 0});
    }
  return out;
}

void PainterlyFluid::set_mask(const cv::Mat& mask) {
  Impl& m = *impl_;
  INKFLOW_CHECK(mask.type() == CV_8UC1 && mask.size() == m.mask.size());
  m.mask = mask.clone();
  if (m.vortices) {
    cv::distanceTransform(mask != 0, m.dist, cv::DIST_L2, cv::DIST_MASK_5);
    // A particle the new border left outside goes to the nearest inside
    // pixel of a small search (or stays, to be pushed by the border).
    for (VortexParticle& q : m.particles) {
      const int x = std::clamp(static_cast<int>(q.position.x), 0, mask.cols - 1);
      const int y = std::clamp(static_cast<int>(q.position.y), 0, mask.rows - 1);
      if (mask.at<uchar>(y, x)) continue;
      double best = 1e18;
      for (int r = 1; r <= 32 && best > 1e17; ++r)
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= mask.cols || yy >= mask.rows || !mask.at<uchar>(yy, xx))
              continue;
            const double d = dx * dx + dy * dy;
            if (d < best) best = d, q.position = {xx + 0.5, yy + 0.5};
          }
    }
  }
  std::vector<unsigned char> solid = m.solids_of(mask);
  if (solid == m.solid) return;
  const FlowGrid velocity = m.solver->velocity();
  const std::vector<float> pressure = m.solver->pressure();
  m.solid = std::move(solid);
  m.make_solver();
  m.solver->set_velocity(velocity);
  m.solver->pressure() = pressure;
  m.solver->project();
}

PainterlyFluid::State PainterlyFluid::state() const {
  const Impl& m = *impl_;
  return {m.solver->u_faces(), m.solver->v_faces(), m.solver->pressure(), m.particles};
}

void PainterlyFluid::set_state(const State& st) {
  Impl& m = *impl_;
  INKFLOW_CHECK(st.u.size() == m.solver->u_faces().size() &&
                st.v.size() == m.solver->v_faces().size() &&
                st.p.size() == m.solver->pressure().size());
  m.solver->u_faces() = st.u;
  m.solver->v_faces() = st.v;
  m.solver->pressure() = st.p;
  m.particles = st.particles;
}

const std::vector<VortexParticle>& PainterlyFluid::particles() const {
  return impl_->particles;
}

FlowGrid painterly_fluid_field(const cv::Mat& mask, int nx, int ny, const Rect& region,
                               const PainterlyFluidOptions& o, const FlowGrid* drive,
                               const VortexOptions* vortices) {
  PainterlyFluid fluid(mask, nx, ny, region, o, drive, vortices);
  for (int s = 0; s < o.steps; ++s) fluid.step();
  return fluid.field();
}

}  // namespace inkflow
