#pragma once
// The five-stage Runge-Kutta flow solver of docs/method.md section 2 on an edge mesh:
//   W(0) = W[n];  W(k) = M(k)^-1 ( M(0) W(0) - alpha_k dt [Q(W(k-1)) - D(k)] ),  k = 1..5
//   alpha = 1/4, 1/6, 3/8, 1/2, 1;  D(1) = D(W(0)), D(k >= 2) = D(W(1)).
// ALE convention: the residual of stage k is evaluated on the mesh (positions, velocities) set
// before it, and M(k) is the mass of the mesh set before `stage_update(k)`. With a prescribed
// motion, `step(W, dt, motion)` sets stage k's mesh at t_n + alpha_k dt, so that the last stage's
// flux uses the mid-step mesh and the free stream on a moving mesh is preserved to second order.
//
// Typical use (fixed mesh):
//   FlowSolver s(topo, free_stream, opts, comm, comm);   // comm: par::SingleRank
//   s.set_mesh(x);  State w = uniform_state(n, free_stream, opts.gamma);
//   for (...) s.step(w, s.stable_time_step(w));
// Coupled use (moving mesh): s.begin_step(w); for k in 1..5: s.stage_residual(k, w);
//   move the mesh to stage k, s.set_mesh(x, u_mesh); s.stage_update(k, w, dt).
#include <array>
#include <functional>
#include <vector>

#include "libdel/fluid/edge_geometry.hpp"
#include "libdel/fluid/edge_topology.hpp"
#include "libdel/fluid/flow_options.hpp"
#include "libdel/fluid/gas.hpp"
#include "libdel/fluid/kernels.hpp"
#include "libdel/fluid/wall_constraint.hpp"
#include "libdel/parallel/comm.hpp"

namespace del::fluid {

inline constexpr std::array<double, 5> rk_alpha = {1.0 / 4.0, 1.0 / 6.0, 3.0 / 8.0, 1.0 / 2.0, 1.0};

/// CPU seconds of the calling thread spent per part since construction (or `timings = {}`).
struct FlowTimings {
  double primitives = 0, flux = 0, dissipation = 0, boundary = 0, mass = 0, geometry = 0, time_step = 0;
  long stages = 0;
  [[nodiscard]] double total() const {
    return primitives + flux + dissipation + boundary + mass + geometry + time_step;
  }
};

/// A prescribed mesh motion: fills positions x and velocities u (n x 3) at time t.
using MeshMotion = std::function<void(double t, Points3& x, Points3& u)>;

class FlowSolver {
 public:
  FlowSolver(EdgeTopology topo, const FreeStream& free_stream, const FlowOptions& options, par::HaloExchange& halo,
             par::Reduction& reduce);

  /// Fixed mesh at positions x (mesh velocity zero).
  void set_mesh(const Points3& x);
  /// Moving mesh: positions and mesh velocities (both n x 3), recomputing geometry and mass.
  /// Also the start mass M[n] of the per-step mode below.
  void set_mesh(const Points3& x, const Points3& mesh_velocity);

  /// Per-step moving mesh (the coupled run's `--mesh-update step`), after begin_step and before
  /// the first stage: every stage's residual on the step's midpoint mesh x_mid with the step's
  /// mesh velocity u = (x_end - x[n]) / dt, and the mass of stage k interpolated between the
  /// step's end meshes, M(k) = (1 - alpha_k) M(x[n]) + alpha_k M(x_end). A uniform flow then stays
  /// uniform in every stage exactly when M(x_end) - M(x[n]) = dt (flux of u on x_mid), which the
  /// midpoint rule meets to O(dt^3): the discrete geometric conservation law of the second-order
  /// ALE schemes (Lesoinne & Farhat, Comput. Methods Appl. Mech. Engrg. 134 (1996) 71-90;
  /// Koobus & Farhat, CMAME 170 (1999) 103-129). Two geometries per step instead of five.
  void set_step_mesh(const Points3& x_mid, const Points3& mesh_velocity, const Points3& x_end);
  /// Ends a per-step move: M(x_end) becomes the next step's start mass, and x_end with u_end
  /// (the motion's velocity there) is what the next time step sees, as set_mesh(x_end, u_end)
  /// would leave it (no geometry is computed: the next set_step_mesh replaces it).
  void end_step_mesh(const Points3& x_end, const Points3& u_end);

