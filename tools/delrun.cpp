// delrun: the DEL time-marching run. Three modes, chosen by the inputs:
//   coupled run (mesh.h5 wing.h5 modes.h5): the wing and the air in the same time step, from the
//     steady rigid-wing flow and a kick in a mode, with history, status, snapshots, checkpoints,
//     --resume and exit 4 on SIGTERM/--max-wall (libdel/solver/coupled, docs/run-folder.md);
//   flow run (mesh.h5 [wing.h5]): the Euler flow about the rigid wing in the tunnel, steady
//     (--steady, local time steps to a residual drop) or time-accurate;
//   --structure-only (wing.h5 modes.h5): the wing plate without air (nonlinear corotational
//     plate, explicit five-stage integration), from a kick in a mode or a static tip load.
//
// Reads   mesh.h5 (del.mesh/1), wing.h5 (del.wing/1), modes.h5 (del.modes/1) as the mode needs
// Writes  <run>/ (history.h5, status.json, flow.h5, checkpoints/, snapshots/ ...)
// Sample runs:
//   delrun mesh.h5 wing.h5 modes.h5 --mach 0.93 --density 0.08 --cycles 3 -o runs/M0.93-rho0.08/
//   delrun mesh.h5 wing.h5 modes.h5 --mach 0.93 --density 0.08 --cycles 3 -o runs/M0.93-rho0.08/ --resume
//   delrun mesh.h5 wing.h5 --steady --mach 0.93 --density 0.08 -o runs/M0.93-steady/
//   delrun mesh.h5 wing.h5 --restart runs/M0.93-steady/flow.h5 --duration 0.1 --mach 0.93 --density 0.08 -o runs/M0.93-t/
//   delrun --structure-only wing.h5 modes.h5 -o runs/fx35-free/
//   delrun --structure-only wing.h5 modes.h5 -o runs/fx35-1T/ --kick-mode 1T --kick-velocity 0.5 --cycles 20
#include <cmath>
#include <filesystem>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/solver/coupled/coupled_run.hpp"
#include "libdel/solver/flow/flow_run.hpp"
#include "libdel/solver/flow/flow_run_options.hpp"
#include "libdel/solver/structure_run.hpp"
#include "tools/common/cli.hpp"

namespace {

// Plot scripts ship in the source tree's pipelines/, found relative to the build's bin/ or the
// source tree's tools/.
std::string find_script(const std::string& name) {
  const auto exe = std::filesystem::canonical("/proc/self/exe").parent_path();
  for (const auto& cand : {exe / "../../pipelines" / name, exe / "../pipelines" / name})
    if (std::filesystem::exists(cand)) return std::filesystem::canonical(cand).string();
  return {};
}

// "90", "90s", "15m", "2h" -> seconds (exit 3 otherwise).
double parse_wall(const std::string& text) {
  if (text.empty()) return 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const std::string unit = end ? std::string(end) : "";
  double scale = 0;
  if (unit.empty() || unit == "s") scale = 1;
  if (unit == "m" || unit == "min") scale = 60;
  if (unit == "h") scale = 3600;
  DEL_REQUIRE(end != text.c_str() && scale > 0 && std::isfinite(v) && v > 0,
              "--max-wall '" << text << "': give a positive time in s, m or h (e.g. 3600, 90m, 12h)");
  return v * scale;
}

}  // namespace

