#include "core/field/laplacian_smoothing.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <cmath>
#include <map>

#include "core/error.h"

namespace inkflow {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Point = Kernel::Point_2;
}  // namespace

std::vector<unsigned char> find_creases(const FlowGrid& f, const std::vector<unsigned char>& solid,
                                        double crease_deg) {
  std::vector<unsigned char> crease(f.size(), 0);
  const double cmin = std::cos(crease_deg * 3.14159265358979323846 / 180.0);
  auto usable = [&](std::size_t c) {
    return (solid.empty() || !solid[c]) && (f.u[c] != 0 || f.v[c] != 0);
  };
  for (int j = 0; j + 1 < f.ny; ++j)
    for (int i = 0; i + 1 < f.nx; ++i) {
      const std::size_t c[4] = {static_cast<std::size_t>(f.index(i, j)),
                                static_cast<std::size_t>(f.index(i + 1, j)),
                                static_cast<std::size_t>(f.index(i, j + 1)),
                                static_cast<std::size_t>(f.index(i + 1, j + 1))};
      bool hit = false;
      for (int a = 0; a < 4 && !hit; ++a)
        for (int b = a + 1; b < 4 && !hit; ++b) {
          if (!usable(c[a]) || !usable(c[b])) continue;
          const double d = f.u[c[a]] * f.u[c[b]] + f.v[c[a]] * f.v[c[b]];
          const double m = std::hypot(f.u[c[a]], f.v[c[a]]) * std::hypot(f.u[c[b]], f.v[c[b]]);
          if (d < cmin * m) hit = true;
        }
      if (hit)
        for (auto k : c) crease[k] = 1;
    }
  return crease;
}

LaplacianSmoothingReport laplacian_smooth_creases(FlowGrid& f,
                                                  const std::vector<unsigned char>& solid,
                                                  const std::vector<unsigned char>& keep,
                                                  const LaplacianSmoothingOptions& o) {
  LaplacianSmoothingReport rep;
  const int nx = f.nx, ny = f.ny;
  const std::vector<unsigned char> crease = find_creases(f, solid, o.crease_deg);
  auto fixed_cell = [&](std::size_t c) {
    return (!solid.empty() && solid[c]) || (!keep.empty() && keep[c]);
  };
  // Grow the crease region by N_Laplacian (square neighbourhood).
  std::vector<unsigned char> region(f.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!crease[f.index(i, j)]) continue;
      ++rep.crease_cells;
      for (int dj = -o.grow; dj <= o.grow; ++dj)
        for (int di = -o.grow; di <= o.grow; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
          const std::size_t c = f.index(a, b);
          if (!fixed_cell(c)) region[c] = 1;
        }
    }
  // Unknowns and the ring of fixed cells round them.
  std::vector<int> unknown(f.size(), -1);
  std::vector<std::pair<Point, int>> pts;
  int m = 0;
  std::vector<unsigned char> in_mesh(f.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = f.index(i, j);
      if (!region[c]) continue;
      unknown[c] = m++;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
          in_mesh[f.index(a, b)] = 1;
        }
    }
  rep.solved_cells = m;
  if (m == 0) return rep;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = f.index(i, j);
      if (!in_mesh[c]) continue;
      const Vec2 p = f.cell_centre(i, j);
      pts.emplace_back(Point(p.x, p.y), static_cast<int>(c));
    }
  Delaunay dt;
  dt.insert(pts.begin(), pts.end());
  // Mean-value weights: w_ij = (tan(alpha/2) + tan(beta/2)) / |x_j - x_i|,
  // alpha, beta the angles at x_i of the triangles on either side of edge ij.
  std::vector<std::map<int, double>> weights(m);
  auto pos = [&](int c) { return f.cell_centre(c % nx, c / nx); };
  for (auto fit = dt.finite_faces_begin(); fit != dt.finite_faces_end(); ++fit) {
    int idx[3];
    for (int k = 0; k < 3; ++k) idx[k] = fit->vertex(k)->info();
    for (int k = 0; k < 3; ++k) {
      const int i = idx[k];
      const int r = unknown[i];
      if (r < 0) continue;
      const Vec2 xi = pos(i);
      const Vec2 ej = pos(idx[(k + 1) % 3]) - xi, ek = pos(idx[(k + 2) % 3]) - xi;
      const double lj = norm(ej), lk = norm(ek);
      if (lj <= 0 || lk <= 0) continue;
      const double ang = std::acos(std::clamp(dot(ej, ek) / (lj * lk), -1.0, 1.0));
      const double t = std::tan(0.5 * ang);
      weights[r][idx[(k + 1) % 3]] += t / lj;
      weights[r][idx[(k + 2) % 3]] += t / lk;
    }
  }
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for (std::size_t c = 0; c < f.size(); ++c) {
    const int r = unknown[c];
    if (r < 0) continue;
    double diag = 0;
    for (const auto& [nb, w] : weights[r]) {
      diag += w;
      if (unknown[nb] >= 0) {
        trip.emplace_back(r, unknown[nb], -w);
      } else {
        rhs(r, 0) += w * f.u[nb];
        rhs(r, 1) += w * f.v[nb];
      }
    }
    if (diag <= 0) diag = 1;  // isolated: keep its value
    trip.emplace_back(r, r, diag);
  }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.analyzePattern(A);
  lu.factorize(A);
  INKFLOW_CHECK(lu.info() == Eigen::Success);
  const Eigen::MatrixXd x = lu.solve(rhs);
  for (std::size_t c = 0; c < f.size(); ++c) {
    const int r = unknown[c];
    if (r < 0) continue;
    f.u[c] = static_cast<float>(x(r, 0));
    f.v[c] = static_cast<float>(x(r, 1));
  }
  return rep;
}

}  // namespace inkflow
