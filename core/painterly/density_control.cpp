#include "core/painterly/density_control.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Point = Kernel::Point_2;

constexpr int kCorner = -1, kNew = -2;

Delaunay triangulate(const std::vector<Vec2>& pts, const std::vector<char>& gone,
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
                         Kernel, CGAL::First_of_pair_property_map<std::pair<Point, int>>>());
  Delaunay dt;
  Delaunay::Face_handle hint;
  for (const auto& [p, id] : in) {
    const Delaunay::Vertex_handle v = dt.insert(p, hint);
    v->info() = id;
    hint = v->face();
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
  // Deletions: the closest pairs are Delaunay edges. One triangulation,
  // the losers removed from it, its edges scanned again until none is close.
  Delaunay dt = triangulate(centres, gone, image);
  std::vector<Delaunay::Vertex_handle> handle(centres.size());
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    if (v->info() >= 0) handle[v->info()] = v;
  for (int round = 0; round < 16; ++round) {
    std::vector<int> losers;
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
      const auto a = e->first->vertex(Delaunay::cw(e->second));
      const auto b = e->first->vertex(Delaunay::ccw(e->second));
      const int i = a->info(), j = b->info();
      if (i < 0 || j < 0 || gone[i] || gone[j]) continue;
      if (CGAL::squared_distance(a->point(), b->point()) >= d2) continue;
      int loser;
      if (o.remove == "lower")
        loser = std::min(i, j);
      else
        loser = ages[i] < ages[j] ? i : ages[j] < ages[i] ? j : std::max(i, j);
      gone[loser] = 1;
      losers.push_back(loser);
    }
    if (losers.empty()) break;
    for (int k : losers) dt.remove(handle[k]);
  }
  for (std::size_t k = 0; k < centres.size(); ++k)
    if (gone[k]) out.removed.push_back(static_cast<int>(k));
  // Insertions: circumcentres of the large triangles, into the same triangulation.
  const double W = image.width, H = image.height;
  for (int round = 0; round < o.max_rounds; ++round) {
    // Each large triangle's circumcentre (pulled inside the image); when that
    // lands within d_min of a stroke, its centroid; for a sliver along the
    // border (its apex close to its long edge), points a quarter and three
    // quarters along the long edge.
    std::vector<std::pair<std::array<Point, 4>, std::array<int, 3>>> wanted;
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
      wanted.push_back({{p, g, along(0.25), along(0.75)}, tri});
    }
    if (wanted.empty()) break;
    int added = 0;
    for (const auto& [cands, tri] : wanted) {
      for (const Point& p : cands) {
        const auto near = dt.nearest_vertex(p);
        if (near != nullptr && CGAL::squared_distance(near->point(), p) < d2) continue;
        dt.insert(p)->info() = kNew;
        out.inserted.push_back({p.x(), p.y()});
        out.from.push_back(tri);
        ++added;
        break;
      }
    }
    if (added == 0) break;
  }
  return out;
}

}  // namespace inkflow
