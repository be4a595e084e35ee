#pragma once
// flow.h5 (schema del.flow/1, docs/run-folder.md): the flow state of a run folder, restartable,
// with the wing's surface pressure coefficient, and its XDMF companion flow.xdmf for ParaView.
#include <span>
#include <string>

#include "libdel/fluid/flow_solver.hpp"
#include "libdel/io/product.hpp"
#include "libdel/solver/flow/conditions.hpp"
#include "libdel/solver/flow/flow_mesh.hpp"

namespace del::flowrun {

/// Where a run stands (the attributes of flow.h5 that a restart continues from).
struct RunPoint {
  double time = 0;            ///< s (steady: 0)
  long step = 0;              ///< steps done since the first run's start
  double residual = 0;        ///< last density residual RMS (kg/(m^3 s))
  double residual_first = 0;  ///< the first step's (the steady drop's reference)
  long history_rows = 0;      ///< rows of history.h5 that belong to this state
  std::string status;         ///< converged | step-limit | end-time | diverged | running
};

struct Coefficients {
  double cl = 0, cd = 0, cm = 0;
};

/// Lift, drag, pitching moment of the moving-wall faces: CL along (-sin a, 0, cos a), CD along
/// (cos a, 0, sin a) (a the angle of attack), CM = M_y / (q S c) (nose up positive).
[[nodiscard]] Coefficients wing_coefficients(const fluid::FlowSolver& s, const fluid::State& w, const FlowConditions& c,
                                             const Reference& ref);
/// The same on a mesh at positions x (the coupled run's current mesh, whatever solver moved it).
[[nodiscard]] Coefficients wing_coefficients(const fluid::EdgeTopology& topo, const Points3& x, const fluid::State& w,
                                             const FlowConditions& c, const Reference& ref,
                                             const par::Reduction& reduce);

/// Writes <path> (atomically) and <path without .h5>.xdmf. `residual_rho` (n values or empty):
/// the last density residual per node divided by its lumped mass (where a run does not converge).
void write_flow_file(const std::string& path, const io::Provenance& prov, const io::InputFile& mesh,
                     const io::InputFile* wing, const FlowMesh& m, const fluid::State& w, const FlowConditions& c,
                     const Reference& ref, const RunPoint& at, const Coefficients& coef,
                     std::span<const double> residual_rho = {});

struct RestartState {
  fluid::State w;
  RunPoint at;
  std::string mode;  ///< steady | time-accurate
};

/// Reads a flow.h5 to continue from: it must be made from `mesh` (uuid) and have its node count.
[[nodiscard]] RestartState read_restart(const std::string& path, const io::InputFile& mesh, Index n_nodes);

}  // namespace del::flowrun
