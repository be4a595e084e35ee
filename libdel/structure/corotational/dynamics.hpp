#pragma once
// Explicit dynamics of the nonlinear plate with the five stages of docs/method.md section 4:
//     q(k)    = q(0)    + alpha_k dt qdot(k-1)
//     qdot(k) = qdot(0) + alpha_k dt M^-1 F(k-1),   F = F_ext(q, t) - dU/dq,   alpha = 1/4, 1/6, 3/8, 1/2, 1
// with M the (optionally scaled, mass.hpp) consistent mass restricted to the free freedoms and
// factorised once (mass_solver.hpp: the LDLT of the node-by-node matrix, applied to the 5 fields). The directors follow from the rotation freedoms at
// every stage (director.hpp), so positions, velocities and directors advance together.
//
// State vectors hold all 5n freedoms (libdel/structure layout, the order of modes.h5); the
// clamped ones stay 0.
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <functional>

#include "libdel/structure/corotational/mass_solver.hpp"
#include "libdel/structure/corotational/plate_model.hpp"

namespace del::corotational {

inline constexpr double rk5_alpha[5] = {1.0 / 4, 1.0 / 6, 3.0 / 8, 1.0 / 2, 1.0};

struct PlateState {
  Eigen::VectorXd q;  ///< displacement from the flat reference (m, rad), all freedoms
  Eigen::VectorXd v;  ///< its rate qdot (m/s, rad/s)
  double time = 0;    ///< s
};

/// External load on all freedoms at a stage: f = F_ext(q, t). Follower loads read q.
using LoadFunction = std::function<void(const Eigen::VectorXd& q, double time, Eigen::VectorXd& f)>;

/// Energies of a state (J). external_work is accumulated by ExplicitDynamics::step.
struct Energies {
  double kinetic = 0, strain = 0, external_work = 0;
};

class ExplicitDynamics {
 public:
  /// `mass` over all freedoms (scaled_mass or assemble_mass); the clamped nodes of the plate's
  /// mesh are fixed.
  ExplicitDynamics(const CorotationalPlate& plate, const structure::SparseMatrix& mass);

  [[nodiscard]] const CorotationalPlate& plate() const { return plate_; }
  [[nodiscard]] const structure::DofMap& dofs() const { return dofs_; }
  [[nodiscard]] const structure::SparseMatrix& mass() const { return mass_; }
  [[nodiscard]] PlateState rest() const;

  /// Net force F = f_ext - dU/dq over all freedoms, zero on the fixed ones; returns U.
  double net_force(const Eigen::VectorXd& q, const Eigen::VectorXd& f_ext, Eigen::VectorXd& f) const;
  /// M^-1 f on the free freedoms (fixed ones 0).
  [[nodiscard]] Eigen::VectorXd accelerate(const Eigen::VectorXd& f) const;
  /// The same into `out` (resized; must not alias f), without allocating once `out` has its size.
  void accelerate(const Eigen::VectorXd& f, Eigen::VectorXd& out) const { mass_solver_.solve(f, out); }
  /// One stage k (0-based, 0..4) for a caller that drives the stages itself (the coupled solver):
  /// from the step's start s0 and the net force of stage k-1 (of s0 for k = 0), the stage state.
  void stage(int k, const PlateState& s0, const Eigen::VectorXd& force_prev, double dt, PlateState& out) const;
  /// A whole step of the five stages; adds the work of the external load over the step to
  /// `energies.external_work` (trapezoid rule on the power f_ext . qdot) and sets the kinetic and
  /// strain energies of the new state. `load` may be empty (no external load).
  void step(PlateState& s, double dt, const LoadFunction& load, Energies& energies);
  /// 1/2 qdot^T M qdot (J).
  [[nodiscard]] double kinetic_energy(const Eigen::VectorXd& v) const;

 private:
  const CorotationalPlate& plate_;
  structure::SparseMatrix mass_;
  structure::DofMap dofs_;
  MassSolver mass_solver_;         // M^-1 by the node-matrix LDLT (mass_solver.hpp)
  Eigen::VectorXd f_ext_, force_;  // work arrays
  // The net force at the end of the last step (it gives that state's strain energy) reused as
  // stage 1 of the next step when that step starts from the same state: 5 force evaluations a step.
  Eigen::VectorXd cached_force_, cached_q_;
  double cached_time_ = 0;
  bool have_cache_ = false;
  double power_start_ = 0;
  bool have_power_ = false;
};

}  // namespace del::corotational