  /// Global dt = cfl * min_i dt*_i over all ranks (docs/method.md section 2).
  [[nodiscard]] double stable_time_step(State& w);

  /// One step of the five-stage scheme on the current (fixed) mesh.
  void step(State& w, double dt);
  /// One step with the mesh moving as `motion` prescribes, from time t (stage k at t + alpha_k dt).
  void step(State& w, double t, double dt, const MeshMotion& motion);
  /// One step with local time steps dt_i = cfl dt*_i and the lumped mass (steady start-up only;
  /// fixed mesh). Returns the RMS of the density residual R_rho,i / m_i of the step's first stage.
  double step_local(State& w);

  // The stage API for the coupled solver.
  /// Starts a step from w (refreshes w's ghosts on a moving mesh).
  void begin_step(State& w);
  /// R = Q(w) - D on the current mesh; D recomputed for k = 1, 2 only. Refreshes w's ghosts.
  void stage_residual(int k, State& w);
  /// w = W(0) + dW with M(k) dW = (M(0) - M(k)) W(0) - alpha_k dt R; M(k) = current mesh's mass;
  /// then the strong wall condition on the current mesh (unless `wall_projection` is off).
  void stage_update(int k, State& w, double dt);

  /// RMS over nodes of the density residual divided by the lumped mass, last stage-1 residual.
  [[nodiscard]] double residual_rms() const { return residual_rms_; }

  [[nodiscard]] const EdgeTopology& topology() const { return topo_; }
  [[nodiscard]] const EdgeGeometry& geometry() const { return geom_; }
  /// Wall nodes and their normals of the strong wall condition (empty when it is off).
  [[nodiscard]] const WallConstraint& walls() const { return walls_; }
  [[nodiscard]] const FlowOptions& options() const { return opt_; }
  /// The halo exchange and reductions the solver was built with (global sums of its outputs).
  [[nodiscard]] par::HaloExchange& halo() const { return halo_; }
  [[nodiscard]] const par::Reduction& reduction() const { return reduce_; }
  [[nodiscard]] const State& residual() const { return r_; }
  [[nodiscard]] const Points3& positions() const { return x_; }
  /// Bytes held by the solver's arrays (topology, geometry, workspace).
  [[nodiscard]] std::size_t bytes() const;

  FlowTimings timings;

 private:
  void update_primitives(State& w);
  void refresh_geometry();
  /// The strong wall condition on w (wall_constraint.hpp), when `wall_projection` is on.
  void constrain_walls(State& w);
  /// Solves M x = rhs approximately (Jacobi sweeps; exactly ML x = rhs when lumped) and writes
  /// w = w0_ + scale * x.
  /// y = M x with the mass entries of m: consistent, or lumped when `lumped_mass`.
  void apply_mass(const EdgeGeometry& m, const State& x, State& y) const;
  void solve_mass_and_update(const State& rhs, double scale, State& w);
  [[nodiscard]] const double* mesh_velocity() const { return moving_ ? u_mesh_.data() : nullptr; }
  /// The mass of the step's start (M(0)) and of the current stage: the geometry's own, or in
  /// per-step mode the start mass and the interpolated stage mass.
  [[nodiscard]] const EdgeGeometry& mass_start() const { return per_step_ ? mass_n_ : geom_; }
  [[nodiscard]] const EdgeGeometry& mass_stage() const { return per_step_ ? mass_k_ : geom_; }
  par::NodalField field(State& s) { return {s.data(), n_vars, static_cast<Index>(s.cols())}; }

  EdgeTopology topo_;
  EdgeGeometry geom_;
  WallConstraint walls_;
  FlowOptions opt_;
  Primitive free_stream_;
  par::HaloExchange& halo_;
  par::Reduction& reduce_;

  Points3 x_, u_mesh_;
  bool moving_ = false;
  bool mesh_set_ = false;
  bool per_step_ = false;                  ///< set_step_mesh called for the current step
  EdgeGeometry mass_n_, mass_e_, mass_k_;  ///< per-step mode: masses at x[n], x_end, stage k

  State w0_, mw0_, dmw0_, r_, d_, lap_, dw_, rhs_, tmp_;
  std::vector<double> prim_, sensor_, sensor_den_, dt_node_, square_;
  std::vector<Index> owned_global_;  ///< global number of each owned node (the ordered sums' keys)
  std::vector<std::vector<Primitive>> far_state_;
  double residual_rms_ = 0.0;
};

}  // namespace del::fluid
