#pragma once
// The options of `delrun`'s flow-only run for a rigid wing (docs/run-folder.md). A condition
// left empty (std::nullopt, or an empty string) is "not given": it is then taken from the
// --conditions TOML file, else from the built-in default (conditions.hpp), so the command line
// overrides the file and the file overrides the defaults. The programs declare these on their
// command line with tools/common/flow_options.hpp.
#include <optional>
#include <string>
#include <vector>

namespace del::par {
class World;
}

namespace del::flowrun {

struct FlowRunOptions {
  // Files (positional inputs and -o are the program's; it fills these).
  std::string mesh;        ///< mesh.h5 (del.mesh/1)
  std::string wing;        ///< wing.h5 (del.wing/1), optional: reference area/chord, lineage check
  std::string run_dir;     ///< run folder (created)
  std::string conditions;  ///< TOML conditions file (keys as in conditions.hpp), optional
  std::string restart;     ///< flow.h5 to start from (optional)
  std::string partition;   ///< part-NxL.h5 of the mesh for the run's rank count (optional)
  /// The ranks the run spans (the program's MPI world); null: one rank.
  const par::World* world = nullptr;

  // Mode and stopping.
  bool steady = false;                  ///< local time stepping to a residual drop
  std::optional<double> residual_drop;  ///< steady: stop when residual / first residual <= this (default 1e-5)
  std::optional<long>
      max_steps;  ///< steady: step limit (default 5000); time-accurate: total step count (0: by duration)
  std::optional<double> duration;  ///< time-accurate: end time (s, absolute, counted from the first run's t = 0)
  std::optional<double> dt;        ///< time-accurate: fixed step (s); not given: the stable step every step
  long history_every = 1;          ///< steps between history rows
  long progress_every = 50;        ///< steps between residual lines on stderr

  // Free stream and gas (SI).
  std::optional<double> mach, density, speed_of_sound, temperature;
  std::optional<double> gamma, alpha_deg;
  std::string gas;  ///< air | r134a (default air)

  // Numerics (libdel/fluid FlowOptions).
  std::optional<double> cfl, k2, k4;
  std::optional<int> mass_sweeps;
  bool lumped_mass = false;

  // Boundary kinds per face tag: "TAG=KIND" overrides of the docs/wings.md defaults.
  std::vector<std::string> bc;

  // Force coefficient references (wing.h5 /planform when given and these are not).
  std::optional<double> ref_area, ref_chord;
  std::vector<double> moment_ref;  ///< x y z (m); default: quarter root chord on the root LE
};

}  // namespace del::flowrun
