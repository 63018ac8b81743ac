// Laplacian smoothing of crease singularities (TVCG 2016 Sec. 5.3): cells
// where any two cells of a 2 x 2 block differ by more than 90 degrees are
// creases; the crease region is grown by N_Laplacian cells, its cell centres
// (with a ring of fixed cells round it) are triangulated by Delaunay (CGAL),
// and the velocities of the crease cells are solved from the mean-value-weight
// Laplacian over their one-rings with the surrounding cells fixed (Eigen).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/options_schema.h"

namespace inkflow {

struct LaplacianSmoothingOptions {
  int grow = 2;              ///< N_Laplacian: cells added round each crease
  double crease_deg = 90.0;  ///< angle between two cells of a 2 x 2 block that marks a crease

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("grow", grow,
      {"cells", Range::between(0, 100), "N_Laplacian: cells added round each crease (Sec. 5.3)"});
    v("crease_deg", crease_deg,
      {"deg", Range::between(0, 180),
       "angle between two cells of a 2 x 2 block that marks a crease"});
  }
};

/// Crease cells (1 = crease) of a field: every cell of a 2 x 2 block in which
/// two (non-solid, non-zero) cells differ by more than crease_deg.
std::vector<unsigned char> find_creases(const FlowGrid& field,
                                        const std::vector<unsigned char>& solid,
                                        double crease_deg = 90.0);

struct LaplacianSmoothingReport {
  int crease_cells = 0;  ///< before growing
  int solved_cells = 0;  ///< after growing (the unknowns)
};

/// Smooths the creases of field in place. solid cells are fixed at 0; keep
/// (may be empty) marks cells that must not change (e.g. circulating regions).
LaplacianSmoothingReport laplacian_smooth_creases(FlowGrid& field,
                                                  const std::vector<unsigned char>& solid,
                                                  const std::vector<unsigned char>& keep,
                                                  const LaplacianSmoothingOptions& options = {});

}  // namespace inkflow
