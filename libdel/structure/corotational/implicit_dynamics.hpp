#pragma once
// Implicit dynamics of the nonlinear plate for the dual time-stepping run: the generalized-alpha
// rule of Chung & Hulbert (J. Appl. Mech. 60 (1993) 371-375) in the form that averages the forces
// (Erlicher, Bonaventura & Bursi, Comput. Mech. 28 (2002) 83-104), so that the nonlinear internal
// force is only ever evaluated at the step's ends:
//     q[n+1] = q[n] + dt v[n] + dt^2 ((1/2 - beta) a[n] + beta a[n+1])
//     v[n+1] = v[n] + dt ((1 - gamma) a[n] + gamma a[n+1])
//     M ((1 - am) a[n+1] + am a[n]) = (1 - af) F[n+1] + af F[n],   F = f_ext(q, t) - dU/dq(q)
// with am = (2 rho - 1) / (rho + 1), af = rho / (rho + 1), gamma = 1/2 - am + af and
// beta = (1 - am + af)^2 / 4 for the spectral radius at infinite step rho = rho_inf in [0, 1].
// Solved for q[n+1] by Newton on the corotational tangent, divided by (1 - af):
//     (K_T(q) + c M) dq = f_ext(q) - dU/dq(q) + af/(1 - af) F[n] - c M (q - base),
//     c = (1 - am) / ((1 - af) beta dt^2),  base = q[n] + dt v[n] + dt^2 (1/2 - beta) a[n] - am/((1 - af) c) a[n].
//
// Why this rule. At rho_inf = 1 it is Newmark's average acceleration (the trapezoidal rule):
// second order, unconditionally stable for the linear plate and undamped (|amplification| = 1 at
// every omega dt; phase error -(omega dt)^2/12 in frequency), and it conserves 1/2 v^T M v +
// 1/2 q^T K q of the linear plate exactly. A flutter run decides stability from growth rates of
// ~0.01 per cycle, so the resolved modes must not be damped by the scheme. But undamped is also
// the plate's stiff membrane modes (omega dt ~ 10^2 at 100 steps per first-bending cycle): at
// large amplitudes the bending drives them through the von Karman coupling, their noise stays,
// and Newton from the step's start then needs more and more iterations until it fails (FX-35
// tiny plate, coarse tunnel, 0.25 kg/m^3: a limit cycle at 0.24 root chords, Newton's limit of 25
// exceeded after 5.7 cycles; docs/coupled-run.md). rho_inf < 1 damps a mode resolved by N steps
// a cycle by (second order accurate, dissipation third order in omega dt) and the unresolved
// ones towards rho_inf per step: at rho_inf = 0.9 the amplification's log per cycle is -1.1e-7 at
// N = 100, -2.2e-5 at N = 17 and -1.0e-4 at N = 10, while a mode at omega dt = 60 loses 6 % a
// step. BDF2 would damp by ~(omega dt)^3/4 per step (0.6 % per cycle at N = 100). (Hughes, "The
// Finite Element Method", 2000, section 9.1; Newmark, J. Eng. Mech. Div. ASCE 85 (1959) 67-94.)
//
// The mass is the physical consistent one by default: an implicit rule has no stable-step limit,
// so the explicit run's remedies (mass.hpp) are not needed. A load that depends on q (the
// follower pressure) is re-evaluated at every Newton iteration without its load stiffness:
// Newton then converges linearly at the rate of the load's sensitivity (tiny at flutter loads)
// instead of quadratically. The work of a load is booked by the coupled run as
// (q[n+1] - q[n]) . (f[n] + f[n+1]) / 2, exact for the trapezoidal rule.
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
  /// Generalized-alpha's spectral radius at infinite step, in [0, 1] (1: average acceleration,
  /// undamped; below 1 the unresolved modes are damped towards it per step).
  double rho_inf = 1.0;
};

/// The generalized-alpha parameters of a spectral radius rho_inf (Chung & Hulbert 1993).
struct AlphaParameters {
  double am, af, gamma, beta;
  explicit AlphaParameters(double rho_inf);
};

/// External load at the end of the step as a function of the end displacement q (follower).
using EndLoad = std::function<void(const Eigen::VectorXd& q, Eigen::VectorXd& f)>;

/// The state of the implicit rule: displacement, rate and acceleration (all freedoms), and the
/// external load at the state (empty: none), which the rule's force average needs.
struct ImplicitState {
  PlateState s;
  Eigen::VectorXd a;
  Eigen::VectorXd f;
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
  /// for no load; `start.f` is the load at the start, or empty for `load`'s at start.s.q). `end` (not aliasing start)
  /// gets the new state, `end.f` the load at its q; `end.s.q` on entry is ignored: Newton starts
  /// from the constant-velocity predictor q + dt v, or from `guess` when given (the previous iterate of the coupled run's inner loop). Throws del::Error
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
