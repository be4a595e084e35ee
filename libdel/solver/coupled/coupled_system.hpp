#pragma once
// The coupled time step of the DEL method (docs/method.md section 7): the plate, the wing-surface
// nodes, the interior mesh and the flow advanced together through the same five Runge-Kutta
// stages. Stage k (alpha_k = 1/4, 1/6, 3/8, 1/2, 1):
//   1. flow residual R(W(k-1)) on the mesh of stage k-1 (dissipation recomputed in stages 1-2);
//   2. plate: q(k) = q0 + alpha_k dt qdot(k-1), qdot(k) = qdot0 + alpha_k dt M^-1 F(k-1);
//   3. wing-surface nodes placed from the plate (positions and directors), interior nodes by
//      the springs, mesh velocity of the stage, every cell volume checked (the stage meshes are
//      chosen for geometric conservation: move_mesh in coupled_system.cpp);
//   4. flow update W(k) with the mass of the new mesh (ALE, libdel/fluid);
//   5. surface pressures of W(k) -> follower load -> F(k) = F_air(q(k), W(k)) - dU/dq(q(k)).
// Steps 2-5 use the state of stage k-1 for the rates, as the flow does: the whole system is one
// explicit five-stage scheme, so the air and the wing exchange loads and motion inside a step.
// F(5) is the force of the new state and starts the next step.
//
// The work done by the air is the trapezoid rule on the power F_air . qdot at the step ends; with
// no air the plate's energy is conserved to the scheme's (tiny) damping.
//
// Rigid mode: no plate and a fixed mesh; the step is then exactly FlowSolver::step (the flow-only
// run), which the test of docs/verification.md Coupled 1 checks bit for bit.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "libdel/core/error.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/motion/interior_motion.hpp"
#include "libdel/parallel/comm.hpp"
#include "libdel/solver/coupled/coupled_options.hpp"
#include "libdel/solver/coupled/rank_rows.hpp"
#include "libdel/solver/coupled/wing_interface.hpp"
#include "libdel/structure/corotational/dynamics.hpp"

namespace del::coupled {

/// Everything needed to continue a coupled run exactly (a checkpoint's content).
struct CoupledState {
  double time = 0;
  long step = 0;
  fluid::State w;        ///< 5 x n conserved variables
  Points3 x;             ///< n x 3 mesh positions at `time`
  Eigen::VectorXd q, v;  ///< plate displacement and rate (5 per node)
  motion::InteriorMotionState motion;
  double air_work = 0;  ///< J, work done by the air on the wing since the start
  // Dual time stepping only (empty for the explicit scheme; dual_system.hpp): the level before
  // (BDF2 needs W and x at n-1) and the plate's acceleration (generalized-alpha needs it at n).
  fluid::State w_prev;
  Points3 x_prev;
  Eigen::VectorXd a;
};

struct CoupledEnergies {
  double kinetic = 0, strain = 0, air_work = 0, air_power = 0;
};

/// Split of the CPU time per part (s), since construction.
struct CoupledTimings {
  double flow = 0, motion = 0, structure = 0, coupling = 0;
};

/// A cell inverted in the mesh motion: found alike by every rank (the motion is replicated), so
/// all ranks may save the last good state together.
class CellInversion : public ComputeError {
 public:
  explicit CellInversion(const std::string& what) : ComputeError(Failure::mesh, what) {}
};

class CoupledSystem {
 public:
  struct Parts {
    const structure::PlateMesh* plate = nullptr;  ///< null in rigid mode
    const corotational::ExplicitDynamics* dynamics = nullptr;
    WingInterface* wing = nullptr;
    motion::InteriorMotion* motion = nullptr;
  };

  /// `flow` has its mesh set to x_ref (fixed) on entry. In rigid mode `parts` is all null.
  CoupledSystem(fluid::FlowSolver& flow, const Parts& parts, double gamma, MeshUpdate mesh_update = MeshUpdate::stage,
                const RankLayout& layout = {});

  [[nodiscard]] bool rigid() const { return parts_.dynamics == nullptr; }

  /// Sets the state (start or restore): w of the flow's (local) nodes, x of the whole mesh. On a moving mesh the flow sees x with the motion's last
  /// stage velocity, as it did when the state was saved.
  void set_state(const CoupledState& s);
  [[nodiscard]] CoupledState state() const;
  /// The state at the start of the last step (what a checkpoint after a failed step holds).
  [[nodiscard]] const CoupledState& step_start() const { return start_; }

  /// The stable step: the flow's CFL step, and in coupled mode also the plate's `plate_dt`.
  [[nodiscard]] double stable_time_step(double plate_dt);
  /// One coupled step of length dt. Throws del::Error (Exit::compute) when a cell inverts or the
  /// flow becomes non-physical; step_start() is then the last good state.
  void step(double dt);

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] long step_count() const { return step_; }
  [[nodiscard]] const fluid::State& flow_state() const { return w_; }
  /// Positions of the whole mesh (every rank holds them all).
  [[nodiscard]] const Points3& positions() const { return x_; }
  [[nodiscard]] const corotational::PlateState& plate_state() const { return s_; }
  [[nodiscard]] const CoupledEnergies& energies() const { return e_; }
  /// Cell check of the last stage (min volume ratio, quality); all ones in rigid mode.
  [[nodiscard]] const motion::VolumeReport& volumes() const { return volumes_; }
  [[nodiscard]] const CoupledTimings& timings() const { return timings_; }
  [[nodiscard]] fluid::FlowSolver& flow() { return flow_; }

 private:
  /// Moves the mesh to stage k (sets x_, u_), checking every cell.
  void move_mesh(int k, double tk, double t0, double dt);
  /// Aerodynamic load and net force of the current (q, w); sets e_.strain and e_.air_power.
  void evaluate_forces(const corotational::PlateState& s);
  /// The coupled step with the mesh moved once (MeshUpdate::step).
  void step_moving_once(double dt);
  /// Step-end bookkeeping of a moving step from t0: time, count, kinetic energy, work of the air.
  void finish_step(double t0, double dt, double power0);
  /// Throws the exit-1 error of an inverted cell (v not ok); records v as the last check.
  void check_cells(const motion::VolumeReport& v, int stage, double t);
  /// The flow's rows of whole-mesh positions (the array itself when serial).
  const Points3& local_rows(const Points3& global, Points3& local) const { return rows_.local_rows(global, local); }
  /// The flow state at the wing-surface nodes (collective on several ranks; rank_rows.hpp).
  const fluid::State& surface_state() { return rows_.surface_state(w_, flow_.reduction()); }
  /// Refreshes w_'s ghost nodes from their owners (nothing to do on one rank).
  void refresh_ghosts() { rows_.refresh_ghosts(w_, flow_.halo()); }

  fluid::FlowSolver& flow_;
  Parts parts_;
  double gamma_;
  MeshUpdate mesh_update_;
  double time_ = 0;
  long step_ = 0;
  fluid::State w_;
  Points3 x_;
  corotational::PlateState s_, s0_;
  CoupledEnergies e_;
  motion::VolumeReport volumes_;
  CoupledTimings timings_;
  CoupledState start_;
  Eigen::VectorXd f_air_, force_;  // load and net force of the current state
  Eigen::VectorXd a0_, q_mesh_;    // step start's acceleration; the stage's mesh displacement
  Points3 u_, x_end_, u_end_;      // stage mesh velocity; the step's end positions and velocity
  RankRows rows_;                  // the flow's rows in the whole mesh, and the copies between them
  mutable Points3 xl_, ul_, xl2_;
};

}  // namespace del::coupled
