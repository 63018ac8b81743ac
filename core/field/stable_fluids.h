// Navier–Stokes flow field (TVCG 2016 Sec. 5.1; Stam's stable fluids): semi-
// Lagrangian advection, implicit diffusion and pressure projection on a MAC
// grid, vorticity confinement (Fedkiw et al.), obstacles as fixed
// no-penetration boundaries, open entrance and exit sides, and the paper's
// driving forces: the data-driven initial field, user scribbles and moving
// objects.
#pragma once

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/field/pressure_multigrid.h"
#include "core/options_schema.h"
#include "core/progress.h"

namespace inkflow {

struct FluidOptions {
  double dt = 1.0;                 ///< frames per step
  double viscosity = 0.0;          ///< kinematic viscosity, painting pixels^2 per frame
  int diffusion_sweeps = 4;        ///< Jacobi sweeps of the implicit diffusion solve
  double vorticity_epsilon = 0.3;  ///< vorticity confinement strength epsilon (0 = off)
  /// Relaxation rate towards the driving (initial) field per frame: the force
  /// is drive_rate * (U_drive - u). 0 = no driving field.
  double drive_rate = 0.25;
  double scribble_rate = 0.5;  ///< relaxation rate towards a scribble's speed along its tangent
  double dynamic_strength =
      0.5;  ///< S_dynamic: force per unit relative velocity of a moving object
  /// CFL-style limit: no face velocity exceeds max_cfl grid cells per step
  /// (non-finite values become 0), so a hostile scribble or object force can
  /// neither overflow the back-trace nor read outside the grid.
  double max_cfl = 64;
  PressureSolveOptions pressure;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("dt", dt, {"frames", Range::above(0), "time step (Stam's stable fluids)"});
    v("viscosity", viscosity, {"px^2/frame", Range::at_least(0), "kinematic viscosity"});
    v("diffusion_sweeps", diffusion_sweeps,
      {"", Range::between(0, 1000), "Jacobi sweeps of the implicit diffusion solve"});
    v("vorticity_epsilon", vorticity_epsilon,
      {"", Range::between(0, 50), "vorticity confinement strength (0 = off)"});
    v("drive_rate", drive_rate,
      {"1/frame", Range::between(0, 1), "relaxation towards the driving (initial) field"});
    v("scribble_rate", scribble_rate,
      {"1/frame", Range::between(0, 1), "relaxation towards a scribble's speed along its tangent"});
    v("dynamic_strength", dynamic_strength,
      {"", Range::at_least(0), "S_dynamic: force per unit relative velocity of a moving object"});
    v("max_cfl", max_cfl,
      {"cells/step", Range::between(1, 1e6),
       "largest face velocity, in grid cells per step (non-finite values become 0)"});
    v("pressure", pressure, {"", {}, "the projection's pressure solve"});
  }
};

/// A user scribble: a polyline (painting pixels) with the speed the water
/// should have along it (pixels per frame); it drives the cells it crosses
/// (within radius of the line, fading to 0 at radius) along its tangent.
struct Scribble {
  Polyline path;
  double speed = 1.0;
  double radius = 12.0;  ///< painting pixels
};

/// What is wrong with a scribble's speed or radius as a user gave it: the key
/// ("speed" or "radius") and the bound it breaks (|speed| <= 100 pixels per
/// frame, radius in (0, 10000] pixels), or nullopt when both are in bounds.
/// Every reader of scribbles (project files, --scribble) checks with this.
std::optional<std::pair<std::string, std::string>> scribble_value_problem(const Scribble& s);

/// A moving object (a boat): pushes the water around its centre.
struct MovingObject {
  Vec2 centre;         ///< painting pixels
  Vec2 velocity;       ///< painting pixels per frame
  double radius = 10;  ///< pixels: the force acts within this radius
};

/// The sides of a region that are open for a flow along direction: the sides
/// the flow enters or leaves through, |cos| of the angle between the side's
/// normal and the direction >= min_cos; the others are walls. The default
/// (0) opens every side: a flow region cut out of a lake has no walls but its
/// obstacles, and a wall along a side the stream crosses at a slant would bend it.
OpenSides open_sides_for(const Vec2& direction, double min_cos = 0.0);

/// Stable-fluids solver on an nx x ny MAC grid over a region.
/// Velocities are painting pixels per frame; u faces at x = i (cell units, i
/// = 0..nx), v faces at y = j; cell centres at (i + 0.5, j + 0.5).
class FluidSolver {
 public:
  /// solid: nx * ny bytes (1 = obstacle cell), see rasterize_obstacles.
  FluidSolver(int nx, int ny, const Rect& region, const std::vector<unsigned char>& solid,
              const OpenSides& open, const FluidOptions& options = {});

