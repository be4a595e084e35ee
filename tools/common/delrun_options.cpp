#include "tools/common/delrun_options.hpp"

#include "tools/common/flow_options.hpp"

namespace del::cli {

void add_delrun_options(CLI::App& app, DelrunCommandLine& cl) {
  auto& d = cl.run;
  auto& fo = d.flow;
  auto& co = d.coupled;
  auto& o = d.structure;
  app.add_flag("--structure-only", d.structure_only, "Run the wing plate without air (else a flow run)");
  app.add_option("inputs", d.inputs,
                 "coupled run: mesh.h5 wing.h5 modes.h5; flow run: mesh.h5 [wing.h5]; "
                 "--structure-only: wing.h5 modes.h5")
      ->required()
      ->expected(1, 3)
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", d.run_dir, "Run folder")->required();
  app.add_option("--partition", fo.partition,
                 "Parallel run (mpirun -n N delrun ...): part-NxL.h5 made by `partition` for this mesh and N "
                 "(another mesh or rank count: exit 3). Without it one rank needs none and N ranks partition on "
                 "the fly with 1 ghost layer (a note says how to save one and reuse it). Results are the serial "
                 "run's bit for bit on any N")
      ->check(CLI::ExistingFile)
      ->group("Parallel");

  const char* t = "Time (both modes)";
  app.add_option_function<double>(
         "--duration", [&fo, &co, &o](double v) { fo.duration = co.duration = o.duration = v; },
         "Duration (s). Structure: default --cycles first-bending periods; "
         "flow: end time counted from the first run's start")
      ->group(t);
  app.add_option_function<double>(
         "--dt", [&fo, &o](double v) { fo.dt = o.dt = v; },
         "Time step (s); default: the stable step (structure) or the step from --cfl (flow)")
      ->group(t);
  app.add_option_function<double>(
         "--cycles", [&co, &o](double v) { co.cycles = o.cycles = v; },
         "Duration in first-bending periods of modes.h5 [coupled 3, structure-only 10]")
      ->group(t);

  const char* cg = "Coupled run";
  app.add_option("--start-flow", co.start_flow,
                 "Steady rigid-wing flow.h5 to start from (same Mach, gamma, incidence; rescaled exactly "
                 "to --density and --speed-of-sound) [computed into RUN/steady/]")
      ->check(CLI::ExistingFile)
      ->group(cg);
  app.add_flag("--resume", co.resume, "Continue from the newest valid checkpoint of the run folder")->group(cg);
  app.add_flag("--rigid", co.rigid, "Hold the wing rigid (no structure, fixed mesh): the flow-only path")->group(cg);
  app.add_option("--checkpoint-every", co.checkpoint_every, "Steps between checkpoints (0: only at the end or a stop)")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--checkpoint-minutes", co.checkpoint_minutes, "Wall minutes between checkpoints (0: off)")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--keep-checkpoints", co.keep_checkpoints, "Newest checkpoints kept")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--max-wall", d.max_wall, "Stop with a checkpoint (exit 4) before this wall time: 3600, 90m, 12h")
      ->group(cg);
  app.add_option("--status-seconds", co.status_seconds, "Wall seconds between updates of status.json")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--snapshots-per-cycle", co.snapshots_per_cycle, "Flow snapshots per first-bending cycle (0: none)")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--mesh-motion", d.mesh_motion,
                 "Mesh motion: 'blend' (distance-weighted blend of the wing's displacement, weight 1/r^a, "
                 "evaluated hierarchically: carries 0.3-chord tip plunges with 10 deg twist, smallest volume ratio "
                 "0.24-0.45, where p = 1 springs invert at 30-55 % of them on the FX-35 and F-Wing meshes; ~0.03 s a "
                 "move on the production meshes) or 'springs' (edge springs 1/L^p, Gauss-Seidel sweeps; Batina 1990; "
                 "docs/motion-method.md 9)")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--blend-exponent", co.blend_exponent,
                 "Mesh motion 'blend': weight 1/r^a of the reference distance, integer 2..8")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--blend-tolerance", co.blend_tolerance,
                 "Mesh motion 'blend': tolerance of its hierarchical sums (clusters of wing nodes stand in for "
                 "their nodes where the estimated error is small; measured within 0.4 % of the wing displacement "
                 "of the exact blend at 0.1); 0: every pair exactly (0.3 s a move on the production mesh)")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--spring-sweeps", co.spring_sweeps, "Mesh motion: Gauss-Seidel sweeps per mesh move")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--spring-exponent", co.spring_exponent,
                 "Mesh motion: edge stiffness 1/L^p (Batina 1990: 1); 2 keeps the small cells "
                 "at the wing more rigid, for large wing motions")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--mesh-update", d.mesh_update,
                 "Mesh motion: 'stage' (every Runge-Kutta stage, docs/method.md 7) or 'step' (once per step: "
                 "midpoint mesh for every stage, interpolated masses; two geometries and one spring move per step "
                 "instead of five "
                 "and four; docs/coupled-run.md)")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--spring-tolerance", co.spring_tolerance,
                 "Mesh motion: sweep to this relative tolerance instead (0: off)")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--steady-drop", co.steady_drop, "Start-up: residual drop of the steady flow")
      ->capture_default_str()
      ->group(cg);
  app.add_option("--steady-max-steps", co.steady_max_steps, "Start-up: step limit of the steady flow")
      ->capture_default_str()
      ->group(cg);
  app.add_flag("--no-plot", cl.no_plot, "No response.png at the end")->group(cg);

  const char* ud = "Stopping once decided (coupled run; docs/coupled-run.md)";
  auto& u = co.until_decided;
  app.add_flag("--until-decided", u.enabled,
               "Classify the tip response at every first-bending cycle (the classify program's code) and end the "
               "run (exit 0, status finished) once the same decided class held for --decided-cycles consecutive "
               "cycles, else at --max-cycles; status.json, history.h5 and the last line say why it ended and the "
               "verdict. --resume continues the decision and stops at the same step")
      ->group(ud);
  app.add_option("--max-cycles", d.max_cycles,
                 "--until-decided: the longest run, in first-bending cycles (replaces --cycles), e.g. 20")
      ->group(ud);
  app.add_option("--confidence", u.confidence,
                 "--until-decided: the level at which a class counts as decided (classify --confidence)")
      ->capture_default_str()
      ->group(ud);
  app.add_option("--decided-cycles", u.cycles,
                 "--until-decided: consecutive cycles (one check each) the decided class must hold")
      ->capture_default_str()
      ->group(ud);

  const char* dg = "Time scheme (coupled run)";
  auto& du = co.dual;
  app.add_option("--time-scheme", d.time_scheme,
                 "'explicit': the five-stage DEL step at the stable step (docs/method.md 7); 'dual': dual time "
                 "stepping, BDF2 flow converged in pseudo time, Newmark plate with physical mass, strongly coupled "
                 "(docs/method.md 9); with --rigid the flow alone. Both run on N ranks (mpirun -n N) with the serial "
                 "run's bits")
      ->capture_default_str()
      ->group(dg);
  app.add_option("--steps-per-cycle", du.steps_per_cycle,
                 "dual: physical steps per first-bending period (unless --dt), rounded to end on the end time")
      ->capture_default_str()
      ->group(dg);
  app.add_option("--inner-drop", du.inner_drop, "dual: inner iterations stop when the residual has fallen by this")
      ->capture_default_str()
      ->group(dg);
  app.add_option("--inner-max", du.inner_max, "dual: ... or after this many pseudo iterations per step")
      ->capture_default_str()
      ->group(dg);
  app.add_option("--couple-every", du.couple_every,
                 "dual: pseudo iterations between updates of the plate, wing surface and mesh")
      ->capture_default_str()
      ->group(dg);
  app.add_option("--pseudo-cfl", du.pseudo_cfl,
                 "dual: CFL of the local pseudo-time steps (rk5 at most 10; lusgs takes large ones, e.g. 1e4)")
      ->capture_default_str()
      ->group(dg);
  app.add_option("--pseudo-solver", du.pseudo_solver,
                 "dual: the pseudo-time iteration: 'rk5' the five-stage smoother (5 residuals per iteration); "
                 "'lusgs' implicit pseudo steps preconditioned by LU-SGS sweeps on the edge graph (1 residual per "
                 "iteration; docs/method.md 9; one rank only: its sweeps follow the whole mesh's node order); "
                 "'newton-krylov' one inexact Newton step per iteration, matrix-free FGMRES preconditioned by the "
                 "LU-SGS sweep (one rank only; give it --pseudo-cfl 1e3, --lusgs-omega 0.5 and --couple-every 1, "
                 "docs/coupled-run.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"rk5", "lusgs", "newton-krylov"}))
      ->group(dg);
  app.add_option("--lusgs-sweeps", du.lusgs_sweeps,
                 "dual, lusgs: symmetric Gauss-Seidel passes per pseudo iteration (1: the LU-SGS factorization)")
      ->capture_default_str()
      ->check(CLI::Range(1, 20))
      ->group(dg);
  app.add_option("--lusgs-omega", du.lusgs_omega,
                 "dual, lusgs: factor of the spectral radii in the sweeps' operator (1: diagonally dominant; 0.25-0.5 "
                 "converge faster on the tiny FX-35 mesh, 0.25 diverged on coarse)")
      ->capture_default_str()
      ->check(CLI::Range(0.25, 4.0))
      ->group(dg);
  app.add_option("--krylov-dim", du.krylov_dim,
                 "dual, newton-krylov: FGMRES vectors per Newton step (the restart length)")
      ->capture_default_str()
      ->check(CLI::Range(1, 200))
      ->group(dg);
  app.add_option("--krylov-restarts", du.krylov_restarts,
                 "dual, newton-krylov: FGMRES restarts after the first cycle of --krylov-dim vectors")
      ->capture_default_str()
      ->check(CLI::Range(0, 50))
      ->group(dg);
  app.add_option("--krylov-tol", du.krylov_tol,
                 "dual, newton-krylov: the linear residual drop that ends a Newton step's FGMRES (forcing term; "
                 "loosened up to 0.5 when the stopping rule needs less, docs/method.md 9)")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 0.99))
      ->group(dg);
  app.add_flag("--krylov-frozen-switch", du.frozen_switch,
               "dual, newton-krylov: freeze the dissipation's pressure switch at the Newton step's iterate in the "
               "Jacobian-vector differences (default: re-evaluated; frozen, the Newton steps stall, "
               "docs/coupled-run.md)")
      ->group(dg);
  app.add_option("--residual-smoothing", du.smoothing,
                 "dual: implicit residual smoothing coefficient on the edge graph (0: off; with ~0.5 raise "
                 "--pseudo-cfl to ~4)")
      ->capture_default_str()
      ->group(dg);
  app.add_flag("--dual-remedies", du.remedies,
               "dual: the plate mass with the explicit run's remedies (--rotary-scaling, --selective-mass) "
               "instead of the physical one, to compare the schemes on the same plate")
      ->group(dg);
  app.add_option("--plate-rho-inf", du.plate_rho_inf,
                 "dual: the plate's generalized-alpha spectral radius at infinite step, in [0, 1]: 1 is Newmark's "
                 "average acceleration (undamped); below 1 the unresolved membrane modes are damped towards it per "
                 "step, which keeps Newton converging at limit-cycle amplitudes, while a mode resolved by 100 steps "
                 "a cycle loses ~1e-7 per cycle at 0.9 (docs/coupled-run.md)")
      ->capture_default_str()
      ->group(dg);

  const char* s = "Structure (coupled and structure-only runs)";
  app.add_option("--kick-mode", o.kick_mode, "Mode to kick: 1-based index or label (1B, 1T, 2B, ...)")
      ->capture_default_str()
      ->group(s);
  app.add_option("--kick-velocity", o.kick_velocity, "Peak transverse velocity of the kicked shape (m/s)")
      ->capture_default_str()
      ->group(s);
  app.add_option("--tip-load", o.tip_load,
                 "Start instead from rest at the static equilibrium under this tip load (N, +z)")
      ->capture_default_str()
      ->group(s);
  app.add_option("--safety", o.safety, "Fraction of the five-stage bound omega_max dt = 4")
      ->capture_default_str()
      ->group(s);
  app.add_option("--rotary-scaling", o.rotary_scaling,
                 "Stable-step remedy: factor on the rotary inertia (1 = physical)")
      ->capture_default_str()
      ->group(s);
  app.add_option("--in-plane-scaling", o.in_plane_scaling,
                 "Stable-step remedy: factor on the in-plane mass (1 = physical)")
      ->capture_default_str()
      ->group(s);
  app.add_option("--selective-mass", o.in_plane_selective,
                 "Stable-step remedy: selective in-plane mass beta (Olovsson et al. 2005; "
                 "translations keep their mass; 0 = off)")
      ->capture_default_str()
      ->group(s);
  app.add_option_function<long>(
         "--state-every", [&co, &o](long v) { co.state_every = o.state_every = v; },
         "Steps between samples of the structural state (history /state, read by modal-ke) [20; dual: 1]")
      ->check(CLI::PositiveNumber)
      ->group(s);
  app.add_flag("--plot", cl.plot, "Also write response.png with pipelines/plot_response.py")->group(s);
  add_flow_options(app, fo, /*with_time_options=*/false);
}

}  // namespace del::cli
