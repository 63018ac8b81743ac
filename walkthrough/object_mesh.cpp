// The only translation unit that includes CGAL's 2D mesher (it costs ~12 s
// and ~900 MB to compile).
#include "walkthrough/object_mesh.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/polygon_mask.h"

namespace inkflow {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Mesher = CGAL::Delaunay_mesher_2<Cdt, Criteria>;
using Point = Cdt::Point;

double angle_at(const Vec2& a, const Vec2& b, const Vec2& c) {
  // Interior angle at b of the corner a-b-c, degrees.
  const Vec2 u = a - b, v = c - b;
  const double nu = norm(u), nv = norm(v);
  if (nu < 1e-12 || nv < 1e-12) return 180.0;
  return std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0)) * 180.0 / M_PI;
}

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

}  // namespace

double ObjectMesh::min_angle_deg() const {
  double best = 180;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
      best = std::min(best,
                      angle_at(vertices[t[(k + 2) % 3]], vertices[t[k]], vertices[t[(k + 1) % 3]]));
  return best;
}

Polyline chamfer_sharp_corners(const Polyline& outline, double chamfer) {
  const std::size_t n = outline.size();
  Polyline out;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& prev = outline[(k + n - 1) % n];
    const Vec2& p = outline[k];
    const Vec2& next = outline[(k + 1) % n];
    // Convex corners only (a reflex corner's interior angle exceeds 180).
    const double a = angle_at(prev, p, next);
    if (a >= 60.0) {
      out.push_back(p);
      continue;
    }
    const double c = std::min({chamfer, 0.3 * distance(p, prev), 0.3 * distance(p, next)});
    out.push_back(p + normalized(prev - p) * c);
    out.push_back(p + normalized(next - p) * c);
  }
  return out;
}

std::vector<std::array<Vec2, 2>> edge_constraints(const cv::Mat& painting, const Polyline& outline,
                                                  const ObjectMeshOptions& o) {
  cv::Mat grey;
  if (painting.channels() == 3)
    cv::cvtColor(painting, grey, cv::COLOR_BGR2GRAY);
  else
    grey = painting;
  cv::Mat edges;
  cv::Canny(grey, edges, o.canny_low, o.canny_high);
  // Only well inside the outline.
  cv::Mat inside = polygon_mask(outline, grey.size());
  const int r = static_cast<int>(std::ceil(o.clearance)) + 1;
  cv::erode(inside, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
  edges &= inside;
  std::vector<std::vector<cv::Point>> chains;
  cv::findContours(edges, chains, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  std::vector<std::array<Vec2, 2>> kept;
  auto clear_of_all = [&](const Vec2& a, const Vec2& b, int skip) {
    for (int i = 0; i < static_cast<int>(kept.size()); ++i)
      if (i != skip && segment_distance(a, b, kept[i][0], kept[i][1]) < o.clearance) return false;
    for (std::size_t k = 0; k < outline.size(); ++k)
      if (segment_distance(a, b, outline[k], outline[(k + 1) % outline.size()]) < o.clearance)
        return false;
    return true;
  };
  for (const auto& chain : chains) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(chain, simple, o.edge_epsilon, false);
    // Pieces split at turns sharper than 60 degrees.
    std::vector<Polyline> pieces(1);
    for (std::size_t k = 0; k < simple.size(); ++k) {
      const Vec2 p(simple[k].x + 0.5, simple[k].y + 0.5);
      Polyline& cur = pieces.back();
      if (cur.size() >= 2 && angle_at(cur[cur.size() - 2], cur.back(), p) < 60.0)
        pieces.push_back({cur.back()});
      pieces.back().push_back(p);
    }
    for (const Polyline& piece : pieces) {
      if (piece.size() < 2 || polyline_length(piece) < o.min_edge_length) continue;
      int previous = -1;  // the kept segment this one continues (shares an endpoint with)
      for (std::size_t k = 0; k + 1 < piece.size(); ++k) {
        Vec2 a = piece[k], b = piece[k + 1];
        // A piece's first point is the previous piece's last: keep clear of it.
        if (k == 0 && previous < 0 && pieces.size() > 1) a = a + normalized(b - a) * o.clearance;
        if (distance(a, b) < 2.0) {
          previous = -1;
          continue;
        }
        if (clear_of_all(a, b, previous)) {
          kept.push_back({a, b});
          previous = static_cast<int>(kept.size()) - 1;
        } else {
          previous = -1;
        }
      }
    }
  }
  return kept;
}

ObjectMesh mesh_object(const cv::Mat& painting, const Polyline& outline, const ObjectMeshOptions& o,
                       const std::string& name) {
  if (outline.size() < 3) throw InputError(name, "an outline needs at least 3 points");
  if (polygon_self_intersects(outline)) throw InputError(name, "the outline crosses itself");
  if (std::abs(polygon_area(outline)) < 1.0) throw InputError(name, "the outline has no area");
  ObjectMesh m;
  m.outline = chamfer_sharp_corners(outline);
  m.constraints = edge_constraints(painting, m.outline, o);
  Cdt cdt;
  const std::size_t n = m.outline.size();
  std::vector<Cdt::Vertex_handle> ring;
  for (const Vec2& p : m.outline) ring.push_back(cdt.insert(Point(p.x, p.y)));
  for (std::size_t k = 0; k < n; ++k) cdt.insert_constraint(ring[k], ring[(k + 1) % n]);
  for (const auto& s : m.constraints)
    cdt.insert_constraint(Point(s[0].x, s[0].y), Point(s[1].x, s[1].y));
  const double b = std::pow(std::sin(o.min_angle_deg * M_PI / 180.0), 2);
  Mesher mesher(cdt, Criteria(b, o.max_edge));
  mesher.init(false);  // the domain: what the outline encloses
  while (!mesher.is_refinement_done() &&
         static_cast<int>(cdt.number_of_vertices()) < o.max_vertices)
    mesher.step_by_step_refine_mesh();
  // In-domain faces, with positive signed area in painting-pixel numbers.
  std::map<Cdt::Vertex_handle, int> index;
  auto id = [&](Cdt::Vertex_handle v) {
    const auto it = index.find(v);
    if (it != index.end()) return it->second;
    const int i = static_cast<int>(m.vertices.size());
    m.vertices.push_back({v->point().x(), v->point().y()});
    index.emplace(v, i);
    return i;
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    m.triangles.push_back({id(f->vertex(0)), id(f->vertex(1)), id(f->vertex(2))});
  }
  return m;
}

}  // namespace inkflow
