#include "core/animation/boat_wake.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

namespace {

double smooth(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

/// Bilinear value of a grid at continuous grid coordinates (cell centres at
/// integers), clamped to the grid.
Vec2 bilinear(const FlowGrid& f, double x, double y) {
  x = std::clamp(x, 0.0, f.nx - 1.0);
  y = std::clamp(y, 0.0, f.ny - 1.0);
  const int i0 = std::min(static_cast<int>(x), f.nx - 2),
            j0 = std::min(static_cast<int>(y), f.ny - 2);
  const double fx = x - i0, fy = y - j0;
  const int a = f.index(i0, j0), b = a + 1, c = a + f.nx, d = c + 1;
  const double wa = (1 - fx) * (1 - fy), wb = fx * (1 - fy), wc = (1 - fx) * fy, wd = fx * fy;
  return {wa * f.u[a] + wb * f.u[b] + wc * f.u[c] + wd * f.u[d],
          wa * f.v[a] + wb * f.v[b] + wc * f.v[c] + wd * f.v[d]};
}

}  // namespace

BoatMotion::BoatMotion(const Boat& boat, int loop_frames, double fade_frames) : boat_(boat) {
  INKFLOW_CHECK(boat.path.size() >= 2);
  INKFLOW_CHECK(boat.speed > 0);
  path_ = boat.path;
  arc_ = cumulative_arc_length(path_);
  length_ = arc_.back();
  INKFLOW_CHECK(length_ > 0);
  closed_ = distance(path_.front(), path_.back()) <= 2.0;
  speed_ = boat.speed;
  wait_ = std::max(0.0, boat.start);
  loop_ = boat.loop;
  periodic_ = loop_frames > 0;
  if (periodic_) {
    wait_ = 0;
    loop_ = true;
    const double trips = std::max(1.0, std::round(loop_frames / (length_ / speed_)));
    speed_ = trips * length_ / loop_frames;
  }
  start_ = project_onto_polyline(boat.painted_centre, path_, arc_).arc_length;
  fade_ = std::min(length_ / 4, fade_frames * speed_);
  shift_ = Vec2{};
  shift_ = boat.painted_centre - at(0).centre;
}

BoatPose BoatMotion::at(double frame) const {
  // Periodic (the animation loops): frames before 0 (the wake's warm-up) are
  // the previous loop's.
  const double moved = periodic_ ? frame : std::max(0.0, frame - wait_);
  double s = start_ + speed_ * moved;
  bool still = !periodic_ && frame < wait_;
  if (loop_) {
    s = wrap_into_period(s, length_);
  } else {
    still = still || s >= length_;
    s = std::min(s, length_);
  }
  const auto seg = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin() - 1,
                                 0, static_cast<std::ptrdiff_t>(path_.size()) - 2));
  const double len = arc_[seg + 1] - arc_[seg];
  const double t = len > 0 ? (s - arc_[seg]) / len : 0;
  BoatPose p;
  p.centre = path_[seg] * (1 - t) + path_[seg + 1] * t + shift_;
  p.velocity = still ? Vec2{} : normalized(path_[seg + 1] - path_[seg]) * speed_;
  // Fades: at an open path's ends where the boat wraps (loop) or leaves (no loop).
  double to_edge = length_ - s;
  if (loop_) to_edge = std::min(to_edge, s);
  p.opacity = closed_ || fade_ <= 0 ? 1.0 : smooth(to_edge / fade_);
  p.offset = p.centre - boat_.painted_centre;
  return p;
}

