#include "tools/common/flow_options.hpp"

namespace del::cli {

void add_flow_options(CLI::App& app, flowrun::FlowRunOptions& o, bool with_time_options) {
  const char* g = "Flow run";
  app.add_flag("--steady", o.steady, "Steady flow by local time stepping to --residual-drop (else time-accurate)")
      ->group(g);
  app.add_option("--conditions", o.conditions, "TOML file of conditions (command-line values override it)")->group(g);
  app.add_option("--restart", o.restart, "flow.h5 to start from (same mesh)")->group(g);
  app.add_option("--residual-drop", o.residual_drop,
                 "Steady: stop when the density residual fell by this factor [1e-5]")
      ->group(g);
  app.add_option("--max-steps", o.max_steps, "Steady: step limit [5000]; time-accurate: total steps (0: by --duration)")
      ->group(g);
  if (with_time_options) {
    app.add_option("--duration", o.duration, "Time-accurate: end time (s, from the first run's start)")->group(g);
    app.add_option("--dt", o.dt, "Time-accurate: fixed time step (s) [the stable step from --cfl]")->group(g);
  }
  app.add_option("--history-every", o.history_every, "Steps between history rows")->capture_default_str()->group(g);
  app.add_option("--progress-every", o.progress_every, "Steps between residual lines on stderr")
      ->capture_default_str()
      ->group(g);
  app.add_option("--mach", o.mach, "Free-stream Mach number (> 0)")->group(g);
  app.add_option("--density", o.density, "Free-stream density (kg/m^3, > 0)")->group(g);
  app.add_option("--speed-of-sound", o.speed_of_sound,
                 "Free-stream speed of sound (m/s) [from --temperature, else 340.29]")
      ->group(g);
  app.add_option("--temperature", o.temperature, "Free-stream static temperature (K), instead of --speed-of-sound")
      ->group(g);
  app.add_option("--gas", o.gas, "Gas: air (gamma 1.4, R 287.05) or r134a (gamma 1.13, R 81.49) [air]")->group(g);
  app.add_option("--gamma", o.gamma, "Ratio of specific heats [the gas's]")->group(g);
  app.add_option("--alpha", o.alpha_deg, "Angle of attack (deg, free stream in the x-z plane) [0]")->group(g);
  app.add_option("--cfl", o.cfl, "CFL number [steady 1.5, time-accurate 0.8]")->group(g);
  app.add_option("--k2", o.k2, "Dissipation: second-difference coefficient [1/4]")->group(g);
  app.add_option("--k4", o.k4, "Dissipation: fourth-difference coefficient [1/256]")->group(g);
  app.add_option("--mass-sweeps", o.mass_sweeps, "Jacobi sweeps of the consistent mass [3]")->group(g);
  app.add_flag("--lumped-mass", o.lumped_mass, "Lumped mass in time-accurate steps")->group(g);
  app.add_option("--bc", o.bc,
                 "Boundary kind of a face tag, TAG=KIND (slip_wall, moving_wall, far_field, extrapolate); "
                 "defaults: 1 moving_wall, 2 3 far_field, 4-7 slip_wall")
      ->group(g);
  app.add_option("--ref-area", o.ref_area, "Reference area of the coefficients (m^2) [wing.h5 half-wing area]")
      ->group(g);
  app.add_option("--ref-chord", o.ref_chord, "Reference chord of the moment (m) [wing.h5 root chord]")->group(g);
  app.add_option("--moment-ref", o.moment_ref, "Moment reference point x y z (m) [quarter root chord]")
      ->expected(3)
      ->group(g);
}

}  // namespace del::cli
