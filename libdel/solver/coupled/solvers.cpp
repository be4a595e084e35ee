// Phase 2 of the coupled run: the solvers. The flow solver on the whole mesh (one rank), and
// unless the wing is rigid the plate at its stable step, the wing interface and the mesh motion;
// the coupled system steps them together. A partitioned mesh changes this phase only.
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/motion/node_roles.hpp"
#include "libdel/solver/coupled/coupled_run_phases.hpp"

namespace del::coupled {

void CoupledRun::build_solvers() {
  const auto& c = in_.conditions;
  flow_.emplace(fluid::build_edge_topology(in_.mesh.x, in_.mesh.tets, in_.mesh.faces), c.free_stream(), c.numerics,
                comm_, comm_);
  flow_->set_mesh(in_.mesh.x);
  if (o_.time_scheme == TimeScheme::dual) {
    build_dual();  // dual_solvers.cpp
    return;
  }
  const auto& plate_mesh = in_.plate.mesh;
  CoupledSystem::Parts parts;
  if (!o_.rigid) {
    plate_.emplace(in_.plate, so_);
    plate_dt_ = plate_->stable_step();
    wing_.emplace(plate_mesh, in_.coupling);
    const auto roles = motion::roles_from_tags(in_.node_tags);
    motion::SpringOptions sp;
    sp.sweeps = o_.spring_sweeps;
    sp.tolerance = o_.spring_tolerance;
    sp.stiffness_exponent = o_.spring_exponent;
    mesh_motion_.emplace(in_.mesh.x, flow_->topology().edge, in_.mesh.tets, roles, sp);
    parts = {&plate_mesh, &plate_->dynamics(), &*wing_, &*mesh_motion_};
    const auto& lim = plate_->limits();
    std::ostringstream os;
    os << "plate " << plate_mesh.n_nodes() << " nodes: highest frequencies " << lim.in_plane << " (in-plane), "
       << lim.out_of_plane << " (out-of-plane) rad/s -> stable step " << plate_dt_ << " s";
    log_.note(os.str());
  }
  sys_ = std::make_unique<ExplicitStepper>(*flow_, parts, c.gamma, o_.mesh_update);
  if (c.dt > 0)
    DEL_REQUIRE(c.dt <= plate_dt_, "--dt " << c.dt << " s exceeds the plate's stable step " << plate_dt_ << " s");
}

}  // namespace del::coupled