std::vector<BoatWake::Footprint> BoatWake::footprints(long long frame) const {
  std::vector<Footprint> out;
  for (const BoatMotion& m : motion_) {
    const BoatPose pose = m.at(static_cast<double>(frame));
    if (pose.opacity <= 0) continue;
    Footprint f;
    f.centre = pose.centre;
    f.radius = m.boat().radius * pose.opacity;
    if (!m.boat().outline.empty()) {
      // A fading boat lets go of the strokes gradually: its footprint shrinks
      // about its centre with its opacity.
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (const Vec2& v : m.boat().outline) {
        f.outline.push_back(pose.centre + (v + pose.offset - pose.centre) * pose.opacity);
        x0 = std::min(x0, f.outline.back().x), x1 = std::max(x1, f.outline.back().x);
        y0 = std::min(y0, f.outline.back().y), y1 = std::max(y1, f.outline.back().y);
      }
      f.outline.push_back(f.outline.front());  // closed, for the projection
      f.box = {static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
               static_cast<int>(std::ceil(x1 - x0)) + 3, static_cast<int>(std::ceil(y1 - y0)) + 3};
    }
    out.push_back(std::move(f));
  }
  return out;
}

bool BoatWake::push_out(const Footprint& f, Vec2& p, double max_step) {
  constexpr double kMargin = 3.0;  // px beyond the rim (about a stroke's half width)
  if (!f.outline.empty()) {
    const Rect& b = f.box;
    if (p.x < b.x - kMargin || p.y < b.y - kMargin || p.x > b.x + b.width + kMargin ||
        p.y > b.y + b.height + kMargin)
      return false;
    // Radially out of the centre (continuous in p, unlike the nearest rim
    // point, which jumps from side to side for points deep inside): to where
    // the ray from the centre through p leaves the outline, plus the margin.
    Vec2 dir = p - f.centre;
    const double len = norm(dir);
    dir = len > 1e-9 ? dir / len : Vec2{1, 0};
    double rim = 0;
    for (std::size_t k = 0; k + 1 < f.outline.size(); ++k) {
      const Vec2 a = f.outline[k] - f.centre, e = f.outline[k + 1] - f.outline[k];
      const double den = cross(dir, e);
      if (std::abs(den) < 1e-12) continue;
      const double t = cross(a, e) / den, u = cross(a, dir) / den;
      if (t > 0 && u >= 0 && u <= 1) rim = std::max(rim, t);
    }
    if (len >= rim + kMargin) return false;
    p += dir * std::min(rim + kMargin - len, max_step);
    return true;
  }
  if (f.radius <= 0) return false;
  const Vec2 at = p - f.centre;
  const double dist = norm(at);
  if (dist >= f.radius) return false;
  p += (dist > 1e-9 ? at / dist : Vec2{1, 0}) * std::min(f.radius - dist, max_step);
  return true;
}

BoatWake::BoatWake(const FlowGrid& field, const std::vector<unsigned char>& solid,
                   std::vector<Boat> boats, int loop_frames, const BoatWakeOptions& options)
    : steady_(field), o_(options), loop_(std::max(0, loop_frames)) {
  INKFLOW_CHECK(!boats.empty());
  INKFLOW_CHECK(field.nx > 0 && field.ny > 0);
  INKFLOW_CHECK(solid.empty() || solid.size() == field.size());
  INKFLOW_CHECK(o_.max_cells >= 8);
  for (const Boat& b : boats) motion_.emplace_back(b, loop_, o_.fade_frames);
  const Rect& r = field.region;
  const double cell = static_cast<double>(std::max(r.width, r.height)) / o_.max_cells;
  const int nx = std::clamp(static_cast<int>(std::ceil(r.width / cell)), 4, o_.max_cells);
  const int ny = std::clamp(static_cast<int>(std::ceil(r.height / cell)), 4, o_.max_cells);
  grid_ = FlowGrid(nx, ny, r);
  solid_.assign(grid_.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = grid_.cell_centre(i, j);
      const Vec2 g = field.to_grid(c);
      const int fi = std::clamp(static_cast<int>(std::lround(g.x)), 0, field.nx - 1);
      const int fj = std::clamp(static_cast<int>(std::lround(g.y)), 0, field.ny - 1);
      solid_[grid_.index(i, j)] = solid.empty() ? 0 : solid[field.index(fi, fj)];
    }
  // The boats' poses repeat with the loop, frames before 0 included, so a
  // warm-up of a few relaxation times forgets the still start.
  if (loop_ > 0) warmup_ = static_cast<int>(std::ceil(o_.warmup_relaxations * o_.return_frames));
  reset();
}

