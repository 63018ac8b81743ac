#include "core/field/build_field.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/json_io.h"
#include "core/polygon_mask.h"

namespace inkflow {

FluidOptions steady_fluid_options() {
  FluidOptions o;
  o.vorticity_epsilon = 0.05;
  o.viscosity = 0.5;
  o.drive_rate = 1.0;
  return o;
}

nlohmann::json FieldResult::to_json() const {
  auto sing = [](const std::vector<Singularity>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& s : v)
      a.push_back({{"position", {s.position.x, s.position.y}},
                   {"kind", to_string(s.kind)},
                   {"index", s.index}});
    return a;
  };
  nlohmann::json regs = nlohmann::json::array();
  for (const auto& r : regions)
    regs.push_back({{"centre", {r.centre.x, r.centre.y}},
                    {"radius", r.radius},
                    {"spin", r.spin},
                    {"radiant", r.radiant},
                    {"strokes", r.strokes}});
  return {{"initial_singularities", sing(initial_singularities)},
          {"circulating_regions", regs},
          {"singularities", sing(singularities)},
          {"fluid_steps", fluid_steps},
          {"crease_cells", laplacian.crease_cells},
          {"laplacian_solved_cells", laplacian.solved_cells}};
}

cv::Mat obstacle_mask_from_strokes(const StrokeSet& s) {
  cv::Mat m = cv::Mat::zeros(s.image_height, s.image_width, CV_8U);
  for (const auto& ob : s.obstacles) fill_polygon(m, ob.outline);
  return m;
}

namespace {

/// Obstacle cells of components (4-connected) that touch the grid's edge.
std::vector<unsigned char> bank_cells(const std::vector<unsigned char>& solid, int nx, int ny) {
  std::vector<unsigned char> bank(solid.size(), 0);
  std::vector<int> stack;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i != 0 && j != 0 && i != nx - 1 && j != ny - 1) continue;
      const int c = j * nx + i;
      if (!solid[c] || bank[c]) continue;
      bank[c] = 1;
      stack.push_back(c);
      while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        const int x = k % nx, y = k / nx;
        const int nb[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
        for (const auto& q : nb) {
          if (q[0] < 0 || q[1] < 0 || q[0] >= nx || q[1] >= ny) continue;
          const int m = q[1] * nx + q[0];
          if (solid[m] && !bank[m]) bank[m] = 1, stack.push_back(m);
        }
      }
    }
  return bank;
}

/// Fades the component of the flow into the banks to 0 at them over layer
/// pixels (weight (1 - d / layer)^2), and zeroes the bank cells.
void bank_boundary_layer(FlowGrid& f, const std::vector<unsigned char>& bank, double layer) {
  cv::Mat free_cells(f.ny, f.nx, CV_8U);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i)
      free_cells.at<unsigned char>(j, i) = bank[f.index(i, j)] ? 0 : 255;
  // Distance in painting pixels: scale the grid to square pixels first.
  const double sx = f.cell_width(), sy = f.cell_height();
  const double s = std::min(sx, sy);
  cv::Mat big, dist;
  cv::resize(free_cells, big, cv::Size(), sx / s, sy / s, cv::INTER_NEAREST);
  cv::distanceTransform(big, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  dist *= s;
  auto d_at = [&](double gx, double gy) {
    const int x = std::clamp(static_cast<int>((gx + 0.5) * sx / s), 0, dist.cols - 1);
    const int y = std::clamp(static_cast<int>((gy + 0.5) * sy / s), 0, dist.rows - 1);
    return static_cast<double>(dist.at<float>(y, x));
  };
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const std::size_t c = f.index(i, j);
      if (bank[c]) {
        f.u[c] = f.v[c] = 0;
        continue;
      }
      const double d = d_at(i, j);
      if (d >= layer) continue;
      // Normal: the distance gradient (away from the bank).
      Vec2 n{(d_at(i + 1, j) - d_at(i - 1, j)) / (2 * sx),
             (d_at(i, j + 1) - d_at(i, j - 1)) / (2 * sy)};
      if (norm(n) < 1e-9) continue;
      n = normalized(n);
      const Vec2 v = f.at(i, j);
      const double into = std::min(0.0, dot(v, n));  // only flow towards the bank
      const double w = (1 - d / layer) * (1 - d / layer);
      f.set(i, j, v - n * (w * into));
    }
}

