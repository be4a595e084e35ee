#pragma once
// The resolved, range-checked conditions of a flow run: command line over --conditions TOML file
// over the defaults below. Every value is checked before any work starts (exit 3 naming it).
//
// TOML keys (all optional): mach, density, speed_of_sound, temperature, gas, gamma, alpha, cfl,
// k2, k4, mass_sweeps, residual_drop, max_steps, duration, dt, ref_area, ref_chord, and a table
// [bc] of tag = "kind" (e.g. `[bc]` / `7 = "far_field"`).
#include <map>
#include <set>
#include <string>

#include <Eigen/Core>

#include "libdel/fluid/edge_topology.hpp"
#include "libdel/fluid/flow_options.hpp"
#include "libdel/fluid/gas.hpp"
#include "libdel/solver/flow/flow_run_options.hpp"

namespace del::flowrun {

/// Gas constants of the named gases. Air: gamma 1.4, R 287.05 J/(kg K) (ISA). R-134a (the heavy
/// test gas of the NASA Langley TDT): R = 8.31446 / 0.102032 kg/mol = 81.49 J/(kg K); gamma 1.13
/// is a representative value near tunnel conditions (an approximation: give --gamma to change).
struct GasModel {
  const char* name;
  double gamma, r_gas;
};
inline constexpr GasModel known_gases[] = {{"air", 1.4, 287.05}, {"r134a", 1.13, 81.49}};

/// Measured stability limits of the CFL number (docs/flow-method.md, "Stability of the
/// defaults"): the consistent mass with Jacobi sweeps is stable to 1.3 on an open box (0.8 on a
/// 2-cell tube); the lumped mass (and local steps, which use it) to 1.6-2.0.
inline constexpr double cfl_max_consistent = 1.3;
inline constexpr double cfl_max_lumped = 2.0;

struct FlowConditions {
  bool steady = false;
  double mach = 0, density = 0, speed_of_sound = 0, gamma = 1.4, alpha_deg = 0;
  std::string gas = "air";
  fluid::FlowOptions numerics;
  double residual_drop = 1e-5;
  long max_steps = 0;
  double duration = 0;                    ///< 0: by max_steps
  double dt = 0;                          ///< 0: stable step
  std::map<int, fluid::BoundaryKind> bc;  ///< kind per tag (defaults plus overrides)
  std::set<int> bc_given;                 ///< tags named by --bc or the file (must exist in the mesh)
  double ref_area = 0, ref_chord = 0;     ///< 0: not given (wing.h5 or error)

  [[nodiscard]] fluid::FreeStream free_stream() const;
  [[nodiscard]] double pressure() const { return density * speed_of_sound * speed_of_sound / gamma; }
  [[nodiscard]] double dynamic_pressure() const;
  /// The resolved conditions as TOML text (written into flow.h5's config).
  [[nodiscard]] std::string to_toml() const;
};

/// Resolves and checks every condition (exit 3 naming the option or key at fault).
[[nodiscard]] FlowConditions resolve_conditions(const FlowRunOptions& options);

[[nodiscard]] const char* kind_name(fluid::BoundaryKind kind);
/// Parses a kind name (exit 3 with a suggestion when unknown; `what` names the source).
[[nodiscard]] fluid::BoundaryKind parse_kind(const std::string& name, const std::string& what);

}  // namespace del::flowrun
