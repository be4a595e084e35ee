#pragma once
// The options of `delrun`'s coupled run (docs/run-folder.md): the wing and the air in the
// same time step. The flow conditions and numerics are the flow run's (flow_run_options.hpp: the
// same names, the same --conditions TOML file); the structure's are the structure-only run's
// (kick mode and velocity, mass scaling, safety); this struct holds what only the coupled run has.
#include <optional>
#include <string>

#include "libdel/motion/spring_mesh.hpp"
#include "libdel/solver/flow/flow_run_options.hpp"
#include "libdel/solver/structure_run.hpp"

namespace del::coupled {

/// When the fluid mesh moves (`--mesh-update`).
///   stage: every Runge-Kutta stage, as docs/method.md section 7 writes the DEL stage (five
///          geometries and four spring moves per step);
///   step:  once per step, to the end position the plate's quadratic path predicts, with every
///          stage's residual on the midpoint mesh and the stage masses interpolated
///          (FlowSolver::set_step_mesh): two geometries and one spring move per step. The plate,
///          its loads and the air still exchange forces in every stage.
enum class MeshUpdate { stage, step };

/// How the run marches in time (`--time-scheme`): the explicit five-stage DEL step at the stable
/// step (docs/method.md section 7), or dual time stepping at a physical step chosen for accuracy
/// (BDF2 flow with pseudo-time inner iterations, generalized-alpha plate, strong coupling: section 9).
enum class TimeScheme { explicit_rk, dual };

/// The dual scheme's settings (`--steps-per-cycle`, `--inner-drop`, ...; docs/coupled-run.md).
struct DualRunOptions {
  double steps_per_cycle = 100;       ///< physical steps per first-bending period (unless --dt)
  double inner_drop = 1e-3;           ///< inner iterations stop at this residual drop ...
  int inner_max = 60;                 ///< ... or after this many
  int couple_every = 4;               ///< pseudo iterations between plate and mesh updates
  double pseudo_cfl = 2.0;            ///< CFL of the local pseudo-time steps
  std::string pseudo_solver = "rk5";  ///< "rk5" (five-stage smoother), "lusgs" (implicit, LU-SGS sweeps) or
                                      ///< "newton-krylov" (Newton steps, LU-SGS-preconditioned FGMRES)
  double lusgs_omega = 1.0;           ///< LU-SGS dissipation factor of the sweeps' spectral radii
  int lusgs_sweeps = 1;               ///< symmetric Gauss-Seidel passes per LU-SGS pseudo iteration
  int krylov_dim = 40;                ///< newton-krylov: FGMRES vectors per cycle
  int krylov_restarts = 0;            ///< newton-krylov: FGMRES restarts after the first cycle
  double krylov_tol = 0.1;            ///< newton-krylov: linear residual drop per Newton step
  bool frozen_switch = false;         ///< newton-krylov: the iterate's pressure switch in the J v differences
  double smoothing = 0.0;             ///< implicit residual smoothing coefficient (0: off)
  bool remedies = false;              ///< plate mass with the explicit run's stable-step remedies (default physical)
  /// The plate's generalized-alpha spectral radius (1: average acceleration, undamped). 0.9: the
  /// membrane modes damped, the resolved ones not (docs/coupled-run.md "Limit-cycle amplitudes").
  double plate_rho_inf = 0.9;
};

/// Stopping once the verdict is certain (`--until-decided`; docs/coupled-run.md "Stopping once
/// decided"): at every first-bending cycle the tip response so far is classified
/// (del::post::classify, the code of the classify program) and the run ends (exit 0) once the same
/// decided class has held for `cycles` consecutive checks; else at the run's end time, which
/// --max-cycles sets.
struct UntilDecidedOptions {
  bool enabled = false;
  double confidence = 0.95;  ///< the level a class must reach to count as decided (classify --confidence)
  int cycles = 3;            ///< consecutive checks (one per first-bending cycle) the class must hold
  /// The settings a resumed run must share with the checkpoint's, to stop at the same step.
  [[nodiscard]] std::string key() const;
};

struct CoupledRunOptions {
  std::string mesh, wing, modes, run_dir;  ///< inputs and run folder (the program fills them)
  std::string start_flow;  ///< flow.h5 of the steady rigid-wing flow to start from ("" : computed in <run>/steady/)
  bool rigid = false;      ///< hold the wing rigid (no structure, fixed mesh): the flow-only path
  bool resume = false;     ///< continue from the newest valid checkpoint of the run folder

  // Duration: --duration (s) when given, else --cycles (first-bending periods of modes.h5).
  std::optional<double> duration;
  double cycles = 3;
  long max_steps = 0;  ///< > 0: stop after this many steps in total

  // Cadences.
  long checkpoint_every = 5000;    ///< steps between checkpoints (0: only at the end and on stop)
  double checkpoint_minutes = 30;  ///< wall minutes between checkpoints (0: off)
  int keep_checkpoints = 3;        ///< newest K kept
  double status_seconds = 10;      ///< wall seconds between status-file updates
  double snapshots_per_cycle = 8;  ///< flow snapshots per first-bending cycle (0: none)
  /// Steps between samples of the structural state (history /state, what modal-ke and the modal
  /// fits of classify read); 0: the scheme's own, state_every_of().
  long state_every = 0;
  double max_wall = 0;  ///< s; > 0: stop (exit 4, checkpoint) before this wall time is used

  // Mesh motion (libdel/motion).
  motion::MotionMethod mesh_motion = motion::MotionMethod::blend;  ///< --mesh-motion blend|springs
  int blend_exponent = 6;                                          ///< --blend-exponent: weight 1/r^a
  double blend_tolerance = 0.1;               ///< --blend-tolerance: of the blend's hierarchical sums (0: exact)
  int spring_sweeps = 3;                      ///< Gauss-Seidel sweeps per mesh move (with the predictor)
  double spring_tolerance = 0;                ///< > 0: sweep to this relative tolerance instead
  double spring_exponent = 1;                 ///< edge stiffness k = 1 / L^p (Batina: p = 1); p > 1 stiffens the
                                              ///< small cells at the wing so they follow it more rigidly
  MeshUpdate mesh_update = MeshUpdate::step;  ///< when the mesh moves (see MeshUpdate)

  TimeScheme time_scheme = TimeScheme::explicit_rk;
  DualRunOptions dual;

  UntilDecidedOptions until_decided;  ///< --until-decided, --confidence, --decided-cycles

  // Steady start-up (when no --start-flow): local time steps to this drop, at most this many steps.
  double steady_drop = 1e-4;
  long steady_max_steps = 3000;
};

/// The structural-state cadence of a run: --state-every when given, else every 20 steps of the
/// explicit scheme (thousands of steps a first-bending cycle) and every step of the dual scheme,
/// whose 100 or so steps a cycle would otherwise leave the modal fits 5 samples a cycle.
[[nodiscard]] inline long state_every_of(const CoupledRunOptions& o) {
  if (o.state_every > 0) return o.state_every;
  return o.time_scheme == TimeScheme::dual ? 1 : 20;
}

}  // namespace del::coupled
