#pragma once
// The coupled step of the dual time-stepping scheme (docs/method.md section 9): the flow in BDF2
// with pseudo-time inner iterations (libdel/fluid/dual_time.hpp), the plate by generalized-alpha
// (average acceleration at --plate-rho-inf 1) with Newton
// (libdel/structure/corotational/implicit_dynamics.hpp), both second order, coupled strongly inside the inner loop. A physical step n -> n+1:
//   1. the mesh motion starts the step from x[n] (its predictor);
//   2. repeat until the flow residual has fallen by --inner-drop or --inner-max iterations:
//      a. the plate at t[n+1] by Newton under the follower load of the current flow iterate
//         (from the previous iterate's displacement);
//      b. the wing-surface nodes placed from it, the interior nodes by the springs, every cell
//         checked;
//      c. the flow's end mesh x[n+1] set (geometry, GCL mesh fluxes, BDF mesh velocity);
//      d. --couple-every pseudo iterations of the flow;
//   3. the work of the air by the trapezoid rule on the displacement, (q[n+1] - q[n]) . (f[n] +
//      f[n+1]) / 2, the average-acceleration rule's exact energy balance for the linear plate.
// So the wing and the air meet at t[n+1] to the inner tolerance: no lag between them.
// Rigid mode: no plate, the mesh fixed, the flow alone in dual time.
//
// On several ranks (RankLayout, coupled_system.hpp) only the flow is partitioned: the plate, the
// wing surface and the mesh motion run whole on every rank in the serial order, the flow receives
// its rows of the end mesh, the wing load reads the surface state gathered from the owners
// (copies), and the inner residual is summed in global node order: every rank count takes the
// same inner iterations and gives the serial run's bits.
#include "libdel/fluid/dual_time.hpp"
#include "libdel/motion/interior_motion.hpp"
#include "libdel/solver/coupled/coupled_stepper.hpp"
#include "libdel/solver/coupled/wing_interface.hpp"
#include "libdel/structure/corotational/implicit_dynamics.hpp"

namespace del::coupled {

class DualSystem final : public CoupledStepper {
 public:
  struct Parts {
    const structure::PlateMesh* plate = nullptr;  ///< null in rigid mode
    corotational::ImplicitDynamics* dynamics = nullptr;
    WingInterface* wing = nullptr;
    motion::InteriorMotion* motion = nullptr;
  };

  /// `dt` the physical step (s); `couple_every` pseudo iterations between plate and mesh updates.
  /// `layout` places the flow's nodes in the whole mesh when it runs on one rank's slab (empty: serial).
  DualSystem(fluid::DualTimeFlow& flow, const Parts& parts, double gamma, double dt, int couple_every,
             const RankLayout& layout = {});

  [[nodiscard]] bool rigid() const override { return parts_.dynamics == nullptr; }
  void set_state(const CoupledState& s) override;
  [[nodiscard]] CoupledState state() const override;
  [[nodiscard]] const CoupledState& step_start() const override { return start_; }
  [[nodiscard]] double stable_time_step(double) override { return dt_; }
  void step(double dt) override;
  [[nodiscard]] double time() const override { return time_; }
  [[nodiscard]] long step_count() const override { return step_; }
  [[nodiscard]] const fluid::State& flow_state() const override { return w_; }
  [[nodiscard]] const Points3& positions() const override { return x_; }
  [[nodiscard]] const corotational::PlateState& plate_state() const override { return s_.s; }
  [[nodiscard]] const CoupledEnergies& energies() const override { return e_; }
  [[nodiscard]] const motion::VolumeReport& volumes() const override { return volumes_; }
  [[nodiscard]] const CoupledTimings& timings() const override { return timings_; }
  [[nodiscard]] double residual() const override { return residual_; }
  [[nodiscard]] InnerStats inner() const override { return inner_; }
  /// Newton iterations of the plate in the last step (all its solves).
  [[nodiscard]] int newton_iterations() const { return newton_; }

 private:
  void check_cells(const motion::VolumeReport& v, double t);
  void energies_of_state();
  /// The flow's rows of whole-mesh positions (the array itself when serial).
  const Points3& local_rows(const Points3& global, Points3& local) const { return rows_.local_rows(global, local); }
  /// The flow state at the wing-surface nodes (collective on several ranks; rank_rows.hpp).
  const fluid::State& surface_state() { return rows_.surface_state(w_, flow_.reduction()); }
  /// Refreshes w_'s ghost nodes from their owners (nothing to do on one rank).
  void refresh_ghosts() { rows_.refresh_ghosts(w_, flow_.halo()); }

  fluid::DualTimeFlow& flow_;
  Parts parts_;
  double gamma_, dt_;
  int couple_every_;
  double time_ = 0;
  long step_ = 0;
  fluid::State w_;
  Points3 x_, x_before_;  // the whole mesh at n and (BDF2) at n-1
  corotational::ImplicitState s_, end_;
  Eigen::VectorXd f_air_, f_new_;  // load of the current state; of the step's end
  CoupledEnergies e_;
  motion::VolumeReport volumes_;
  CoupledTimings timings_;
  CoupledState start_;
  InnerStats inner_;
  double residual_ = 0;
  int newton_ = 0;
  RankRows rows_;      // the flow's rows in the whole mesh, and the copies between them
  Index n_whole_ = 0;  // nodes of the whole mesh (partitioned flow)
  Points3 xl_, xl2_;
};

}  // namespace del::coupled
