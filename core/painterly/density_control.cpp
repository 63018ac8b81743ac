#include "core/painterly/density_control.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/error.h"

namespace inkflow {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Point = Kernel::Point_2;

constexpr int kCorner = -1, kNew = -2;

/// The loser of a close pair i, j: the younger (ties: the later), or the lower.
int loser_of(int i, int j, const std::vector<double>& ages, const DensityOptions& o) {
  if (o.remove == "lower") return std::min(i, j);
  return ages[i] < ages[j] ? i : ages[j] < ages[i] ? j : std::max(i, j);
}

/// The triangulation of the strokes not gone plus the corners. Strokes at
/// the same point as one already in (CGAL keeps one vertex) are a pair at
/// distance 0: the loser is marked gone at once.
Delaunay triangulate(const std::vector<Vec2>& pts, std::vector<char>& gone,
                     const std::vector<double>& ages, const DensityOptions& o,
                     const cv::Size& image) {
  std::vector<std::pair<Point, int>> in;
  in.reserve(pts.size() + 4);
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (!gone[k]) in.emplace_back(Point(pts[k].x, pts[k].y), static_cast<int>(k));
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{image.width, 0}, std::pair{0, image.height},
                             std::pair{image.width, image.height}})
    in.emplace_back(Point(x, y), kCorner);
  // Hilbert order without CGAL's random shuffle (which draws from a global
  // generator, so a run's triangulation, and with co-circular points its
  // edits, would depend on what ran before: checkpointed runs must resume
  // identically), each point located from the last one inserted.
  CGAL::hilbert_sort(in.begin(), in.end(),
                     CGAL::Spatial_sort_traits_adapter_2<
                         Kernel, CGAL::First_of_pair_property_map<std::pair<Point, int>>>(),
                     CGAL::Hilbert_sort_middle_policy());
  Delaunay dt;
  Delaunay::Face_handle hint;
  for (const auto& [p, id] : in) {
    const std::size_t before = dt.number_of_vertices();
    const Delaunay::Vertex_handle v = dt.insert(p, hint);
    hint = v->face();
    if (dt.number_of_vertices() == before) {  // the same point as v's stroke
      const int old = v->info();
      if (id < 0 || old < 0) {  // on a corner: the stroke goes
        if (id >= 0) gone[id] = 1;
        if (old >= 0) gone[old] = 1, v->info() = id;
        continue;
      }
      const int lose = loser_of(old, id, ages, o);
      gone[lose] = 1;
      v->info() = lose == old ? id : old;
      continue;
    }
    v->info() = id;
  }
  return dt;
}

double area(const Delaunay::Face_handle& f) {
  return std::abs(CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
}

}  // namespace

