#pragma once
// Implicit dynamics of the nonlinear plate for the dual time-stepping run: Newmark's average
// acceleration rule (the trapezoidal rule, beta = 1/4, gamma = 1/2),
//     q[n+1] = q[n] + dt v[n] + dt^2/4 (a[n] + a[n+1])
//     v[n+1] = v[n] + dt/2 (a[n] + a[n+1])
//     M a[n+1] = f_ext(q[n+1], t[n+1]) - dU/dq(q[n+1])
// solved for q[n+1] by Newton on the corotational tangent,
//     (K_T(q) + 4/dt^2 M) dq = f_ext(q) - dU/dq(q) - M a(q),   a(q) = 4/dt^2 (q - q[n] - dt v[n]) - a[n].
//
// Why this rule (and not generalized-alpha or BDF2): it is second order, unconditionally stable
// for the linear plate and has no numerical damping at all (|amplification| = 1 at every omega dt;
// only a phase error, omega_h dt = 2 atan(omega dt / 2), i.e. -(omega dt)^2/12 relative in
// frequency). A flutter run decides stability from growth rates of ~0.01 per cycle, so a scheme
// that damps the structure by itself would bias the verdict: BDF2 damps an oscillation by
// ~(omega dt)^3/4 per step (0.6 % per cycle at 100 steps per cycle), and generalized-alpha is
// built to damp the high modes (at rho_inf = 1 it is exactly this rule). Energy: for the linear
// plate the rule conserves 1/2 v^T M v + 1/2 q^T K q exactly, and the work of a load is exactly
// (q[n+1] - q[n]) . (f[n] + f[n+1]) / 2, which is how the coupled run books the work of the air.
// (Hughes, "The Finite Element Method", 2000, section 9.1; Newmark, J. Eng. Mech. Div. ASCE 85
// (1959) 67-94.) The mass is the physical consistent one by default: an implicit rule has no
// stable-step limit, so the explicit run's remedies (mass.hpp) are not needed.
//
// A load that depends on q (the follower pressure) is re-evaluated at every Newton iteration
// without its load stiffness: Newton then converges linearly at the rate of the load's
// sensitivity (tiny at flutter loads) instead of quadratically.
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <functional>
#include <vector>

#include "libdel/structure/corotational/dynamics.hpp"
#include "libdel/structure/corotational/plate_model.hpp"

namespace del::corotational {

struct ImplicitOptions {
  int max_iterations = 25;
  /// On |residual| / (|dU/dq| + |M a| + |f_ext|) over the free freedoms.
  double tolerance = 1e-10;
  /// A residual that stops falling (round-off of the corotational force) is accepted below this.
  double floor = 1e-6;
};

/// External load at the end of the step as a function of the end displacement q (follower).
using EndLoad = std::function<void(const Eigen::VectorXd& q, Eigen::VectorXd& f)>;

/// The state of the implicit rule: displacement, rate and acceleration (all freedoms).
struct ImplicitState {
  PlateState s;
  Eigen::VectorXd a;
};

/// How a step's Newton iterations went: the relative residual of every iterate (the last one is
/// the converged one).
struct NewtonReport {
  int iterations = 0;
  bool converged = false;
  std::vector<double> residuals;
};

class ImplicitDynamics {
 public:
  /// `mass` over all freedoms (assemble_mass: physical; scaled_mass to reproduce the explicit run's
  /// remedies); the clamped nodes of the plate's mesh are fixed.
  ImplicitDynamics(const CorotationalPlate& plate, const structure::SparseMatrix& mass,
                   const ImplicitOptions& options = {});

  [[nodiscard]] const CorotationalPlate& plate() const { return plate_; }
  [[nodiscard]] const structure::DofMap& dofs() const { return dofs_; }
  [[nodiscard]] const structure::SparseMatrix& mass() const { return mass_; }
  [[nodiscard]] const ImplicitOptions& options() const { return opt_; }

  /// The flat plate at rest (a = 0) at time 0.
  [[nodiscard]] ImplicitState rest() const;
  /// The acceleration of (q, f_ext) by the equation of motion, M a = f_ext - dU/dq (fixed
  /// freedoms 0): the start of a run from a given state. Returns U(q).
  double equilibrium_acceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& f_ext, Eigen::VectorXd& a) const;

  /// One step of length dt from `start` under the load `load` (evaluated at every iterate; empty
  /// for no load). `end` (not aliasing start) gets the new state; `end.s.q` on entry is ignored:
  /// Newton starts from the constant-acceleration predictor q + dt v + dt^2/2 a, or from `guess`
  /// when given (the previous iterate of the coupled run's inner loop). Throws del::Error
  /// (Exit::compute) when Newton does not converge.
  /// `reuse_tangent`: keep the factorised tangent of the previous call (same dt) while the
  /// residual falls at least 4 times per iteration (modified Newton), refreshing it otherwise:
  /// for the repeated solves of one step in the coupled inner loop, whose loads change little.
  NewtonReport step(const ImplicitState& start, double dt, const EndLoad& load, ImplicitState& end,
                    const Eigen::VectorXd* guess = nullptr, bool reuse_tangent = false);

  /// 1/2 v^T M v (J).
  [[nodiscard]] double kinetic_energy(const Eigen::VectorXd& v) const;

 private:
  const CorotationalPlate& plate_;
  structure::SparseMatrix mass_;
  structure::DofMap dofs_;
  ImplicitOptions opt_;
  structure::SparseMatrix mass_free_;
  Eigen::SimplicialLDLT<structure::SparseMatrix> solver_;
  bool analysed_ = false;
  Index pattern_nonzeros_ = 0;
  bool have_factor_ = false;  // solver_ holds a factorised tangent for factor_dt_
  double factor_dt_ = 0;
  double noise_ = 0;               // absolute round-off estimate of the residual (N)
  Eigen::VectorXd f_ext_, f_int_;  // work arrays
};

}  // namespace del::corotational