int main(int argc, char** argv) {
  del::cli::Tool tool(
      "delrun",
      "Time-marching run of the DEL method, into a run folder. The inputs choose the mode.\n"
      "Coupled run (mesh.h5 wing.h5 modes.h5): the wing and the air in the same time step (Direct\n"
      "Eulerian-Lagrangian method): start from the steady rigid-wing flow (--start-flow, or computed into\n"
      "RUN/steady/), kick a mode (default 1, first bending), march --cycles first-bending periods or\n"
      "--duration seconds. Writes history.h5 (tip response, CL/CM, energies, work of the air, min cell\n"
      "volume ratio; plate state every --state-every steps), status.json (where the run stands, ETA),\n"
      "snapshots/ + flow-series.xdmf (ParaView animation), checkpoints/ (every --checkpoint-every steps\n"
      "or --checkpoint-minutes), flow.h5 and response.png at the end. SIGINT/SIGTERM/--max-wall: checkpoint,\n"
      "exit 4; rerun the same command with --resume to continue exactly where it stopped.\n"
      "Flow run (mesh.h5 [wing.h5]): the Euler flow about the rigid wing in the tunnel (ALE Galerkin finite elements,\n"
      "Jameson-Mavriplis dissipation, five-stage Runge-Kutta); --steady converges with local time steps to\n"
      "--residual-drop, otherwise time-accurate with the global step; writes flow.h5 (restartable with\n"
      "--restart), history.h5 (residual, CL, CD, CM), surface Cp, flow.xdmf and cp.png.\n"
      "--structure-only: the wing plate without air, the nonlinear corotational CST + DST plate with von\n"
      "Karman terms and finite-rotation directors, integrated by the explicit five-stage scheme at its\n"
      "stable step (rotary-inertia and in-plane mass scaling as the stable-step remedy), started from a\n"
      "velocity kick in one mode of modes.h5 or from the static equilibrium under a tip load. Writes\n"
      "history.h5: tip LE/TE displacements (m), tip plunge (m) and pitch (rad), kinetic and strain energy\n"
      "and external work (J) every step, the state every --state-every steps. SIGINT/SIGTERM stop at the\n"
      "end of a step with the history flushed (exit 4; no checkpoint/resume yet).",
      "  delrun mesh.h5 wing.h5 modes.h5 --mach 0.93 --density 0.08 --cycles 3 -o runs/M0.93-rho0.08/\n"
      "  delrun mesh.h5 wing.h5 modes.h5 --mach 0.93 --density 0.2 --start-flow runs/M0.93-rho0.08/steady/flow.h5 -o runs/M0.93-rho0.2/\n"
      "  delrun mesh.h5 wing.h5 modes.h5 --mach 0.93 --density 0.08 --cycles 3 -o runs/M0.93-rho0.08/ --resume\n"
      "  delrun mesh.h5 wing.h5 --steady --mach 0.93 --density 0.08 -o runs/M0.93-steady/\n"
      "  delrun mesh.h5 wing.h5 --restart runs/M0.93-steady/flow.h5 --duration 0.1 --mach 0.93 --density 0.08 -o runs/t/\n"
      "  delrun --structure-only wing.h5 modes.h5 -o runs/fx35-free/\n"
      "  delrun --structure-only wing.h5 modes.h5 -o runs/fx35-1T/ --kick-mode 1T --kick-velocity 0.5 --cycles 20\n"
      "  delrun --structure-only wing.h5 modes.h5 -o runs/tip/ --tip-load 20 --duration 0.5 --plot");
  del::solver::StructureRunOptions o;
  del::flowrun::FlowRunOptions fo;
  del::coupled::CoupledRunOptions co;
  std::string max_wall;
  double cycles = del::flowrun::not_given;
  bool no_plot = false;
  std::string mesh_update = "step";
  std::vector<std::string> inputs;
  std::string run_dir;
  bool structure_only = false;
  double duration = del::flowrun::not_given, dt = del::flowrun::not_given;
  auto& app = tool.app();
  app.add_flag("--structure-only", structure_only, "Run the wing plate without air (else a flow run)");
  app.add_option("inputs", inputs, "coupled run: mesh.h5 wing.h5 modes.h5; flow run: mesh.h5 [wing.h5]; "
                 "--structure-only: wing.h5 modes.h5")
      ->required()->expected(1, 3)->check(CLI::ExistingFile);
  app.add_option("-o,--output", run_dir, "Run folder")->required();
  const char* t = "Time (both modes)";
  app.add_option("--duration", duration, "Duration (s). Structure: default --cycles first-bending periods; "
                 "flow: end time counted from the first run's start")->group(t);
  app.add_option("--dt", dt, "Time step (s); default: the stable step (structure) or the step from --cfl (flow)")->group(t);
  app.add_option("--cycles", cycles, "Duration in first-bending periods of modes.h5 [coupled 3, structure-only 10]")->group(t);
  const char* cg = "Coupled run";
  app.add_option("--start-flow", co.start_flow, "Steady rigid-wing flow.h5 to start from (same Mach, speed of sound, gamma, "
                 "incidence; rescaled exactly to --density) [computed into RUN/steady/]")->check(CLI::ExistingFile)->group(cg);
  app.add_flag("--resume", co.resume, "Continue from the newest valid checkpoint of the run folder")->group(cg);
  app.add_flag("--rigid", co.rigid, "Hold the wing rigid (no structure, fixed mesh): the flow-only path")->group(cg);
  app.add_option("--checkpoint-every", co.checkpoint_every, "Steps between checkpoints (0: only at the end or a stop)")->capture_default_str()->group(cg);
  app.add_option("--checkpoint-minutes", co.checkpoint_minutes, "Wall minutes between checkpoints (0: off)")->capture_default_str()->group(cg);
  app.add_option("--keep-checkpoints", co.keep_checkpoints, "Newest checkpoints kept")->capture_default_str()->group(cg);
  app.add_option("--max-wall", max_wall, "Stop with a checkpoint (exit 4) before this wall time: 3600, 90m, 12h")->group(cg);
  app.add_option("--status-seconds", co.status_seconds, "Wall seconds between updates of status.json")->capture_default_str()->group(cg);
  app.add_option("--snapshots-per-cycle", co.snapshots_per_cycle, "Flow snapshots per first-bending cycle (0: none)")->capture_default_str()->group(cg);
  app.add_option("--spring-sweeps", co.spring_sweeps, "Mesh motion: Gauss-Seidel sweeps per mesh move")->capture_default_str()->group(cg);
  app.add_option("--spring-exponent", co.spring_exponent, "Mesh motion: edge stiffness 1/L^p (Batina 1990: 1); 2 keeps the small cells "
                 "at the wing more rigid, for large wing motions")->capture_default_str()->group(cg);
  app.add_option("--mesh-update", mesh_update, "Mesh motion: 'stage' (every Runge-Kutta stage, docs/method.md 7) or 'step' (once per step: "
                 "midpoint mesh for every stage, interpolated masses; two geometries and one spring move per step instead of five "
                 "and four; docs/coupled-run.md)")->capture_default_str()->group(cg);
  app.add_option("--spring-tolerance", co.spring_tolerance, "Mesh motion: sweep to this relative tolerance instead (0: off)")->capture_default_str()->group(cg);
  app.add_option("--steady-drop", co.steady_drop, "Start-up: residual drop of the steady flow")->capture_default_str()->group(cg);
  app.add_option("--steady-max-steps", co.steady_max_steps, "Start-up: step limit of the steady flow")->capture_default_str()->group(cg);
  app.add_flag("--no-plot", no_plot, "No response.png at the end")->group(cg);
  const char* s = "Structure (coupled and structure-only runs)";
  app.add_option("--kick-mode", o.kick_mode, "Mode to kick: 1-based index or label (1B, 1T, 2B, ...)")->capture_default_str()->group(s);
  app.add_option("--kick-velocity", o.kick_velocity, "Peak transverse velocity of the kicked shape (m/s)")->capture_default_str()->group(s);
  app.add_option("--tip-load", o.tip_load, "Start instead from rest at the static equilibrium under this tip load (N, +z)")->capture_default_str()->group(s);

  app.add_option("--safety", o.safety, "Fraction of the five-stage bound omega_max dt = 4")->capture_default_str()->group(s);
  app.add_option("--rotary-scaling", o.rotary_scaling, "Stable-step remedy: factor on the rotary inertia (1 = physical)")->capture_default_str()->group(s);
  app.add_option("--in-plane-scaling", o.in_plane_scaling, "Stable-step remedy: factor on the in-plane mass (1 = physical)")->capture_default_str()->group(s);
  app.add_option("--selective-mass", o.in_plane_selective, "Stable-step remedy: selective in-plane mass beta (Olovsson et al. 2005; "
                 "translations keep their mass; 0 = off)")->capture_default_str()->group(s);
  app.add_option("--state-every", o.state_every, "Steps between samples of the structural state")->capture_default_str()->group(s);
  app.add_flag("--plot", o.plot, "Also write response.png with pipelines/plot_response.py")->group(s);
  del::flowrun::add_flow_options(app, fo, /*with_time_options=*/false);
  return tool.run(argc, argv, [&](const del::cli::Context& ctx) {
    if (!structure_only && inputs.size() == 3) {
      co.mesh = inputs[0];
      co.wing = inputs[1];
      co.modes = inputs[2];
      co.run_dir = run_dir;
      co.duration = std::isnan(duration) ? 0.0 : duration;
      co.cycles = std::isnan(cycles) ? 3.0 : cycles;
      co.max_steps = fo.max_steps > 0 ? fo.max_steps : 0;
      fo.dt = dt;
      co.max_wall = parse_wall(max_wall);
      co.state_every = o.state_every;
      co.progress_every = fo.progress_every;
      co.plot = !no_plot;
      DEL_REQUIRE(mesh_update == "stage" || mesh_update == "step",
                  "--mesh-update '" << mesh_update << "': give 'stage' or 'step'");
      co.mesh_update = mesh_update == "step" ? del::coupled::MeshUpdate::step : del::coupled::MeshUpdate::stage;
      co.plot_script = find_script("plot_response.py");
      fo.plot_script = find_script("plot_cp.py");
      const auto r = del::coupled::run_coupled(co, fo, o, ctx.provenance, ctx.log);
      const auto& t = r.timings;
      const double steps = std::max<double>(1.0, static_cast<double>(r.steps_this_run));
      std::ostringstream os;
      os.precision(4);
      os << "delrun coupled: " << r.status << " at t = " << r.end_time << " s (" << r.cycles << " first-bending cycles, "
         << r.steps << " steps, " << r.steps_this_run << " this run, " << r.seconds << " s wall); per step CPU ms: flow "
         << 1e3 * t.flow / steps << ", mesh motion " << 1e3 * t.motion / steps << ", structure " << 1e3 * t.structure / steps
         << ", coupling " << 1e3 * t.coupling / steps << ", output (wall) " << 1e3 * r.output_seconds / steps
         << "; work of the air " << r.air_work << " J; checkpoint " << r.checkpoint;
      ctx.log.result(os.str());
      return;
    }
    DEL_REQUIRE(structure_only || inputs.size() <= 2, "delrun: three inputs are a coupled run (mesh.h5 wing.h5 modes.h5); "
                                                      "--structure-only takes wing.h5 modes.h5");
    if (!structure_only) {
      fo.mesh = inputs.at(0);
      if (inputs.size() > 1) fo.wing = inputs[1];
      fo.run_dir = run_dir;
      fo.duration = duration;
      fo.dt = dt;
      fo.plot_script = find_script("plot_cp.py");
      (void)del::flowrun::run_flow(fo, ctx.provenance, ctx.log);
      return;
    }
    DEL_REQUIRE(inputs.size() == 2, "delrun --structure-only: needs wing.h5 and modes.h5, got " << inputs.size() << " file");
    o.wing = inputs[0];
    o.modes = inputs[1];
    o.run_dir = run_dir;
    o.duration = std::isnan(duration) ? 0.0 : duration;
    if (!std::isnan(cycles)) o.cycles = cycles;
    o.dt = std::isnan(dt) ? 0.0 : dt;
    if (o.plot) {
      o.plot_script = find_script("plot_response.py");
      if (o.plot_script.empty()) ctx.log.note("pipelines/plot_response.py not found; no plot");
    }
    const auto r = del::solver::run_structure_only(o, ctx.provenance, ctx.log);
    std::ostringstream os;
    os << "delrun --structure-only: " << r.steps << " steps of " << r.dt << " s to t = " << r.end_time << " s, "
       << r.seconds_per_step * 1e3 << " ms/step, max energy error " << r.energy_drift
       << (r.stopped ? " (stopped by signal)" : "");
    ctx.log.result(os.str());
    if (r.stopped) DEL_FAIL(stopped, "stopped by signal at t = " << r.end_time << " s; history flushed (no checkpoint yet)");
  });
}
