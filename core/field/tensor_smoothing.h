// Tensor-field smoother (TVCG 2016 Sec. 5.3): each cell's direction is written
// as the symmetric traceless tensor T = [[u, v], [v, -u]], where (u, v) =
// |w| (cos 2a, sin 2a) for a cell velocity w at angle a (so T's eigenvectors
// are +-w: T forgets the sign of w). T is smoothed over the streaming cells
// and each cell takes the eigenvector of its smoothed T that is better aligned
// with the global direction V_global. Spurious concentric singularities and
// sign flips in the streaming region disappear.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/options_schema.h"

namespace inkflow {

struct TensorSmoothingOptions {
  double sigma = 2.0;  ///< Gaussian smoothing of T, cells (0 = no smoothing, only re-orientation)

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("sigma", sigma,
      {"cells", Range::at_least(0),
       "Gaussian smoothing of the tensor (0 = only re-orientation; Sec. 5.3)"});
  }
};

/// Smooths field in place. skip: cells left untouched (circulating regions,
/// solids; nx * ny bytes, 1 = skip; may be empty); they do not contribute to
/// the smoothing either. Speeds are kept (each cell keeps |w|).
void tensor_smooth(FlowGrid& field, const Vec2& direction, const std::vector<unsigned char>& skip,
                   const TensorSmoothingOptions& options = {});

}  // namespace inkflow
