#include "tests/stroke_extraction/field_scoring.h"

#include <cmath>

namespace inkflow {

FieldScore score_field(const FlowGrid& f, const SyntheticFlow& truth, const cv::Mat& mask) {
  FieldScore s;
  const SynthRock* shedder = nullptr;
  if (truth.whirl)
    for (const auto& r : truth.rocks)
      if (!shedder ||
          distance(r.centre, truth.whirl->centre) < distance(shedder->centre, truth.whirl->centre))
        shedder = &r;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const Vec2 p = f.cell_centre(i, j);
      const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
      if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) continue;
      if (mask.at<unsigned char>(y, x)) continue;
      const Vec2 t = truth.velocity(p);
      if (norm(t) < 1e-6) continue;
      const double a = angle_between_deg(f.at(i, j), t);
      const double err = norm(f.at(i, j)) < 1e-9 ? 90.0 : a;
      s.water_deg += err, ++s.water_cells;
      for (const auto& r : truth.rocks)
        if (distance(p, r.centre) < 2.5 * r.radius) {
          s.rocks_deg += err, ++s.rock_cells;
          break;
        }
      if (truth.whirl && distance(p, truth.whirl->centre) < 4 * truth.whirl->core_radius)
        s.whirl_deg += err, ++s.whirl_cells;
      if (shedder) {
        const double rc = truth.whirl->core_radius;
        if (point_segment_distance(p, shedder->centre, truth.whirl->centre) < rc &&
            distance(p, shedder->centre) > shedder->radius && distance(p, truth.whirl->centre) > rc)
          s.lee_deg += err, ++s.lee_cells;
      }
    }
  if (s.water_cells) s.water_deg /= s.water_cells;
  if (s.rock_cells) s.rocks_deg /= s.rock_cells;
  if (s.whirl_cells) s.whirl_deg /= s.whirl_cells;
  if (s.lee_cells) s.lee_deg /= s.lee_cells;
  return s;
}

FlowGrid uniform_field(const FlowGrid& like, const Vec2& d) {
  FlowGrid u(like.nx, like.ny, like.region);
  const Vec2 g = normalized(d);
  for (std::size_t c = 0; c < u.size(); ++c)
    u.u[c] = static_cast<float>(g.x), u.v[c] = static_cast<float>(g.y);
  return u;
}

}  // namespace inkflow
