#include "tests/stroke_extraction/extraction_scoring.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inkflow::testing {
namespace {

struct Box {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  void add(const Vec2& p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  bool near(const Box& o, double m) const {
    return x0 - m <= o.x1 && o.x0 - m <= x1 && y0 - m <= o.y1 && o.y0 - m <= y1;
  }
};

struct Nearest {
  double d = std::numeric_limits<double>::infinity();
  double t_width = 0;  // true width at the foot
};

Nearest nearest_on(const Vec2& p, const Polyline& line, const std::vector<double>& width) {
  Nearest best;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    double t = 0;
    const double d = point_segment_distance(p, line[i], line[i + 1], &t);
    if (d < best.d) {
      best.d = d;
      best.t_width = width[i] + t * (width[i + 1] - width[i]);
    }
  }
  if (line.size() == 1) best = {distance(p, line[0]), width[0]};
  return best;
}

double nearest_dist(const Vec2& p, const Polyline& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, point_segment_distance(p, line[i], line[i + 1]));
  return best;
}

}  // namespace

ExtractionScore score_extraction(const std::vector<SynthStroke>& truth,
                                 const std::vector<SkeletalStroke>& found) {
  ExtractionScore sc;
  sc.true_strokes = static_cast<int>(truth.size());
  sc.extracted = static_cast<int>(found.size());
  std::vector<Box> tb(truth.size()), eb(found.size());
  std::vector<Polyline> ep(found.size());
  std::vector<std::vector<double>> ew(found.size());
  for (std::size_t i = 0; i < truth.size(); ++i)
    for (const auto& p : truth[i].centreline) tb[i].add(p);
  for (std::size_t j = 0; j < found.size(); ++j) {
    // 1 px samples of the extracted skeleton with interpolated widths.
    const auto& s = found[j];
    const auto arc = cumulative_arc_length(s.skeleton);
    const int n = std::max(1, static_cast<int>(std::ceil(arc.back())));
    std::size_t seg = 0;
    for (int k = 0; k <= n; ++k) {
      const double a = arc.back() * k / n;
      while (seg + 2 < s.skeleton.size() && arc[seg + 1] < a) ++seg;
      if (s.skeleton.size() == 1) {
        ep[j].push_back(s.skeleton[0]);
        ew[j].push_back(s.width[0]);
        break;
      }
      const double len = arc[seg + 1] - arc[seg];
      const double t = len > 0 ? std::clamp((a - arc[seg]) / len, 0.0, 1.0) : 0.0;
      ep[j].push_back(s.skeleton[seg] + (s.skeleton[seg + 1] - s.skeleton[seg]) * t);
      ew[j].push_back(s.width[seg] + (s.width[seg + 1] - s.width[seg]) * t);
    }
    for (const auto& p : ep[j]) eb[j].add(p);
  }
  std::vector<char> correct(found.size(), 0);
  double cl_sum = 0, w_sum = 0, b_sum = 0;
  long cl_n = 0;
  // on[j][i]: fraction of extracted j lying on true i.
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto& T = truth[i];
    double best_cover = -1;
    std::size_t best_j = found.size();
    for (std::size_t j = 0; j < found.size(); ++j) {
      if (!tb[i].near(eb[j], 12)) continue;
      int on = 0;
      for (const auto& p : ep[j]) {
        const auto nn = nearest_on(p, T.centreline, T.width);
        if (nn.d <= 3.0 + nn.t_width / 2) ++on;
      }
      const double on_frac = static_cast<double>(on) / ep[j].size();
      if (on_frac >= 0.7) correct[j] = 1;
      if (on_frac < 0.5) continue;
      int covered = 0;
      for (std::size_t k = 0; k < T.centreline.size(); ++k)
        if (nearest_dist(T.centreline[k], ep[j]) <= 3.0 + T.width[k] / 2) ++covered;
      const double cover = static_cast<double>(covered) / T.centreline.size();
      if (cover > best_cover) {
        best_cover = cover;
        best_j = j;
      }
    }
    if (best_cover >= 0.7) {
      ++sc.recovered;
      for (std::size_t k = 0; k < ep[best_j].size(); ++k) {
        const auto nn = nearest_on(ep[best_j][k], T.centreline, T.width);
        if (nn.d <= 3.0 + nn.t_width / 2) {
          cl_sum += nn.d;
          w_sum += std::abs(ew[best_j][k] - nn.t_width);
          b_sum += ew[best_j][k] - nn.t_width;
          ++cl_n;
        }
      }
    }
  }
  for (char c : correct) sc.correct += c;
  sc.precision = sc.extracted ? static_cast<double>(sc.correct) / sc.extracted : 0.0;
  sc.recall = sc.true_strokes ? static_cast<double>(sc.recovered) / sc.true_strokes : 0.0;
  sc.f1 = sc.precision + sc.recall > 0 ? 2 * sc.precision * sc.recall / (sc.precision + sc.recall)
                                       : 0.0;
  sc.centreline_error = cl_n ? cl_sum / cl_n : 0.0;
  sc.width_error = cl_n ? w_sum / cl_n : 0.0;
  sc.width_bias = cl_n ? b_sum / cl_n : 0.0;
  return sc;
}

}  // namespace inkflow::testing
