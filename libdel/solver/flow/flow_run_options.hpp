#pragma once
// The options of `delrun`'s flow-only run for a rigid wing (docs/run-folder.md), and the CLI11
// declaration of them. A condition left at NaN (or an empty string) is "not given": it is then
// taken from the --conditions TOML file, else from the built-in default (conditions.hpp), so
// the command line overrides the file and the file overrides the defaults.
//
// Wiring into a program (the lead's two lines):
//   del::flowrun::FlowRunOptions fo;  del::flowrun::add_flow_options(app, fo);
//   ... fo.mesh = inputs[0]; fo.wing = inputs.size() > 1 ? inputs[1] : ""; fo.run_dir = out;
//   return del::flowrun::run_flow(fo, ctx.provenance, ctx.log);
#include <CLI/CLI.hpp>
#include <limits>
#include <string>
#include <vector>

namespace del::flowrun {

inline constexpr double not_given = std::numeric_limits<double>::quiet_NaN();

struct FlowRunOptions {
  // Files (positional inputs and -o are the program's; it fills these).
  std::string mesh;        ///< mesh.h5 (del.mesh/1)
  std::string wing;        ///< wing.h5 (del.wing/1), optional: reference area/chord, lineage check
  std::string run_dir;     ///< run folder (created)
  std::string conditions;  ///< TOML conditions file (keys as in conditions.hpp), optional
  std::string restart;     ///< flow.h5 to start from (optional)
  std::string plot_script; ///< path of pipelines/plot_cp.py ("" : no PNG)

  // Mode and stopping.
  bool steady = false;      ///< local time stepping to a residual drop
  double residual_drop = not_given;  ///< steady: stop when residual / first residual <= this (default 1e-5)
  long max_steps = -1;      ///< steady: step limit (default 5000); time-accurate: total step count (0: by duration)
  double duration = not_given;       ///< time-accurate: end time (s, absolute, counted from the first run's t = 0)
  double dt = not_given;             ///< time-accurate: fixed step (s); not given: the stable step every step
  long history_every = 1;   ///< steps between history rows
  long progress_every = 50; ///< steps between residual lines on stderr

  // Free stream and gas (SI).
  double mach = not_given, density = not_given, speed_of_sound = not_given, temperature = not_given;
  double gamma = not_given, alpha_deg = not_given;
  std::string gas;  ///< air | r134a (default air)

  // Numerics (libdel/fluid FlowOptions).
  double cfl = not_given, k2 = not_given, k4 = not_given;
  long mass_sweeps = -1;
  bool lumped_mass = false;

  // Boundary kinds per face tag: "TAG=KIND" overrides of the docs/wings.md defaults.
  std::vector<std::string> bc;

  // Force coefficient references (wing.h5 /planform when given and these are not).
  double ref_area = not_given, ref_chord = not_given;
  std::vector<double> moment_ref;  ///< x y z (m); default: quarter root chord on the root LE
};

/// Declares every flow-run option on `app` (named options only; the program owns its
/// positional inputs and -o). A program with other run modes that share the meaning of
/// --duration and --dt declares those itself and passes `with_time_options = false`.
inline void add_flow_options(CLI::App& app, FlowRunOptions& o, bool with_time_options = true) {
  const char* g = "Flow run";
  app.add_flag("--steady", o.steady, "Steady flow by local time stepping to --residual-drop (else time-accurate)")->group(g);
  app.add_option("--conditions", o.conditions, "TOML file of conditions (command-line values override it)")->group(g);
  app.add_option("--restart", o.restart, "flow.h5 to start from (same mesh)")->group(g);
  app.add_option("--residual-drop", o.residual_drop, "Steady: stop when the density residual fell by this factor [1e-5]")->group(g);
  app.add_option("--max-steps", o.max_steps, "Steady: step limit [5000]; time-accurate: total steps (0: by --duration)")->group(g);
  if (with_time_options) {
    app.add_option("--duration", o.duration, "Time-accurate: end time (s, from the first run's start)")->group(g);
    app.add_option("--dt", o.dt, "Time-accurate: fixed time step (s) [the stable step from --cfl]")->group(g);
  }
  app.add_option("--history-every", o.history_every, "Steps between history rows")->capture_default_str()->group(g);
  app.add_option("--progress-every", o.progress_every, "Steps between residual lines on stderr")->capture_default_str()->group(g);
  app.add_option("--mach", o.mach, "Free-stream Mach number (> 0)")->group(g);
  app.add_option("--density", o.density, "Free-stream density (kg/m^3, > 0)")->group(g);
  app.add_option("--speed-of-sound", o.speed_of_sound, "Free-stream speed of sound (m/s) [from --temperature, else 340.29]")->group(g);
  app.add_option("--temperature", o.temperature, "Free-stream static temperature (K), instead of --speed-of-sound")->group(g);
  app.add_option("--gas", o.gas, "Gas: air (gamma 1.4, R 287.05) or r134a (gamma 1.13, R 81.49) [air]")->group(g);
  app.add_option("--gamma", o.gamma, "Ratio of specific heats [the gas's]")->group(g);
  app.add_option("--alpha", o.alpha_deg, "Angle of attack (deg, free stream in the x-z plane) [0]")->group(g);
  app.add_option("--cfl", o.cfl, "CFL number [steady 1.5, time-accurate 0.8]")->group(g);
  app.add_option("--k2", o.k2, "Dissipation: second-difference coefficient [1/4]")->group(g);
  app.add_option("--k4", o.k4, "Dissipation: fourth-difference coefficient [1/256]")->group(g);
  app.add_option("--mass-sweeps", o.mass_sweeps, "Jacobi sweeps of the consistent mass [3]")->group(g);
  app.add_flag("--lumped-mass", o.lumped_mass, "Lumped mass in time-accurate steps")->group(g);
  app.add_option("--bc", o.bc, "Boundary kind of a face tag, TAG=KIND (slip_wall, moving_wall, far_field, extrapolate); "
                 "defaults: 1 moving_wall, 2 3 far_field, 4-7 slip_wall")->group(g);
  app.add_option("--ref-area", o.ref_area, "Reference area of the coefficients (m^2) [wing.h5 half-wing area]")->group(g);
  app.add_option("--ref-chord", o.ref_chord, "Reference chord of the moment (m) [wing.h5 root chord]")->group(g);
  app.add_option("--moment-ref", o.moment_ref, "Moment reference point x y z (m) [quarter root chord]")->expected(3)->group(g);
}

}  // namespace del::flowrun
