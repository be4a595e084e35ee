#pragma once
// Mesh velocity of every Runge-Kutta stage, from the positions alone, so that it is the velocity
// of the mesh the flow actually sees (docs/method.md sections 1, 6, 7).
//
// The flow's stage k residual is evaluated on the mesh set before it (libdel/fluid), and the
// last stage's residual, which alone decides W[n+1] = M(t_n+dt)^-1 (M(t_n) W[n] - dt R(4)), uses
// the mesh of stage 4 at t_n + dt/2. A uniform state stays uniform when
//     V_i(t_n + dt) - V_i(t_n) = dt * (flux of U through the dual cell of node i at t_n + dt/2),
// which the midpoint rule satisfies to O(dt^3) per step when U at t_n + dt/2 is the mesh
// velocity to O(dt^2). A one-sided difference (x_k - x_n) / (t_k - t_n) is only O(dt) there
// (error (t_k - t_n)/2 x''), so the stage velocity is the exact derivative, at the stage time,
// of the quadratic through the positions at t_{n-1}, t_n and the stage: error
// x'''/6 (t_k - t_{n-1})(t_k - t_n) = O(dt^2), keeping free-stream preservation second order.
// The first step (no t_{n-1}) uses the difference quotient.
#include "libdel/core/arrays.hpp"

namespace del::motion {

class MeshVelocity {
 public:
  explicit MeshVelocity(Index n_nodes);

  /// Start of a step at time t; x = the positions at t (end of the previous step, or the start).
  void begin_step(double t, const Points3& x);
  /// u = mesh velocity at time t of the stage positions x (t > the step's start). No allocation.
  void stage_velocity(double t, const Points3& x, Points3& u) const;
  /// 2 once two step starts are known, else 1.
  [[nodiscard]] int order() const { return have_previous_ ? 2 : 1; }

  // Checkpoint support (a resumed run must compute the same velocities bit for bit).
  [[nodiscard]] double previous_time() const { return t_prev_; }
  [[nodiscard]] double start_time() const { return t_start_; }
  [[nodiscard]] const Points3& previous_positions() const { return x_prev_; }
  [[nodiscard]] const Points3& start_positions() const { return x_start_; }
  /// Stored step starts: 0, 1 or 2.
  [[nodiscard]] int n_starts() const { return have_previous_ ? 2 : (have_start_ ? 1 : 0); }
  /// Restores what the accessors above returned.
  void restore(int n_starts, double t_prev, const Points3& x_prev, double t_start, const Points3& x_start);

  /// The one-sided difference (x - x0) / (t - t0) (first order), for comparison and tests.
  static void difference_velocity(double t0, const Points3& x0, double t, const Points3& x, Points3& u);

 private:
  Points3 x_prev_, x_start_;
  double t_prev_ = 0.0, t_start_ = 0.0;
  bool have_start_ = false, have_previous_ = false;
};

}  // namespace del::motion
