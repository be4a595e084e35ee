#pragma once
// The inputs of a coupled run, read and checked before anything is written (exit 3 naming the
// file, option or value at fault): mesh.h5, wing.h5, modes.h5 and their lineage, the flow
// conditions, the plate, the coupling data, the wing nodes of the mesh against wing.h5, the
// start flow (and whether it can be reused at this density), the kick.
#include <memory>
#include <optional>
#include <string>

#include "libdel/coupling/wing_reader.hpp"
#include "libdel/io/product.hpp"
#include "libdel/solver/coupled/coupled_options.hpp"
#include "libdel/solver/flow/conditions.hpp"
#include "libdel/solver/flow/flow_file.hpp"
#include "libdel/solver/flow/flow_mesh.hpp"
#include "libdel/solver/wing_plate.hpp"
#include "libdel/structure/mode_table.hpp"
#include "libdel/structure/modes_file.hpp"

namespace del::coupled {

struct CoupledInputs {
  std::unique_ptr<io::InputFile> mesh_file, wing_file, modes_file;
  flowrun::FlowConditions conditions;  ///< time-accurate conditions of the run
  flowrun::FlowMesh mesh;
  flowrun::Reference reference;
  std::vector<std::int32_t> node_tags;
  structure::Plate plate;
  coupling::WingCouplingData coupling;
  structure::ModeTable modes;
  double first_bending_hz = 0, root_chord = 0;
  solver::TipChord tip;  ///< the tip chord's plate nodes (the tip response of history.h5)
  std::size_t kick_mode = 0;
  std::string fingerprint;  ///< the settings a resume must match
};

/// Reads and checks everything (no file is written).
CoupledInputs read_coupled_inputs(const CoupledRunOptions& o, const flowrun::FlowRunOptions& flow,
                                  const solver::StructureRunOptions& structure);

/// The steady start flow of `path` (a flow.h5 of this mesh), rescaled to the run's density. The
/// Euler equations are homogeneous of degree one in W = (rho, rho u, E) at fixed velocity: the
/// flow at density s rho is exactly s W, Mach number and velocities unchanged (the pressure
/// switch of the dissipation is a ratio of pressures, also invariant). So one steady flow serves
/// every density at the same Mach number, speed of sound, gamma and incidence; a change of any
/// of those is refused (exit 3) with the values.
fluid::State read_start_flow(const std::string& path, const CoupledInputs& in);

}  // namespace del::coupled
