#include "libdel/solver/coupled/coupled_run.hpp"

#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/io/history_writer.hpp"
#include "libdel/motion/node_roles.hpp"
#include "libdel/parallel/comm.hpp"
#include "libdel/solver/coupled/checkpoint.hpp"
#include "libdel/solver/coupled/coupled_inputs.hpp"
#include "libdel/solver/coupled/snapshots.hpp"
#include "libdel/solver/coupled/status_file.hpp"
#include "libdel/solver/stop_request.hpp"
#include "libdel/solver/flow/flow_run.hpp"
#include "libdel/structure/corotational/mass.hpp"

namespace del::coupled {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> history_columns = {
    "time", "step", "dt", "tip_le_u", "tip_le_v", "tip_le_w", "tip_te_u", "tip_te_v", "tip_te_w",
    "tip_plunge", "tip_pitch", "tip_plunge_chords", "tip_pitch_deg", "CL", "CD", "CM",
    "kinetic_energy", "strain_energy", "external_work", "min_volume_ratio", "min_quality", "residual"};

// Max |plunge| over the last first-bending period, for the status file.
class Amplitude {
 public:
  explicit Amplitude(double period) : period_(period) {}
  void add(double t, double plunge) {
    window_.emplace_back(t, std::abs(plunge));
    while (!window_.empty() && window_.front().first < t - period_) window_.pop_front();
  }
  [[nodiscard]] double value() const {
    double m = 0;
    for (const auto& [t, a] : window_) m = std::max(m, a);
    return m;
  }

 private:
  double period_;
  std::deque<std::pair<double, double>> window_;
};

// The steady rigid-wing flow of the start-up, computed into <run>/steady/ by the flow run.
std::string compute_steady_flow(const CoupledRunOptions& o, const flowrun::FlowRunOptions& fo, const io::Provenance& prov,
                                const Log& log) {
  flowrun::FlowRunOptions s = fo;
  s.mesh = o.mesh;
  s.wing = o.wing;
  s.run_dir = (fs::path(o.run_dir) / "steady").string();
  s.steady = true;
  s.restart.clear();
  s.residual_drop = o.steady_drop;
  s.max_steps = o.steady_max_steps;
  s.dt = flowrun::not_given;
  s.duration = flowrun::not_given;
  s.cfl = flowrun::not_given;  // the steady default: local steps have their own stable CFL
  log.note("start-up: steady rigid-wing flow into " + s.run_dir + " (reusable with --start-flow at other densities)");
  const auto r = flowrun::run_flow_case(s, prov, log);
  std::ostringstream os;
  os << "steady flow: " << r.end.status << " after " << r.end.step << " steps, residual drop "
     << r.end.residual / r.end.residual_first << ", CL " << r.coef.cl;
  log.note(os.str());
  return r.flow_file;
}

}  // namespace

