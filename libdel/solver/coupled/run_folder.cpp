// Phase 1 of the coupled run: every input checked before the run folder is touched, then the
// folder, and the start-up flow (the steady rigid-wing flow, computed here unless given).
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/solver/coupled/coupled_run_phases.hpp"
#include "libdel/solver/flow/flow_run.hpp"

namespace del::coupled {
namespace {

namespace fs = std::filesystem;

// The steady rigid-wing flow of the start-up, computed into <run>/steady/ by the flow run.
std::string compute_steady_flow(const CoupledRunOptions& o, const flowrun::FlowRunOptions& fo,
                                const io::Provenance& prov, const Log& log) {
  flowrun::FlowRunOptions s = fo;
  s.mesh = o.mesh;
  s.wing = o.wing;
  s.run_dir = (fs::path(o.run_dir) / "steady").string();
  s.steady = true;
  s.restart.clear();
  s.residual_drop = o.steady_drop;
  s.max_steps = o.steady_max_steps;
  s.dt.reset();
  s.duration.reset();
  s.cfl.reset();  // the steady default: local steps have their own stable CFL
  log.note("start-up: steady rigid-wing flow into " + s.run_dir + " (reusable with --start-flow at other densities)");
  const auto r = flowrun::run_flow_case(s, prov, log);
  std::ostringstream os;
  os << "steady flow: " << r.end.status << " after " << r.end.step << " steps, residual drop "
     << r.end.residual / r.end.residual_first << ", CL " << r.coef.cl;
  log.note(os.str());
  return r.flow_file;
}

}  // namespace

void CoupledRun::open_folder() {
  in_ = read_coupled_inputs(o_, fo_, so_);
  run_ = o_.run_dir;
  ckpt_dir_ = (run_ / "checkpoints").string();
  hist_path_ = (run_ / "history.h5").string();
  status_path_ = (run_ / "status.json").string();
  if (o_.resume) {
    std::vector<std::string> skipped;
    resume_from_ = newest_valid_checkpoint(ckpt_dir_, skipped);
    for (const auto& s : skipped) log_.note("warning: skipping damaged checkpoint " + s);
    DEL_REQUIRE(resume_from_, "--resume: no valid checkpoint in " << ckpt_dir_);
    DEL_REQUIRE(resume_from_->extras.fingerprint == in_.fingerprint,
                "--resume: " << resume_from_->path
                             << " was written with other inputs or settings; they must match:\n--- checkpoint\n"
                             << resume_from_->extras.fingerprint << "--- this run\n"
                             << in_.fingerprint);
    DEL_REQUIRE(fs::exists(hist_path_), "--resume: " << hist_path_ << " is missing");
  } else {
    DEL_REQUIRE(!fs::exists(hist_path_) && list_checkpoints(ckpt_dir_).empty(),
                o_.run_dir << " already holds a run (history.h5 or checkpoints): add --resume to continue it, or "
                              "choose another folder");
  }
  if (!resume_from_ && !o_.start_flow.empty()) start_w_ = read_start_flow(o_.start_flow, in_);

  // The start-up flow may take a while: the run folder is now ours (rank 0 writes it, once every
  // rank has checked it).
  world_.barrier();
  status_.root_chord = in_.root_chord;
  if (world_.root()) {
    fs::create_directories(run_);
    status_.state = "starting";
    write_status(status_path_, status_);
  }
  if (!resume_from_ && !start_w_) {
    status_.state = "steady";
    if (world_.root()) write_status(status_path_, status_);
    steady_flow_ = compute_steady_flow(o_, fo_, prov_, log_);  // on every rank, rank 0 writes it
    world_.barrier();
    start_w_ = read_start_flow(steady_flow_, in_);
  }
}

}  // namespace del::coupled