/// Weight of the nearest scribble at each cell centre: 1 - distance /
/// radius, 0 beyond every scribble's radius.
std::vector<float> scribble_cell_weights(const FlowGrid& g,
                                         const std::vector<Scribble>& scribbles) {
  std::vector<float> w(g.size(), 0.f);
  for (const Scribble& s : scribbles) {
    if (s.path.size() < 2 || !(s.radius > 0)) continue;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec2 q = g.cell_centre(i, j);
        double best = 1e300;
        for (std::size_t k = 0; k + 1 < s.path.size(); ++k) {
          const Vec2 a = s.path[k], d = s.path[k + 1] - a;
          const double l2 = dot(d, d);
          const double t = l2 > 0 ? std::clamp(dot(q - a, d) / l2, 0.0, 1.0) : 0.0;
          const Vec2 e = q - (a + d * t);
          best = std::min(best, dot(e, e));
        }
        const double d = std::sqrt(best);
        if (d < s.radius) {
          float& c = w[g.index(i, j)];
          c = std::max(c, static_cast<float>(1 - d / s.radius));
        }
      }
  }
  return w;
}

/// The options stage 1 (initial field, singularities, circulating regions)
/// depends on.
nlohmann::json stage_one_key(const FieldOptions& o) {
  return {{"grid", {o.nx, o.ny}},
          {"direction", {o.direction.x, o.direction.y}},
          {"relation", to_string(o.relation)},
          {"whirls", o.whirls},
          {"strength_after_projection", o.strength_after_projection},
          {"initial", options_to_json(o.initial)},
          {"singularities", options_to_json(o.singularities)},
          {"circulation", options_to_json(o.circulation)},
          {"arcs", options_to_json(o.arcs)}};
}

}  // namespace

FieldBuilder::FieldBuilder(const StrokeSet& strokes, const Rect& region, const cv::Mat& mask,
                           const FieldOptions& o, ProgressSink& progress)
    : region_(region), key_(stage_one_key(o)) {
  INKFLOW_CHECK(o.nx >= 2 && o.ny >= 2);
  INKFLOW_CHECK(!region.empty());
  FieldResult& r = base_;
  r.solid = rasterize_obstacles(mask, o.nx, o.ny, region);
  r.banks = bank_cells(r.solid, o.nx, o.ny);
  // The obstacles that are walls of the projection.
  walls_ = r.solid;
  if (o.bank_layer > 0)
    for (std::size_t c = 0; c < walls_.size(); ++c) walls_[c] = r.solid[c] && !r.banks[c];
  progress.report("field", 0.0);
  r.initial = build_initial_field(strokes.strokes, o.nx, o.ny, region, r.solid, o.direction,
                                  o.relation, o.initial);
  progress.report("field", 0.1);
  r.initial_singularities = find_singularities(r.initial.axial, true, r.solid, o.singularities);
  if (o.whirls) {
    std::vector<Vec2> centres;
    for (const auto& ob : strokes.obstacles) {
      Vec2 c{0, 0};
      for (const auto& p : ob.outline) c += p;
      if (!ob.outline.empty()) centres.push_back(c / static_cast<double>(ob.outline.size()));
    }
    if (!mask.empty() && strokes.obstacles.empty()) {
      // Obstacle centres from the mask's components.
      cv::Mat labels, stats, cents;
      const int n = cv::connectedComponentsWithStats(mask > 0, labels, stats, cents);
      for (int k = 1; k < n; ++k)
        centres.push_back({cents.at<double>(k, 0), cents.at<double>(k, 1)});
    }
    r.regions = find_circulating_regions(r.initial_singularities, r.initial.axial, r.initial.field,
                                         strokes.strokes, centres, o.direction, o.circulation);
    r.regions = regions_from_arcs(find_arc_strokes(strokes.strokes, region, o.arcs), r.regions,
                                  r.initial.field, r.solid, centres, o.direction, o.arcs);
  }
  progress.report("field", 0.2);
  // The drive: the initial field, or its directions at speed S_field.
  drive_ = r.initial.field;
  strength_.assign(drive_.size(), 1.f);
  if (o.strength_after_projection) {
    const double s_field = o.initial.strength_scale;
    for (std::size_t c = 0; c < drive_.size(); ++c) {
      const double m = std::hypot(drive_.u[c], drive_.v[c]);
      if (m <= 0) continue;
      strength_[c] = static_cast<float>(m / s_field);
      drive_.u[c] = static_cast<float>(drive_.u[c] / m * s_field);
      drive_.v[c] = static_cast<float>(drive_.v[c] / m * s_field);
    }
  }
}