BoatWake::~BoatWake() = default;

void BoatWake::reset() {
  FluidOptions f;
  f.dt = 1;
  f.viscosity = 0;
  f.vorticity_epsilon = o_.vorticity_epsilon;
  f.drive_rate = o_.drive_rate;
  f.scribble_rate = 0;
  f.dynamic_strength = o_.strength;
  OpenSides open;
  open.left = open.right = open.top = open.bottom = true;
  FlowGrid drive(grid_.nx, grid_.ny, grid_.region);
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i)
      drive.set(i, j, solid_[grid_.index(i, j)] ? Vec2{} : steady_.sample(grid_.cell_centre(i, j)));
  for (auto* s : {&with_, &without_}) {
    *s = std::make_unique<FluidSolver>(grid_.nx, grid_.ny, grid_.region, solid_, open, f);
    (*s)->set_drive(drive);
    (*s)->set_velocity(drive);
  }
  steady_w_ = drive;
  disp_ = FlowGrid(grid_.nx, grid_.ny, grid_.region);
  delta_ = disp_;
  scratch_ = disp_;
  t_ = -warmup_;
  now_ = footprints(t_);
  while (t_ < 0) step();
}

void BoatWake::step() {
  std::vector<MovingObject> objects;
  for (const BoatMotion& m : motion_) {
    const BoatPose p = m.at(static_cast<double>(t_));
    if (p.opacity <= 0) continue;
    objects.push_back({p.centre, p.velocity, m.boat().radius * p.opacity});
  }
  with_->set_moving_objects(objects);
  with_->step();
  without_->step();
  const FlowGrid a = with_->velocity(), b = without_->velocity();
  // The boats' effect, kept to their neighbourhood: the pressure spreads a
  // push over the whole region at once, and where the water is slow its tail
  // would carry strokes far over time.
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) {
      const int k = grid_.index(i, j);
      double w = 0;
      const Vec2 x = grid_.cell_centre(i, j);
      for (const auto& ob : objects) {
        const double r = std::max(ob.radius, 1.0);
        const double d = distance(x, ob.centre) / r;
        w = std::max(w, 1.0 - smooth((d - o_.reach_inner) / (o_.reach_outer - o_.reach_inner)));
      }
      delta_.u[k] = static_cast<float>((a.u[k] - b.u[k]) * w);
      delta_.v[k] = static_cast<float>((a.v[k] - b.v[k]) * w);
    }
  // dD/dt along the steady flow = delta(x + D): the strokes keep their
  // steady tracks and the boats' push is added on top (semi-Lagrangian on
  // the wake's grid), relaxing with return_frames.
  const double decay = o_.return_frames > 0 ? std::exp(-1.0 / o_.return_frames) : 0.0;
  const double cw = grid_.cell_width(), ch = grid_.cell_height();
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) {
      const int k = grid_.index(i, j);
      if (solid_[k]) {
        scratch_.u[k] = scratch_.v[k] = 0;
        continue;
      }
      const Vec2 us{steady_w_.u[k], steady_w_.v[k]};
      const Vec2 d = bilinear(disp_, i - us.x / cw, j - us.y / ch);
      const double gx = i + d.x / cw, gy = j + d.y / ch;
      scratch_.set(i, j, (d + bilinear(delta_, gx, gy)) * decay);
    }
  // The water under a boat is the boat: there the water is not carried along
  // but pushed out of the footprint (radially, at the boat's speed), and no
  // water is left inside it (a displaced point inside is moved to the rim),
  // so the strokes part round the boat instead of riding with it.
  for (const auto& ob : objects) {
    const double r = ob.radius;
    const double reach = 2 * r + norm(ob.velocity) + 2 * std::max(cw, ch);
    const int i0 = std::max(0, static_cast<int>((ob.centre.x - reach - grid_.region.x) / cw));
    const int i1 =
        std::min(grid_.nx - 1, static_cast<int>((ob.centre.x + reach - grid_.region.x) / cw));
    const int j0 = std::max(0, static_cast<int>((ob.centre.y - reach - grid_.region.y) / ch));
    const int j1 =
        std::min(grid_.ny - 1, static_cast<int>((ob.centre.y + reach - grid_.region.y) / ch));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const int k = grid_.index(i, j);
        if (solid_[k]) continue;
        const Vec2 x = grid_.cell_centre(i, j);
        const Vec2 us{steady_w_.u[k], steady_w_.v[k]};
        const Vec2 d = bilinear(disp_, i - us.x / cw, j - us.y / ch);
        const Vec2 rel = x + d - ob.centre;
        const double w = std::min(1.0, 1.0 - dot(rel, rel) / (r * r));
        // Behind the boat the soft footprint drags the water along after it;
        // the strokes there are not dragged (they close in from the sides).
        const Vec2 ahead = normalized(ob.velocity);
        const bool behind = dot(rel, ahead) < 0 && norm(rel) < o_.reach_inner * r;
        Vec2 n{scratch_.u[k], scratch_.v[k]};
        if (w > 0 || behind) {
          const double gx = i + d.x / cw, gy = j + d.y / ch;
          const Vec2 push = w > 0 ? normalized(rel) * (w * norm(ob.velocity)) : Vec2{};
          Vec2 du = bilinear(delta_, gx, gy) * (1 - std::max(0.0, w));
          if (behind) du -= ahead * std::max(0.0, dot(du, ahead));
          n = (d + du + push) * decay;
        }
        scratch_.set(i, j, n);
      }
  }
  // No water stays inside a boat: displaced points there are moved out
  // towards its rim, a little faster than the boat moves (so D stays smooth
  // in time; what is still inside is under the boat).
  const std::vector<Footprint> next = footprints(t_ + 1);
  double fastest = 0;
  for (const auto& ob : objects) fastest = std::max(fastest, norm(ob.velocity));
  const double max_step = 2 * fastest + 0.5;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) {
      const int k = grid_.index(i, j);
      const Vec2 x = grid_.cell_centre(i, j);
      Vec2 p = x + Vec2{scratch_.u[k], scratch_.v[k]};
      bool moved = false;
      for (const Footprint& fp : next) moved = push_out(fp, p, max_step) || moved;
      if (moved) scratch_.set(i, j, p - x);
    }
  std::swap(disp_, scratch_);
  ++t_;
  now_ = next;
}

