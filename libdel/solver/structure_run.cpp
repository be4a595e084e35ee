#include "libdel/solver/structure_run.hpp"

#include <atomic>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/io/history_writer.hpp"
#include "libdel/io/schemas.hpp"
#include "libdel/structure/corotational/dynamics.hpp"
#include "libdel/structure/corotational/mass.hpp"
#include "libdel/structure/corotational/static_path.hpp"
#include "libdel/structure/mode_table.hpp"
#include "libdel/structure/modes_file.hpp"
#include "libdel/solver/stop_request.hpp"
#include "libdel/solver/wing_plate.hpp"

namespace del::solver {

StructureRunSummary run_structure_only(const StructureRunOptions& o, const io::Provenance& provenance, const Log& log) {
  DEL_REQUIRE(o.kick_velocity >= 0 && std::isfinite(o.kick_velocity),
              "--kick-velocity " << o.kick_velocity << " must be >= 0 (m/s)");
  DEL_REQUIRE(o.tip_load >= 0 && std::isfinite(o.tip_load), "--tip-load " << o.tip_load << " must be >= 0 (N)");
  DEL_REQUIRE(!o.duration || (std::isfinite(*o.duration) && *o.duration > 0), "--duration must be > 0 s");
  DEL_REQUIRE(std::isfinite(o.cycles) && o.cycles > 0, "--cycles must be > 0");
  DEL_REQUIRE(o.safety > 0 && o.safety <= 1, "--safety " << o.safety << " outside (0, 1]");
  DEL_REQUIRE(o.rotary_scaling >= 1 && o.in_plane_scaling >= 1, "mass scaling factors must be >= 1");
  DEL_REQUIRE(o.in_plane_selective >= 0 && std::isfinite(o.in_plane_selective),
              "selective in-plane mass " << o.in_plane_selective << " must be >= 0");
  DEL_REQUIRE(o.state_every >= 1, "--state-every must be >= 1");
  DEL_REQUIRE(!o.dt || (std::isfinite(*o.dt) && *o.dt > 0), "--dt must be > 0 s");

  const io::InputFile wing(o.wing, io::schema::wing);
  const io::InputFile modes_file(o.modes, io::schema::modes);
  modes_file.require_made_from("wing", wing);
  const structure::Plate plate = structure::read_plate(wing);
  const auto& mesh = plate.mesh;
  const structure::ModeTable modes = structure::read_mode_table(modes_file, mesh.n_nodes());
  const double f1 = modes.first_bending_hz();
  const double root_chord = wing.root().open_group("planform").attr_double("root_chord");

  const TipChord tip = read_tip_chord(wing, mesh);

  ExplicitPlate plate_run(plate, o);
  const auto& model = plate_run.model();
  auto& dyn = plate_run.dynamics();
  const auto& limits = plate_run.limits();
  const auto physical = corotational::highest_frequencies(structure::assemble_stiffness(mesh, plate.material),
                                                          structure::assemble_mass(mesh, plate.material), dyn.dofs());
  const double dt_stable = plate_run.stable_step();
  {
    std::ostringstream os;
    os << "plate " << mesh.n_nodes() << " nodes, " << mesh.n_tris() << " triangles; highest frequencies: physical "
       << physical.in_plane << " (in-plane), " << physical.out_of_plane << " (out-of-plane) rad/s -> stable step "
       << corotational::stable_step(physical.max(), o.safety) << " s; with rotary x" << o.rotary_scaling
       << ", in-plane x" << o.in_plane_scaling << ", selective in-plane " << o.in_plane_selective << ": "
       << limits.in_plane << ", " << limits.out_of_plane << " rad/s -> " << dt_stable << " s";
    log.note(os.str());
  }
  DEL_REQUIRE(!o.dt || *o.dt <= dt_stable,
              "--dt " << *o.dt << " s exceeds the stable step " << dt_stable << " s of this plate");
  const double dt = o.dt.value_or(dt_stable);
  const double duration = o.duration.value_or(o.cycles / f1);
  DEL_REQUIRE(std::isfinite(duration) && duration > 0, "duration undefined: no first-bending frequency in " << o.modes);

  // Start: a kick in one mode, or the static equilibrium under a tip load.
  corotational::PlateState s = dyn.rest();
  if (o.tip_load > 0) {
    const corotational::StaticLoad load = [&](const Eigen::VectorXd&, Eigen::VectorXd& f) {
      f.setZero(mesh.n_dofs());
      f(5 * tip.le + 2) = f(5 * tip.te + 2) = 0.5 * o.tip_load;
    };
    std::vector<double> factors;
    for (int k = 1; k <= 10; ++k) factors.push_back(0.1 * k);
    s.q = corotational::static_path(model, load, factors).back().q;
    log.note("static start under a tip load of " + std::to_string(o.tip_load) + " N: tip w " +
             std::to_string(s.q(5 * tip.le + 2)) + " m (LE), " + std::to_string(s.q(5 * tip.te + 2)) + " m (TE)");
  } else {
    const std::size_t k = structure::find_mode(modes, o.kick_mode, "--kick-mode", o.modes);
    s.v = mode_kick(modes, k, mesh, o.kick_velocity, o.modes);
    log.note(kick_note(modes, k, o.kick_velocity));
  }

  std::filesystem::create_directories(o.run_dir);
  const std::string path = (std::filesystem::path(o.run_dir) / "history.h5").string();
  io::HistoryLayout layout;
  layout.columns = {"time",          "step",         "dt",       "tip_le_u",   "tip_le_v",  "tip_le_w",
                    "tip_te_u",      "tip_te_v",     "tip_te_w", "tip_plunge", "tip_pitch", "kinetic_energy",
                    "strain_energy", "external_work"};
  layout.n_dof = static_cast<std::size_t>(mesh.n_dofs());
  layout.dof_per_node = structure::n_dof_per_node;
  layout.root_chord = root_chord;
  layout.first_bending_hz = f1;
  // In an optional so it is closed (HDF5 file lock released) when the run returns.
  std::optional<io::HistoryWriter> history;
  history.emplace(path, layout, provenance,
                  std::vector<std::pair<std::string, const io::InputFile*>>{{"wing", &wing}, {"modes", &modes_file}});

  corotational::Energies e;
  e.kinetic = dyn.kinetic_energy(s.v);
  e.strain = model.strain_energy(s.q);
  const double e0 = e.kinetic + e.strain;
  StructureRunSummary sum;
  sum.dt = dt;
  auto record = [&](long step) {
    const TipMotion m = tip_motion(mesh, tip, s.q);
    const double row[] = {s.time,   static_cast<double>(step),
                          dt,       m.le(0),
                          m.le(1),  m.le(2),
                          m.te(0),  m.te(1),
                          m.te(2),  m.plunge,
                          m.pitch,  e.kinetic,
                          e.strain, e.external_work};
    history->add_series(row);
    if (step % o.state_every == 0)
      history->add_state(s.time, std::span<const double>(s.q.data(), static_cast<std::size_t>(s.q.size())),
                         std::span<const double>(s.v.data(), static_cast<std::size_t>(s.v.size())));
    if (e0 > 0)
      sum.energy_drift = std::max(sum.energy_drift, std::abs((e.kinetic + e.strain - e.external_work) / e0 - 1));
  };

  const long n_steps = static_cast<long>(std::ceil(duration / dt - 1e-9));
  const StopOnSignal guard;
  Progress progress(log, "structure-only steps", n_steps);
  const Timer timer;
  record(0);
  long step = 0;
  for (; step < n_steps; ++step) {
    if (guard.received()) {
      sum.stopped = true;
      break;
    }
    dyn.step(s, dt, {}, e);
    DEL_CHECK(std::isfinite(e.kinetic) && std::isfinite(e.strain),
              "the plate diverged at t = " << s.time << " s (step " << step + 1 << ")");
    record(step + 1);
    progress.update(step + 1);
  }
  progress.finish();
  history.reset();  // flushes and closes
  sum.steps = step;
  sum.end_time = s.time;
  sum.seconds_per_step = step > 0 ? timer.seconds() / static_cast<double>(step) : 0;

  return sum;
}

}  // namespace del::solver