CoupledRunSummary run_coupled(const CoupledRunOptions& o, const flowrun::FlowRunOptions& fo,
                              const solver::StructureRunOptions& so, const io::Provenance& prov, const Log& log) {
  const Timer wall;
  // 1. Inputs, all checked before the run folder is touched.
  CoupledInputs in = read_coupled_inputs(o, fo, so);
  const auto& c = in.conditions;
  const Index n = static_cast<Index>(in.mesh.x.rows());
  const fs::path run(o.run_dir);
  const std::string ckpt_dir = (run / "checkpoints").string(), hist_path = (run / "history.h5").string(),
                    status_path = (run / "status.json").string();
  std::optional<Checkpoint> resume_from;
  if (o.resume) {
    std::vector<std::string> skipped;
    resume_from = newest_valid_checkpoint(ckpt_dir, skipped);
    for (const auto& s : skipped) log.note("warning: skipping damaged checkpoint " + s);
    DEL_REQUIRE(resume_from, "--resume: no valid checkpoint in " << ckpt_dir);
    DEL_REQUIRE(resume_from->extras.fingerprint == in.fingerprint,
                "--resume: " << resume_from->path << " was written with other inputs or settings; they must match:\n--- checkpoint\n"
                             << resume_from->extras.fingerprint << "--- this run\n" << in.fingerprint);
    DEL_REQUIRE(fs::exists(hist_path), "--resume: " << hist_path << " is missing");
  } else {
    DEL_REQUIRE(!fs::exists(hist_path) && list_checkpoints(ckpt_dir).empty(),
                o.run_dir << " already holds a run (history.h5 or checkpoints): add --resume to continue it, or choose another folder");
  }
  std::optional<fluid::State> start_w;
  if (!resume_from && !o.start_flow.empty()) start_w = read_start_flow(o.start_flow, in);

  // 2. Start-up flow (may take a while: the run folder is now ours).
  fs::create_directories(run);
  RunStatus status;
  status.root_chord = in.root_chord;
  status.state = "starting";
  write_status(status_path, status);
  if (!resume_from && !start_w) {
    status.state = "steady";
    write_status(status_path, status);
    start_w = read_start_flow(compute_steady_flow(o, fo, prov, log), in);
  }

  // 3. The solvers.
  par::SingleRank comm;
  fluid::FlowSolver flow(fluid::build_edge_topology(in.mesh.x, in.mesh.tets, in.mesh.faces), c.free_stream(), c.numerics,
                         comm, comm);
  flow.set_mesh(in.mesh.x);
  const auto& plate_mesh = in.plate.mesh;
  std::optional<corotational::CorotationalPlate> model;
  std::optional<corotational::ExplicitDynamics> dyn;
  std::optional<WingInterface> wing;
  std::optional<motion::InteriorMotion> mesh_motion;
  double plate_dt = std::numeric_limits<double>::infinity();
  CoupledSystem::Parts parts;
  if (!o.rigid) {
    model.emplace(plate_mesh, in.plate.material);
    const auto mass = corotational::scaled_mass(plate_mesh, in.plate.material, {so.rotary_scaling, so.in_plane_scaling, so.in_plane_selective});
    dyn.emplace(*model, mass);
    const auto lim = corotational::highest_frequencies(structure::assemble_stiffness(plate_mesh, in.plate.material), mass, dyn->dofs());
    plate_dt = corotational::stable_step(lim.max(), so.safety);
    wing.emplace(plate_mesh, in.coupling);
    const auto roles = motion::roles_from_tags(in.node_tags);
    motion::SpringOptions sp;
    sp.sweeps = o.spring_sweeps;
    sp.tolerance = o.spring_tolerance;
    sp.stiffness_exponent = o.spring_exponent;
    mesh_motion.emplace(in.mesh.x, flow.topology().edge, in.mesh.tets, roles, sp);
    parts = {&plate_mesh, &*dyn, &*wing, &*mesh_motion};
    std::ostringstream os;
    os << "plate " << plate_mesh.n_nodes() << " nodes: highest frequencies " << lim.in_plane << " (in-plane), "
       << lim.out_of_plane << " (out-of-plane) rad/s -> stable step " << plate_dt << " s";
    log.note(os.str());
  }
  CoupledSystem sys(flow, parts, c.gamma, o.mesh_update);
  if (c.dt > 0) DEL_REQUIRE(c.dt <= plate_dt, "--dt " << c.dt << " s exceeds the plate's stable step " << plate_dt << " s");

  // 4. Initial state: the checkpoint, or the steady flow with the kick.
  CoupledState s0;
  if (resume_from) {
    s0 = resume_from->state;
    DEL_REQUIRE(s0.w.cols() == n, resume_from->path << ": " << s0.w.cols() << " nodes, the mesh has " << n);
  } else {
    s0.w = std::move(*start_w);
    s0.x = in.mesh.x;
    if (!o.rigid) {
      s0.q = Eigen::VectorXd::Zero(plate_mesh.n_dofs());
      const Eigen::VectorXd phi = in.modes.shape(in.kick_mode);
      double wmax = 0;
      for (Index i = 0; i < plate_mesh.n_nodes(); ++i) wmax = std::max(wmax, std::abs(phi(5 * i + 2)));
      DEL_REQUIRE(wmax > 0, "mode " << in.modes.labels[in.kick_mode] << " of " << o.modes << " has no transverse motion to kick");
      s0.v = (so.kick_velocity / wmax) * phi;
      s0.motion = mesh_motion->state();
      log.note("kick in mode " + std::to_string(in.kick_mode + 1) + " (" + in.modes.labels[in.kick_mode] + ", " +
               std::to_string(in.modes.frequency_hz[in.kick_mode]) + " Hz), peak w_dot " + std::to_string(so.kick_velocity) + " m/s");
    }
  }
  sys.set_state(s0);

  const double period = 1.0 / in.first_bending_hz;
  const double end_time = o.duration > 0 ? o.duration : o.cycles * period;
  const std::vector<std::pair<std::string, const io::InputFile*>> inputs = {
      {"mesh", in.mesh_file.get()}, {"wing", in.wing_file.get()}, {"modes", in.modes_file.get()}};

  // 5. Outputs: history (new or continued), snapshots, status.
  std::optional<io::HistoryWriter> history;
  if (resume_from) {
    history.emplace(io::HistoryWriter::resume(hist_path, static_cast<std::size_t>(resume_from->extras.series_rows),
                                              static_cast<std::size_t>(resume_from->extras.state_rows)));
  } else {
    io::HistoryLayout layout;
    layout.columns = history_columns;
    layout.n_dof = o.rigid ? 0 : static_cast<std::size_t>(plate_mesh.n_dofs());
    layout.dof_per_node = structure::n_dof_per_node;
    layout.root_chord = in.root_chord;
    layout.first_bending_hz = in.first_bending_hz;
    history.emplace(hist_path, layout, prov, inputs);
  }
  SnapshotContext sc;
  sc.run_dir = o.run_dir;
  sc.tets = in.mesh.tets;
  sc.wing_tris = in.coupling.surface.tris;
  sc.n_nodes = n;
  sc.n_surface = static_cast<Index>(in.coupling.surface.nodes.rows());
  sc.gamma = c.gamma;
  sc.p_inf = c.pressure();
  sc.q_inf = c.dynamic_pressure();
  std::optional<SnapshotWriter> snapshots;
  if (o.snapshots_per_cycle > 0) {
    snapshots.emplace(sc);
    if (resume_from) snapshots->resume(resume_from->extras.snapshots, snapshot_times(o.run_dir, resume_from->extras.snapshots));
  }
  const double snapshot_interval = o.snapshots_per_cycle > 0 ? period / o.snapshots_per_cycle : 0;

  const auto& pm = plate_mesh;
  const double x_le = pm.nodes(in.tip_le, 0), x_te = pm.nodes(in.tip_te, 0);
  Amplitude amplitude(period);
  double dt_last = 0;
  double cl_last = 0;  // of the last recorded row, for the progress line
  auto record = [&]() {
    const auto& st = sys.plate_state();
    Eigen::Vector3d dle = Eigen::Vector3d::Zero(), dte = Eigen::Vector3d::Zero();
    if (!o.rigid) {
      dle = st.q.segment<3>(5 * in.tip_le);
      dte = st.q.segment<3>(5 * in.tip_te);
    }
    const double plunge = 0.5 * (dle(2) + dte(2));
    const double pitch = std::atan2(dle(2) - dte(2), (x_te + dte(0)) - (x_le + dle(0)));  // nose up positive
    const auto k = flowrun::wing_coefficients(flow, sys.flow_state(), c, in.reference);
    cl_last = k.cl;
    const auto& e = sys.energies();
    const auto& v = sys.volumes();
    const double row[] = {sys.time(), static_cast<double>(sys.step_count()), dt_last, dle(0), dle(1), dle(2), dte(0), dte(1),
                          dte(2), plunge, pitch, plunge / in.root_chord, pitch * 180.0 / M_PI, k.cl, k.cd, k.cm,
                          e.kinetic, e.strain, e.air_work, v.min_ratio, v.min_quality, flow.residual_rms()};
    history->add_series(row);
    if (!o.rigid && sys.step_count() % o.state_every == 0)
      history->add_state(sys.time(), std::span<const double>(st.q.data(), static_cast<std::size_t>(st.q.size())),
                         std::span<const double>(st.v.data(), static_cast<std::size_t>(st.v.size())));
    amplitude.add(sys.time(), plunge);
    status.tip_plunge = plunge;
  };
  CoupledRunSummary sum;
  sum.n_nodes = n;
  sum.n_tets = static_cast<Index>(in.mesh.tets.rows());
  double output_s = 0;
  auto checkpoint = [&](const CoupledState& s) {
    const Timer t;
    history->flush();
    CheckpointExtras ex;
    ex.series_rows = static_cast<long>(history->series_rows());
    ex.state_rows = static_cast<long>(history->state_rows());
    ex.snapshots = snapshots ? snapshots->count() : 0;
    ex.fingerprint = in.fingerprint;
    // After a failed step `s` is the step's start, whose row is the last one written: the counts hold.
    DEL_CHECK(s.step == sys.step_count(), "checkpoint of step " << s.step << " at step " << sys.step_count());
    sum.checkpoint = write_checkpoint(ckpt_dir, s, ex, prov, inputs, o.keep_checkpoints);
    status.checkpoint = sum.checkpoint;
    output_s += t.seconds();
  };
  auto update_status = [&](const std::string& state, double secs_per_step) {
    status.state = state;
    status.step = sys.step_count();
    status.time = sys.time();
    status.end_time = end_time;
    status.cycles_done = sys.time() / period;
    status.cycles_total = end_time / period;
    status.dt = dt_last;
    status.wall_per_step = secs_per_step;
    status.eta = dt_last > 0 ? secs_per_step * (end_time - sys.time()) / dt_last : 0;
    status.tip_amplitude = amplitude.value();
    status.min_volume_ratio = sys.volumes().min_ratio;
    write_status(status_path, status);
  };

  if (!resume_from) {
    record();  // row 0: the start
    if (snapshots) snapshots->write(sys.time(), sys.positions(), sys.flow_state());
  }
  {
    std::ostringstream os;
    os << (o.rigid ? "rigid-wing" : "coupled") << " run: " << n << " nodes, " << in.mesh.tets.rows() << " tets; Mach " << c.mach
       << ", density " << c.density << " kg/m^3; to t = " << end_time << " s (" << end_time / period
       << " first-bending cycles of " << period << " s)" << (resume_from ? ", resumed from " + resume_from->path : "");
    log.note(os.str());
  }

  // 6. March.
  const solver::StopOnSignal signals;
  const long step0 = sys.step_count();
  const Timer march;
  double last_status = -1e300, last_ckpt = march.seconds(), wall_per_step = 0;
  double last_step_wall = 0, last_progress_wall = 0;
  long last_progress_step = step0;
  std::string stop_reason;
  auto done = [&] {
    if (o.max_steps > 0 && sys.step_count() >= o.max_steps) return true;
    return sys.time() >= end_time;
  };
  while (!done()) {
    const double t_step = march.seconds();
    double dt = c.dt > 0 ? c.dt : sys.stable_time_step(plate_dt);
    // The last step ends exactly on the end time; a remainder within 1e-9 dt of dt (rounding of
    // the sum of the steps) is that last step, not a step and a sliver.
    const bool final_step = end_time - sys.time() <= dt * (1 + 1e-9);
    if (final_step) dt = end_time - sys.time();
    try {
      sys.step(dt);
    } catch (const Error& e) {
      if (e.code() != Exit::compute) throw;
      checkpoint(sys.step_start());
      history.reset();
      status.message = e.what();
      update_status("failed", wall_per_step);
      DEL_FAIL(compute, e.what() << "\nlast good state (t = " << sys.step_start().time << " s, step " << sys.step_start().step
                                 << ") saved to " << sum.checkpoint);
    }
    dt_last = dt;
    const Timer t_out;
    record();
    if (snapshots && sys.time() >= static_cast<double>(snapshots->count()) * snapshot_interval - 1e-12 * period)
      snapshots->write(sys.time(), sys.positions(), sys.flow_state());
    output_s += t_out.seconds();
    last_step_wall = march.seconds() - t_step;
    wall_per_step = wall_per_step == 0 ? last_step_wall : 0.9 * wall_per_step + 0.1 * last_step_wall;
    const long steps_done = sys.step_count() - step0;
    if (march.seconds() - last_status >= o.status_seconds) {
      const Timer t;
      update_status("running", wall_per_step);
      last_status = march.seconds();
      output_s += t.seconds();
    }
    if (steps_done % o.progress_every == 0) {
      const double rate = (march.seconds() - last_progress_wall) / static_cast<double>(sys.step_count() - last_progress_step);
      last_progress_wall = march.seconds();
      last_progress_step = sys.step_count();
      std::ostringstream os;
      os.precision(4);
      os << "step " << sys.step_count() << "  t " << sys.time() << " s (" << sys.time() / period << " of " << end_time / period
         << " cycles)  dt " << dt << "  tip plunge " << status.tip_plunge / in.root_chord << " c  CL "
         << cl_last << "  min V/V0 " << sys.volumes().min_ratio
         << "  " << rate * 1e3 << " ms/step";
      log.note(os.str());
    }
    // Stop on purpose at the end of this step: a signal, or too little wall time for one more step.
    if (signals.received()) stop_reason = "signal " + std::to_string(signals.received());
    if (o.max_wall > 0 && wall.seconds() + 2.0 * last_step_wall + 5.0 > o.max_wall && !done())
      stop_reason = "--max-wall " + std::to_string(o.max_wall) + " s reached";
    if (!stop_reason.empty() && !done()) break;
    stop_reason.clear();
    const bool by_steps = o.checkpoint_every > 0 && steps_done % o.checkpoint_every == 0;
    const bool by_wall = o.checkpoint_minutes > 0 && march.seconds() - last_ckpt >= 60.0 * o.checkpoint_minutes;
    if ((by_steps || by_wall) && !done()) {
      checkpoint(sys.state());
      last_ckpt = march.seconds();
    }
  }
  sum.seconds = march.seconds();
  sum.steps = sys.step_count();
  sum.steps_this_run = sys.step_count() - step0;
  sum.end_time = sys.time();
  sum.cycles = sys.time() / period;
  sum.dt_last = dt_last;
  sum.timings = sys.timings();
  sum.air_work = sys.energies().air_work;

  // 7. The end: checkpoint, final flow, status, plot.
  checkpoint(sys.state());
  if (!stop_reason.empty()) {
    history.reset();
    status.message = "stopped by " + stop_reason;
    update_status("stopped", wall_per_step);
    DEL_FAIL(stopped, "stopped by " << stop_reason << " at step " << sum.steps << " (t = " << sum.end_time
                                    << " s); checkpoint " << sum.checkpoint << "; continue with --resume");
  }
  {
    flowrun::FlowMesh final_mesh = in.mesh;
    final_mesh.x = sys.positions();
    flowrun::RunPoint at;
    at.time = sys.time();
    at.step = sys.step_count();
    at.residual = flow.residual_rms();
    at.status = "end-time";
    write_flow_file((run / "flow.h5").string(), prov, *in.mesh_file, in.wing_file.get(), final_mesh, sys.flow_state(), c,
                    in.reference, at, flowrun::wing_coefficients(flow, sys.flow_state(), c, in.reference));
  }
  history.reset();  // flushes and closes before the plot reads it
  sum.output_seconds = output_s;
  sum.status = "finished";
  update_status("finished", wall_per_step);
  if (o.plot && !o.plot_script.empty() && !o.rigid) {
    const std::string png = (run / "response.png").string();
    const std::string cmd = "/usr/bin/python3 '" + o.plot_script + "' '" + hist_path + "' -o '" + png + "'" +
                            (log.quiet() ? " >/dev/null 2>&1" : " >&2");
    if (std::system(cmd.c_str()) != 0) log.note("plot_response.py failed; the history is complete: " + hist_path);
  }
  return sum;
}

}  // namespace del::coupled