  /// The driving field (cell-centred), e.g. the data-driven initial field.
  void set_drive(const FlowGrid& drive);
  void set_scribbles(std::vector<Scribble> scribbles);
  /// An external body force (cell-centred, painting pixels per frame²; e.g.
  /// vortex particles' ε u_vort), added as dt * force every step until
  /// replaced. An empty grid removes it.
  void set_force(const FlowGrid& force);
  void set_moving_objects(std::vector<MovingObject> objects);
  /// Replaces the velocity (cell-centred values averaged onto faces), then
  /// enforces the boundaries.
  void set_velocity(const FlowGrid& field);

  /// One step: forces, vorticity confinement, advection, diffusion, projection.
  void step();
  /// Steps until the largest change of a face velocity in one step is below
  /// tolerance (pixels per frame) or max_steps; returns the steps taken.
  int run_to_steady_state(double tolerance, int max_steps, ProgressSink& progress);
  /// Makes the velocity divergence-free with no flow into solids or walls.
  /// The pressure solve starts from the previous step's pressure.
  PressureSolveReport project();
  /// Zeroes every scratch array of the solver and its pressure solve: the
  /// next step depends only on the velocity, pressure and settings (what a
  /// checkpoint holds).
  void clear_scratch();
  /// Forgets the previous pressure (the next projection starts cold).
  void clear_pressure() { std::fill(p_.begin(), p_.end(), 0.f); }

  /// Advects the velocity by itself over one dt (semi-Lagrangian back-trace,
  /// bilinear interpolation of the face grids). Rows whose back-traces stay
  /// within one cell take a vectorised path; scalar = true sends every face
  /// through the scalar bilinear path instead (the two must agree; tests).
  void advect(bool scalar = false);
  /// Sets solid and wall faces to 0 (no penetration).
  void enforce_boundaries();
  /// Clamps every face velocity to +-max_speed() and sets non-finite ones to 0
  /// (the CFL-style limit of FluidOptions::max_cfl; run every step after the forces).
  void limit_velocity();
  /// The limit: max_cfl grid cells per step, in painting pixels per frame.
  double max_speed() const;
  /// Cell-centred velocity (average of each cell's two faces per axis).
  FlowGrid velocity() const;
  /// Discrete divergence per cell (pixels per frame per pixel), 0 in solids.
  std::vector<float> divergence() const;
  /// Face velocities (read-only, for tests): u is (nx + 1) * ny, v is nx * (ny + 1).
  const std::vector<float>& u_faces() const { return u_; }
  const std::vector<float>& v_faces() const { return v_; }
  std::vector<float>& u_faces() { return u_; }
  std::vector<float>& v_faces() { return v_; }
  /// The pressure the next projection starts from (cells; checkpoints).
  const std::vector<float>& pressure() const { return p_; }
  std::vector<float>& pressure() { return p_; }
  const std::vector<unsigned char>& solid() const { return solid_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  const PressureSolveReport& last_projection() const { return last_projection_; }
  /// Largest |change| of a face velocity in the last step of run_to_steady_state.
  double last_change() const { return last_change_; }

 private:
  /// Both components clamped to +-max_speed(), non-finite ones 0.
  Vec2 limited(const Vec2& v) const;

  int nx_, ny_;
  Rect region_;
  double dx_, dy_;
  std::vector<unsigned char> solid_;
  OpenSides open_;
  FluidOptions o_;
  PressureMultigrid pressure_solver_;
  std::vector<float> u_, v_, u_tmp_, v_tmp_, p_, rhs_;
  std::vector<float> drive_u_, drive_v_;  // face values of the driving field
  std::vector<float> scrib_u_, scrib_v_;  // face target velocities of scribbles
  std::vector<float> scrib_mu_, scrib_mv_;
  std::vector<float> force_u_, force_v_;  // face values of the external force (empty = none)
  std::vector<MovingObject> objects_;
  std::vector<unsigned char> u_fixed_, v_fixed_;  // faces held at 0 (solids, walls)
  std::vector<float> u_free_, v_free_, fluid_;    // the same as 0/1 multipliers
  std::vector<float> u_prev_, v_prev_, w_, aw_, fx_, fy_, row_a_, row_b_;  // scratch
  std::vector<int> row_slow_;
  PressureSolveReport last_projection_;
  double last_change_ = 0;

  void apply_forces();
  /// Cell-centred values averaged onto the faces (u: (nx + 1) * ny, v: nx * (ny + 1)).
  void cells_to_faces(const FlowGrid& cells, std::vector<float>& fu, std::vector<float>& fv) const;
  void divergence_into(std::vector<float>& d, float scale) const;
  void confine_vorticity();
  void diffuse();
};

}  // namespace inkflow
