// The pressure Poisson solve of the stable-fluids projection (TVCG 2016 Sec.
// 5.1): conjugate gradients preconditioned by one geometric multigrid V-cycle
// (MGPCG), on the cell-centred pressure of a MAC grid with solid cells.
// The papers use Jacobi iterations; this converges to a set tolerance in a few
// iterations at any grid size, which a fixed Jacobi count cannot.
#pragma once

#include <memory>
#include <vector>

#include "core/options_schema.h"

namespace inkflow {

/// Which sides of the grid are open (pressure 0 outside: fluid may enter or
/// leave) rather than closed walls (no flow through).
struct OpenSides {
  bool left = false, right = false, top = false, bottom = false;
};

/// MGPCG (default), or the papers' plain Jacobi iterations from p = 0.
enum class PressureMethod { kMgpcg, kJacobi };

struct PressureSolveOptions {
  PressureMethod method = PressureMethod::kMgpcg;
  int jacobi_iterations = 40;  ///< for PressureMethod::kJacobi
  double tolerance = 1e-3;     ///< stop at ||residual|| <= tolerance * ||rhs|| (L2)
  int max_iterations = 50;     ///< CG iterations
  int smoothing = 2;           ///< damped-Jacobi sweeps before and after each coarse correction
  double jacobi_weight = 0.8;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v.choice("method", method,
             {{"mgpcg", PressureMethod::kMgpcg}, {"jacobi", PressureMethod::kJacobi}},
             {"", {}, "pressure solve: multigrid-preconditioned CG or Jacobi"});
    v("jacobi_iterations", jacobi_iterations,
      {"", Range::between(1, 100000), "iterations of the Jacobi method"});
    v("tolerance", tolerance,
      {"", Range::above(0), "stop at ||residual|| <= tolerance * ||rhs|| (L2)"});
    v("max_iterations", max_iterations, {"", Range::between(1, 100000), "CG iterations"});
    v("smoothing", smoothing,
      {"", Range::between(0, 100), "damped-Jacobi sweeps before and after each coarse correction"});
    v("jacobi_weight", jacobi_weight, {"", Range::above_to(0, 1), "damping of those sweeps"});
  }
};

struct PressureSolveReport {
  int iterations = 0;
  double relative_residual = 0.0;  ///< ||b - A p|| / ||b|| at exit
};

/// Solves A p = b, where (A p)_c = sum over open faces f of c of k_f (p_c - p_nb(f))
/// with k_f = 1 / dx^2 (x faces) or 1 / dy^2 (y faces); faces to solid cells
/// and closed sides are omitted, faces on open sides have p_nb = 0.
class PressureMultigrid {
 public:
  /// nx, ny: cells; dx, dy: cell size (any unit); solid: nx * ny bytes,
  /// row-major (j * nx + i), 1 = solid. At least one open side keeps A
  /// definite; with none, the mean of p is fixed to 0.
  PressureMultigrid(int nx, int ny, double dx, double dy, const std::vector<unsigned char>& solid,
                    const OpenSides& open, const PressureSolveOptions& options = {});
  ~PressureMultigrid();
  PressureMultigrid(const PressureMultigrid&) = delete;
  PressureMultigrid& operator=(const PressureMultigrid&) = delete;
  PressureMultigrid(PressureMultigrid&&) noexcept;
  PressureMultigrid& operator=(PressureMultigrid&&) noexcept;

  /// rhs and p: nx * ny, row-major. p is the initial guess on entry (warm
  /// start) and the solution on exit; solid cells get 0.
  PressureSolveReport solve(const std::vector<float>& rhs, std::vector<float>& p) const;

  /// (A p) for tests: nx * ny values.
  std::vector<float> apply(const std::vector<float>& p) const;
  /// Zeroes every work array (levels and CG vectors), so a solve depends
  /// only on its arguments (checkpointed runs resume identically).
  void clear_work() const;

  const PressureSolveOptions& options() const { return options_; }

 private:
  struct Level;
  std::vector<std::unique_ptr<Level>> levels_;
  std::vector<std::vector<float>> fluid_;  ///< per level, padded: 1 in fluid cells
  mutable std::vector<float> work_[5];     ///< CG vectors (solve is not thread-safe)
  PressureSolveOptions options_;
  void vcycle(std::size_t level) const;
};

}  // namespace inkflow