void BoatWake::advance_to(double frame) {
  const long long target = static_cast<long long>(std::floor(frame));
  if (loop_ > 0) {
    long long k = (target - t_) % loop_;
    if (k < 0) k += loop_;
    for (; k > 0; --k) step();
    return;
  }
  if (target < t_) reset();
  while (t_ < target) step();
}

int BoatWake::frame() const {
  if (loop_ <= 0) return static_cast<int>(t_);
  return static_cast<int>(((t_ % loop_) + loop_) % loop_);
}

Vec2 BoatWake::displacement(const Vec2& p) const {
  const Rect& r = grid_.region;
  if (p.x < r.x || p.y < r.y || p.x > r.x + r.width || p.y > r.y + r.height) return {};
  const Vec2 g = grid_.to_grid(p);
  Vec2 d = bilinear(disp_, g.x, g.y);
  // Between the grid's cells D is interpolated: points that land near or
  // just inside a boat's rim are moved out to it (a point deep inside moves
  // at most kReadOutStep, so the map stays smooth; the boat hides it).
  constexpr double kReadOutStep = 1.5;
  Vec2 q = p + d;
  bool moved = false;
  for (const Footprint& fp : now_) moved = push_out(fp, q, kReadOutStep) || moved;
  if (moved) d = q - p;
  return d;
}

void BoatWake::displace(std::vector<StrokeInstance>& instances) const {
  for (auto& in : instances)
    for (Vec2& p : in.skeleton) p += displacement(p);
}

}  // namespace inkflow