bool FieldBuilder::compatible(const FieldOptions& o) const {
  return stage_one_key(o) == key_;
}

FieldResult FieldBuilder::build(const FieldEdits& edits, const FieldOptions& o,
                                ProgressSink& progress, bool warm, int max_steps) {
  INKFLOW_CHECK(compatible(o));
  FieldResult r = base_;
  for (const CirculatingRegion& w : edits.whirls) {
    r.regions.push_back(w);
    r.regions.back().placed = true;
  }
  // Cells under a scribble take its direction and speed as the user drew
  // them: no smoothing towards V_global, no strength of the strokes.
  const std::vector<float> scribbled = scribble_cell_weights(drive_, edits.scribbles);
  FlowGrid field = drive_;
  if (o.navier_stokes) {
    FluidSolver fs(o.nx, o.ny, region_, walls_, open_sides_for(o.direction), o.fluid);
    fs.set_drive(drive_);
    fs.set_velocity(warm && last_.size() == drive_.size() ? last_ : drive_);
    fs.set_scribbles(edits.scribbles);
    struct Sub final : ProgressSink {
      ProgressSink& p;
      explicit Sub(ProgressSink& q) : p(q) {}
      void report(std::string_view, double f) override { p.report("field", 0.2 + 0.6 * f); }
    } sub(progress);
    r.fluid_steps =
        fs.run_to_steady_state(o.steady_tolerance, max_steps >= 0 ? max_steps : o.max_steps, sub);
    field = fs.velocity();
    last_ = field;
  }
  progress.report("field", 0.8);
  const std::vector<unsigned char> circ = circulating_mask(field, r.regions);
  if (!r.regions.empty()) synthesize_circulating_field(field, r.regions, r.solid, o.whirl);
  std::vector<unsigned char> skip(field.size(), 0);
  for (std::size_t c = 0; c < skip.size(); ++c) skip[c] = r.solid[c] || circ[c] || scribbled[c] > 0;
  if (o.tensor_smoothing) tensor_smooth(field, o.direction, skip, o.tensor);
  progress.report("field", 0.9);
  if (o.laplacian_smoothing)
    r.laplacian = laplacian_smooth_creases(field, r.solid, circ, o.laplacian);
  if (o.strength_after_projection)
    for (std::size_t c = 0; c < field.size(); ++c) {
      if (circ[c]) continue;  // whirls have their own speed
      const float s = strength_[c] + scribbled[c] * (1.f - strength_[c]);
      field.u[c] *= s;
      field.v[c] *= s;
    }
  if (o.bank_layer > 0) bank_boundary_layer(field, r.banks, o.bank_layer);
  // Frozen water stands still; the global speed scales the rest.
  const std::vector<unsigned char> frozen =
      edits.freeze.empty() ? std::vector<unsigned char>()
                           : rasterize_obstacles(edits.freeze, o.nx, o.ny, region_);
  for (std::size_t c = 0; c < field.size(); ++c) {
    const float k = !frozen.empty() && frozen[c] ? 0.f : static_cast<float>(o.speed);
    field.u[c] *= k;
    field.v[c] *= k;
  }
  r.singularities = find_singularities(field, false, r.solid, o.singularities);
  r.field = std::move(field);
  progress.report("field", 1.0);
  return r;
}

FieldResult build_field(const StrokeSet& strokes, const Rect& region, const cv::Mat& mask,
                        const FieldEdits& edits, const FieldOptions& o, ProgressSink& progress) {
  FieldBuilder b(strokes, region, mask, o, progress);
  return b.build(edits, o, progress);
}

}  // namespace inkflow
