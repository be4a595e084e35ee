// Phase 2 of the coupled run for --time-scheme dual: the dual time-stepping flow on this rank's
// slab (the whole mesh on one rank) and, unless the wing is rigid, the implicit plate (physical
// mass unless the remedies are asked for), the wing interface and the mesh motion (whole on every
// rank); the physical step from --dt or --steps-per-cycle, rounded so that a whole number of equal
// steps (BDF2 needs them equal) ends on the end time.
#include <cmath>
#include <optional>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/motion/node_roles.hpp"
#include "libdel/solver/coupled/coupled_run_phases.hpp"
#include "libdel/structure/corotational/mass.hpp"

namespace del::coupled {

void CoupledRun::build_dual(const RankLayout& layout) {
  const auto& c = in_.conditions;
  const auto& d = o_.dual;
  const bool partitioned = world_.size() > 1;
  DEL_REQUIRE(d.steps_per_cycle >= 4 && d.steps_per_cycle <= 1e6,
              "--steps-per-cycle " << d.steps_per_cycle << " is outside [4, 1e6]");
  const double period = 1.0 / in_.first_bending_hz;
  const double end_time = o_.duration ? *o_.duration : o_.cycles * period;
  const double target = c.dt > 0 ? c.dt : period / d.steps_per_cycle;
  const double n_steps = std::max(1.0, std::round(end_time / target));
  const double dt = end_time / n_steps;
  DEL_REQUIRE(d.pseudo_solver == "rk5" || d.pseudo_solver == "lusgs" || d.pseudo_solver == "newton-krylov",
              "--pseudo-solver '" << d.pseudo_solver << "': give 'rk5', 'lusgs' or 'newton-krylov'");
  // The LU-SGS sweeps (also the Newton-Krylov preconditioner) are Gauss-Seidel in node order across
  // the whole mesh: a slab cannot sweep its part without its neighbours' updated values, so on
  // several ranks only rk5 runs.
  DEL_REQUIRE(!partitioned || d.pseudo_solver == "rk5",
              "--pseudo-solver " << d.pseudo_solver << " runs on one rank (started on " << world_.size()
                                 << " ranks): its Gauss-Seidel sweeps follow the whole mesh's node order; "
                                 << "run it without mpirun, or use --pseudo-solver rk5 on several ranks");
  fluid::DualOptions fd;
  fd.pseudo = d.pseudo_solver == "lusgs"           ? fluid::PseudoSolver::lusgs
              : d.pseudo_solver == "newton-krylov" ? fluid::PseudoSolver::newton_krylov
                                                   : fluid::PseudoSolver::rk5;
  fd.krylov_dim = d.krylov_dim;
  fd.krylov_restarts = d.krylov_restarts;
  fd.krylov_tol = d.krylov_tol;
  fd.frozen_switch = d.frozen_switch;
  fd.lusgs_sweeps = d.lusgs_sweeps;
  fd.lusgs_omega = d.lusgs_omega;
  fd.cfl = d.pseudo_cfl;
  fd.smoothing = d.smoothing;
  fd.inner_drop = d.inner_drop;
  fd.inner_max = d.inner_max;
  dual_flow_.emplace(flow_->topology(), c.free_stream(), c.numerics, fd, *dom_->halo, dom_->reduction());
  DualSystem::Parts parts;
  std::ostringstream os;
  os << "dual time stepping: dt = " << dt << " s (" << period / dt << " steps per first-bending cycle), inner drop "
     << d.inner_drop << " or at most " << d.inner_max << " iterations, pseudo CFL " << d.pseudo_cfl
     << (fd.pseudo == fluid::PseudoSolver::lusgs           ? ", LU-SGS pseudo solver"
         : fd.pseudo == fluid::PseudoSolver::newton_krylov ? ", Newton-Krylov pseudo solver"
                                                           : ", five-stage pseudo smoother");
  if (fd.pseudo == fluid::PseudoSolver::lusgs) os << " (" << d.lusgs_sweeps << " symmetric passes)";
  if (fd.pseudo == fluid::PseudoSolver::newton_krylov)
    os << " (FGMRES " << d.krylov_dim << " vectors, " << d.krylov_restarts << " restarts, linear drop " << d.krylov_tol
       << ", LU-SGS preconditioner with " << d.lusgs_sweeps << " symmetric passes, "
       << (d.frozen_switch ? "frozen" : "live") << " pressure switch)";
  if (d.smoothing > 0) os << " with residual smoothing " << d.smoothing;
  if (!o_.rigid) {
    const auto& plate_mesh = in_.plate.mesh;
    dual_model_.emplace(plate_mesh, in_.plate.material);
    const structure::SparseMatrix mass =
        d.remedies ? corotational::scaled_mass(plate_mesh, in_.plate.material,
                                               {so_.rotary_scaling, so_.in_plane_scaling, so_.in_plane_selective})
                   : structure::assemble_mass(plate_mesh, in_.plate.material);
    corotational::ImplicitOptions io;
    io.tolerance = 1e-8;  // above the round-off floor of the corotational force at flutter amplitudes
    io.rho_inf = d.plate_rho_inf;
    implicit_.emplace(*dual_model_, mass, io);
    wing_.emplace(plate_mesh, in_.coupling);
    const auto roles = motion::roles_from_tags(in_.node_tags);
    const motion::SpringOptions sp = spring_options();
    // The springs on the whole mesh's edges (the serial ones, in the serial order).
    std::optional<fluid::EdgeTopology> whole;
    if (partitioned) whole.emplace(fluid::build_edge_topology(in_.mesh.x, in_.mesh.tets, in_.mesh.faces));
    mesh_motion_.emplace(in_.mesh.x, partitioned ? whole->edge : flow_->topology().edge, in_.mesh.tets, roles, sp);
    parts = {&plate_mesh, &*implicit_, &*wing_, &*mesh_motion_};
    os << "; plate " << plate_mesh.n_nodes() << " nodes, ";
    if (d.plate_rho_inf == 1)
      os << "Newmark average acceleration, ";
    else
      os << "generalized-alpha with spectral radius " << d.plate_rho_inf << ", ";
    os << (d.remedies ? "mass with the explicit run's remedies" : "physical mass") << "; plate and mesh every "
       << d.couple_every << " pseudo iterations";
  }
  if (world_.root()) log_.note(os.str());
  sys_ = std::make_unique<DualSystem>(*dual_flow_, parts, c.gamma, dt, d.couple_every, layout);
}

}  // namespace del::coupled