DensityEdit density_control(const std::vector<Vec2>& centres, const std::vector<double>& ages,
                            const cv::Size& image, const DensityOptions& o) {
  INKFLOW_CHECK(centres.size() == ages.size() && image.width > 0 && image.height > 0);
  DensityEdit out;
  std::vector<char> gone(centres.size(), 0);
  const double d2 = o.min_distance * o.min_distance;
  // Deletions: every pair closer than d_min, found on a grid of d_min cells
  // (exact: such a pair shares a cell or neighbouring ones), shortest first
  // (ties by index: nothing depends on a container's order), each pair's
  // loser going unless one of the pair went already; again until none is
  // left (a stroke gone can leave a pair it was not part of).
  if (o.min_distance > 0) {
    const double cell = o.min_distance;
    const int gw = std::max(1, static_cast<int>(std::ceil(image.width / cell)));
    const int gh = std::max(1, static_cast<int>(std::ceil(image.height / cell)));
    auto cell_of = [&](const Vec2& p) {
      const int cx = std::clamp(static_cast<int>(std::floor(p.x / cell)), 0, gw - 1);
      const int cy = std::clamp(static_cast<int>(std::floor(p.y / cell)), 0, gh - 1);
      return std::pair{cx, cy};
    };
    std::vector<int> head, next(centres.size());
    for (int round = 0; round < 64; ++round) {
      head.assign(static_cast<std::size_t>(gw) * gh, -1);
      for (int k = static_cast<int>(centres.size()) - 1; k >= 0; --k) {
        if (gone[k]) continue;
        const auto [cx, cy] = cell_of(centres[k]);
        const std::size_t c = static_cast<std::size_t>(cy) * gw + cx;
        next[k] = head[c];
        head[c] = k;
      }
      std::vector<std::tuple<double, int, int>> close;
      for (std::size_t i = 0; i < centres.size(); ++i) {
        if (gone[i]) continue;
        const auto [cx, cy] = cell_of(centres[i]);
        for (int y = std::max(0, cy - 1); y <= std::min(gh - 1, cy + 1); ++y)
          for (int x = std::max(0, cx - 1); x <= std::min(gw - 1, cx + 1); ++x)
            for (int j = head[static_cast<std::size_t>(y) * gw + x]; j >= 0; j = next[j]) {
              if (j <= static_cast<int>(i)) continue;
              const Vec2 d = centres[j] - centres[i];
              const double dd = d.x * d.x + d.y * d.y;
              if (dd < d2) close.emplace_back(dd, static_cast<int>(i), j);
            }
      }
      if (close.empty()) break;
      std::sort(close.begin(), close.end());
      for (const auto& [d, i, j] : close) {
        if (gone[i] || gone[j]) continue;
        gone[loser_of(i, j, ages, o)] = 1;
      }
    }
  }
  Delaunay dt = triangulate(centres, gone, ages, o, image);
  for (std::size_t k = 0; k < centres.size(); ++k)
    if (gone[k]) out.removed.push_back(static_cast<int>(k));
  // Insertions: circumcentres of the large triangles, into the same triangulation.
  const double W = image.width, H = image.height;
  for (int round = 0; round < o.max_rounds; ++round) {
    // Each large triangle's circumcentre (pulled inside the image); when that
    // lands within d_min of a stroke, its centroid; for a sliver along the
    // border (its apex close to its long edge), points along the long edge
    // (a quarter, three quarters, then every eighth).
    struct Wanted {
      std::array<Point, 9> candidates;
      std::array<int, 3> tri;
      Delaunay::Vertex_handle near;  // one of its corners: where the searches start
    };
    std::vector<Wanted> wanted;
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
      if (area(f) <= o.max_area) continue;
      const Point c = dt.circumcenter(f);
      const Point p(std::clamp(c.x(), 0.0, W - 1e-3), std::clamp(c.y(), 0.0, H - 1e-3));
      const Point g =
          CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        const int info = f->vertex(k)->info();
        tri[k] = info >= 0 ? info : -1;
      }
      int longest = 0;
      double best = -1;
      for (int k = 0; k < 3; ++k) {
        const double l = CGAL::squared_distance(f->vertex(Delaunay::cw(k))->point(),
                                                f->vertex(Delaunay::ccw(k))->point());
        if (l > best) best = l, longest = k;
      }
      const Point e0 = f->vertex(Delaunay::cw(longest))->point();
      const Point e1 = f->vertex(Delaunay::ccw(longest))->point();
      auto along = [&](double t) {
        return Point(std::clamp(e0.x() + t * (e1.x() - e0.x()), 0.0, W - 1e-3),
                     std::clamp(e0.y() + t * (e1.y() - e0.y()), 0.0, H - 1e-3));
      };
      wanted.push_back({{p, g, along(0.25), along(0.75), along(0.5), along(0.125), along(0.375),
                         along(0.625), along(0.875)},
                        tri,
                        f->vertex(0)});
    }
    if (wanted.empty()) break;
    int added = 0;
    for (const Wanted& w : wanted) {
      for (const Point& p : w.candidates) {
        // Searched from the triangle's corner (its faces may be gone, its
        // vertices stay): a step or two instead of a walk across the image.
        const Delaunay::Face_handle hint = w.near->face();
        const auto near = dt.nearest_vertex(p, hint);
        if (near != nullptr && CGAL::squared_distance(near->point(), p) < d2) continue;
        dt.insert(p, hint)->info() = kNew;
        out.inserted.push_back({p.x(), p.y()});
        out.from.push_back(w.tri);
        ++added;
        break;
      }
    }
    if (added == 0) break;
  }
  return out;
}

}  // namespace inkflow
