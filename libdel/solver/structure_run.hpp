#pragma once
// `delrun --structure-only`: the wing plate without air. Reads wing.h5 (the plate) and
// modes.h5 (the kick shape, first-bending frequency), starts from a velocity kick in one mode or
// from the static equilibrium under a tip load, integrates the nonlinear corotational plate with
// the explicit five-stage scheme, and writes history.h5 (docs/history.md) in the run folder
// (the program draws response.png from it).
#include <optional>
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"

namespace del::solver {

struct StructureRunOptions {
  std::string wing, modes, run_dir;
  std::string kick_mode = "1";  ///< 1-based mode index or label ("1B", "1T", ...)
  double kick_velocity = 0.1;   ///< peak |w_dot| of the kicked shape (m/s)
  double tip_load = 0;  ///< > 0: start from rest at the static equilibrium under this tip load (N, +z, shared LE/TE)
  std::optional<double> duration;  ///< s (not given: `cycles`)
  double cycles = 10;              ///< duration in first-bending periods (when no duration is given)
  std::optional<double> dt;        ///< s (not given: the stable step)
  double safety = 0.9;             ///< fraction of the five-stage stability bound omega dt = 4
  double rotary_scaling = 6;       ///< stable-step remedy: rotary-inertia factor
  double in_plane_scaling = 1;     ///< optional: in-plane mass factor (distorts large amplitudes; README)
  /// Stable-step remedy: selective in-plane mass beta (corotational/mass.hpp; 0 = off). 2.5 puts
  /// the membrane limit below the rotary-scaled thickness-shear one (step x2.3 on the FX-35)
  /// and moves the 1B frequency at a 0.11 m tip amplitude by -0.15 % (docs/structure-method.md).
  double in_plane_selective = 2.5;
  long state_every = 20;  ///< steps between /state samples
};

struct StructureRunSummary {
  long steps = 0;
  double dt = 0, end_time = 0, seconds_per_step = 0, energy_drift = 0;
  bool stopped = false;
};

/// Runs the case; SIGINT/SIGTERM stop it at the end of the current step with the history flushed
/// (the caller then exits with Exit::stopped). Bad input fails with Exit::bad_input.
StructureRunSummary run_structure_only(const StructureRunOptions& options, const io::Provenance& provenance,
                                       const Log& log);

}  // namespace del::solver
