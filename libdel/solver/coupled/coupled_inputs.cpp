#include "libdel/solver/coupled/coupled_inputs.hpp"

#include <cmath>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/fluid/gas.hpp"
#include "libdel/io/schemas.hpp"

namespace del::coupled {
namespace {

void check_options(const CoupledRunOptions& o, const solver::StructureRunOptions& so) {
  auto finite = [](double v) { return std::isfinite(v); };
  DEL_REQUIRE(!o.duration || (finite(*o.duration) && *o.duration > 0),
              "--duration " << o.duration.value_or(0) << " must be > 0 s");
  DEL_REQUIRE(finite(o.cycles) && o.cycles > 0 && o.cycles <= 1e6, "--cycles " << o.cycles << " must be in (0, 1e6]");
  DEL_REQUIRE(o.max_steps >= 0, "--max-steps " << o.max_steps << " must be >= 0");
  DEL_REQUIRE(o.checkpoint_every >= 0, "--checkpoint-every " << o.checkpoint_every << " must be >= 0 steps");
  DEL_REQUIRE(finite(o.checkpoint_minutes) && o.checkpoint_minutes >= 0,
              "--checkpoint-minutes " << o.checkpoint_minutes << " must be >= 0");
  DEL_REQUIRE(o.keep_checkpoints >= 1 && o.keep_checkpoints <= 1000,
              "--keep-checkpoints " << o.keep_checkpoints << " must be in 1..1000");
  DEL_REQUIRE(finite(o.status_seconds) && o.status_seconds > 0,
              "--status-seconds " << o.status_seconds << " must be > 0");
  DEL_REQUIRE(finite(o.snapshots_per_cycle) && o.snapshots_per_cycle >= 0 && o.snapshots_per_cycle <= 1000,
              "--snapshots-per-cycle " << o.snapshots_per_cycle << " must be in [0, 1000]");
  DEL_REQUIRE(o.state_every >= 0, "--state-every " << o.state_every << " must be >= 1 (0: the time scheme's own)");
  DEL_REQUIRE(finite(o.max_wall) && o.max_wall >= 0, "--max-wall " << o.max_wall << " must be >= 0 s");
  DEL_REQUIRE(o.spring_sweeps >= 1 && o.spring_sweeps <= 1000,
              "--spring-sweeps " << o.spring_sweeps << " must be in 1..1000");
  DEL_REQUIRE(finite(o.spring_tolerance) && o.spring_tolerance >= 0 && o.spring_tolerance < 1,
              "--spring-tolerance " << o.spring_tolerance << " must be in [0, 1)");
  DEL_REQUIRE(finite(o.spring_exponent) && o.spring_exponent >= 0.5 && o.spring_exponent <= 4,
              "--spring-exponent " << o.spring_exponent << " must be in [0.5, 4]");
  DEL_REQUIRE(o.blend_exponent >= 2 && o.blend_exponent <= 8,
              "--blend-exponent " << o.blend_exponent << " must be an integer in 2..8");
  DEL_REQUIRE(finite(o.blend_tolerance) && o.blend_tolerance >= 0 && o.blend_tolerance <= 1,
              "--blend-tolerance " << o.blend_tolerance << " must be in [0, 1]");
  DEL_REQUIRE(finite(o.dual.plate_rho_inf) && o.dual.plate_rho_inf >= 0 && o.dual.plate_rho_inf <= 1,
              "--plate-rho-inf " << o.dual.plate_rho_inf << " must be in [0, 1]");
  DEL_REQUIRE(finite(o.steady_drop) && o.steady_drop > 0 && o.steady_drop < 1,
              "--steady-drop " << o.steady_drop << " must be in (0, 1)");
  DEL_REQUIRE(o.steady_max_steps >= 1, "--steady-max-steps " << o.steady_max_steps << " must be >= 1");
  DEL_REQUIRE(finite(so.kick_velocity) && so.kick_velocity >= 0 && so.kick_velocity <= 100,
              "--kick-velocity " << so.kick_velocity << " must be in [0, 100] m/s");
  DEL_REQUIRE(finite(so.safety) && so.safety > 0 && so.safety <= 1, "--safety " << so.safety << " outside (0, 1]");
  DEL_REQUIRE(
      so.rotary_scaling >= 1 && so.rotary_scaling <= 100 && so.in_plane_scaling >= 1 && so.in_plane_scaling <= 100,
      "mass scaling factors must be in [1, 100] (--rotary-scaling " << so.rotary_scaling << ", --in-plane-scaling "
                                                                    << so.in_plane_scaling << ")");
  DEL_REQUIRE(std::isfinite(so.in_plane_selective) && so.in_plane_selective >= 0 && so.in_plane_selective <= 100,
              "--selective-mass " << so.in_plane_selective << " must be in [0, 100]");
  DEL_REQUIRE(so.tip_load == 0, "--tip-load is a start of the structure-only run; a coupled run starts from a kick");
}

// The wing-surface nodes must be the first mesh nodes, in wing.h5 order (docs/mesh.md).
void check_wing_nodes(const CoupledInputs& in) {
  const Points3& s = in.coupling.surface.nodes;
  const Points3& x = in.mesh.x;
  DEL_REQUIRE(x.rows() >= s.rows(), in.mesh_file->path() << " has " << x.rows() << " nodes, fewer than the " << s.rows()
                                                         << " wing-surface nodes of " << in.wing_file->path());
  double worst = 0;
  Index at = 0;
  for (Index i = 0; i < s.rows(); ++i) {
    const double d = (x.row(i) - s.row(i)).norm();
    if (d > worst) {
      worst = d;
      at = i;
    }
  }
  const double tol = 1e-9 * std::max(in.root_chord, 1e-3);
  DEL_REQUIRE(worst <= tol, in.mesh_file->path()
                                << ": node " << at << " is " << worst << " m from wing-surface node " << at << " of "
                                << in.wing_file->path() << " (at " << s(at, 0) << ", " << s(at, 1) << ", " << s(at, 2)
                                << "); the wing nodes must come first, in wing.h5 order");
  for (Index i = 0; i < s.rows(); ++i)
    DEL_REQUIRE(in.node_tags[static_cast<std::size_t>(i)] & 1,
                in.mesh_file->path() << ": wing-surface node " << i << " carries no wing tag (1) in /node_tags");
}

std::string fingerprint(const CoupledInputs& in, const CoupledRunOptions& o, const solver::StructureRunOptions& so) {
  std::ostringstream os;
  os.precision(17);
  os << "mesh " << in.mesh_file->uuid() << "\nwing " << in.wing_file->uuid() << "\nmodes " << in.modes_file->uuid()
     << "\nrigid " << o.rigid << "\nkick_mode " << in.kick_mode << "\nkick_velocity " << so.kick_velocity
     << "\nrotary_scaling " << so.rotary_scaling << "\nin_plane_scaling " << so.in_plane_scaling
     << "\nin_plane_selective " << so.in_plane_selective << "\nsafety " << so.safety << "\nspring_sweeps "
     << o.spring_sweeps << "\nspring_tolerance " << o.spring_tolerance << "\nstate_every " << state_every_of(o)
     << "\nsnapshots_per_cycle " << o.snapshots_per_cycle << "\n"
     << in.conditions.to_toml();
  // Appended only for the per-step mode, so that stage-mode run folders of earlier versions resume.
  if (o.mesh_update == MeshUpdate::step) os << "mesh_update step\n";
  if (o.spring_exponent != 1) os << "spring_exponent " << o.spring_exponent << "\n";
  // Appended only for the blend, so that spring-motion run folders of earlier versions resume
  // (with --mesh-motion springs); the tolerance only when the sums are hierarchical, so that
  // folders of the exact blend resume with --blend-tolerance 0.
  if (o.mesh_motion == motion::MotionMethod::blend) {
    os << "mesh_motion blend\nblend_exponent " << o.blend_exponent << "\n";
    if (o.blend_tolerance > 0) os << "blend_tolerance " << o.blend_tolerance << "\n";
  }
  if (o.time_scheme == TimeScheme::dual) {  // appended only for the dual scheme (explicit folders resume)
    const auto& d = o.dual;
    os << "time_scheme dual\nsteps_per_cycle " << d.steps_per_cycle << "\ninner_drop " << d.inner_drop << "\ninner_max "
       << d.inner_max << "\ncouple_every " << d.couple_every << "\npseudo_cfl " << d.pseudo_cfl << "\nsmoothing "
       << d.smoothing << "\nremedies " << d.remedies << "\n";
    // Appended only when the plate rule damps (folders of the average-acceleration rule resume).
    if (d.plate_rho_inf != 1) os << "plate_rho_inf " << d.plate_rho_inf << "\n";
    if (d.pseudo_solver != "rk5")  // appended only when not the smoother (earlier dual folders resume)
      os << "pseudo_solver " << d.pseudo_solver << "\nlusgs_sweeps " << d.lusgs_sweeps << "\nlusgs_omega "
         << d.lusgs_omega << "\n";
    if (d.pseudo_solver == "newton-krylov")
      os << "krylov_dim " << d.krylov_dim << "\nkrylov_restarts " << d.krylov_restarts << "\nkrylov_tol "
         << d.krylov_tol << "\nfrozen_switch " << d.frozen_switch << "\n";
  }
  return os.str();
}

}  // namespace

CoupledInputs read_coupled_inputs(const CoupledRunOptions& o, const flowrun::FlowRunOptions& fo,
                                  const solver::StructureRunOptions& so) {
  check_options(o, so);
  DEL_REQUIRE(!o.run_dir.empty(), "no run folder given (-o)");
  flowrun::FlowRunOptions ta = fo;
  ta.steady = false;
  // The run's length is the coupled options' (--duration, --cycles, --max-steps): fixed
  // placeholders here keep the resolved conditions (and so the resume fingerprint) independent
  // of it, so a finished run can be extended with --resume.
  ta.duration = 1.0;
  ta.max_steps = 1;
  CoupledInputs in;
  in.conditions = flowrun::resolve_conditions(ta);
  in.mesh_file = std::make_unique<io::InputFile>(o.mesh, io::schema::mesh);
  in.wing_file = std::make_unique<io::InputFile>(o.wing, io::schema::wing);
  in.modes_file = std::make_unique<io::InputFile>(o.modes, io::schema::modes);
  in.mesh_file->require_made_from("wing", *in.wing_file);
  in.modes_file->require_made_from("wing", *in.wing_file);

  in.mesh = flowrun::read_flow_mesh(*in.mesh_file, in.conditions);
  in.reference = flowrun::resolve_reference(in.conditions, fo.moment_ref, in.wing_file.get());
  in.node_tags = in.mesh_file->root().read<std::int32_t>("node_tags", {static_cast<std::uint64_t>(in.mesh.x.rows())});
  in.plate = structure::read_plate(*in.wing_file);
  in.coupling = coupling::read_wing_coupling(*in.wing_file);
  in.root_chord = in.wing_file->root().open_group("planform").attr_double("root_chord");
  in.tip = solver::read_tip_chord(*in.wing_file, in.plate.mesh);
  const Index np = in.plate.mesh.n_nodes();
  check_wing_nodes(in);

  in.modes = structure::read_mode_table(*in.modes_file, np);
  in.first_bending_hz = in.modes.first_bending_hz();
  DEL_REQUIRE(in.first_bending_hz > 0, o.modes << ": no first-bending frequency");
  in.kick_mode = structure::find_mode(in.modes, so.kick_mode, "--kick-mode", o.modes);
  in.fingerprint = fingerprint(in, o, so);
  return in;
}

fluid::State read_start_flow(const std::string& path, const CoupledInputs& in) {
  const Index n = static_cast<Index>(in.mesh.x.rows());
  flowrun::RestartState r = flowrun::read_restart(path, *in.mesh_file, n);
  const io::InputFile f(path, io::schema::flow);
  const auto& c = in.conditions;
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); };
  const double mach = f.root().attr_double("mach"), a = f.root().attr_double("speed_of_sound"),
               gamma = f.root().attr_double("gamma"), alpha = f.root().attr_double("alpha_deg"),
               rho = f.root().attr_double("density");
  DEL_REQUIRE(same(mach, c.mach) && same(gamma, c.gamma) && std::abs(alpha - c.alpha_deg) <= 1e-12 && a > 0 && rho > 0,
              "--start-flow " << path << " is a flow at Mach " << mach << ", gamma " << gamma << ", alpha " << alpha
                              << " deg; this run is at Mach " << c.mach << ", gamma " << c.gamma << ", alpha "
                              << c.alpha_deg
                              << " deg. A steady flow is reused across densities and speeds of sound only (an exact "
                                 "rescaling of W at the same Mach number); other changes need their own steady run");
  // Same Mach number: the flow at another density and speed of sound is the same flow rescaled.
  if (rho != c.density || a != c.speed_of_sound) fluid::rescale_similar(r.w, c.density / rho, c.speed_of_sound / a);
  return std::move(r.w);
}

}  // namespace del::coupled
