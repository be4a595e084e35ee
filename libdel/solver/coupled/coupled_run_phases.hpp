#pragma once
// The coupled run (coupled_run.hpp) as named phases: a CoupledRun object whose members are the
// phases' products, each phase a member function in a file of its own:
//
//   open_folder     run_folder.cpp     inputs checked, resume checkpoint or start flow, the folder
//   build_solvers   solvers.cpp        flow solver, plate, wing interface, mesh motion, coupled system
//   initial_state   initial_state.cpp  the checkpoint's state, or the start flow with the kick
//   open_outputs    outputs.cpp        history (new or continued), snapshots, status, checkpoints
//   march           march.cpp          the time steps, stop requests, periodic outputs
//   finish          finish.cpp         the last checkpoint, flow.h5, the final status
//
// Where the coming extensions plug in: a partitioned mesh changes build_solvers (the solvers'
// construction and `comm_`); an implicit (dual time-stepping) scheme changes advance(), the one
// place the march takes a step.
#include <deque>
#include <memory>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libdel/core/log.hpp"
#include "libdel/io/history_writer.hpp"
#include "libdel/motion/interior_motion.hpp"
#include "libdel/parallel/comm.hpp"
#include "libdel/solver/coupled/checkpoint.hpp"
#include "libdel/solver/coupled/coupled_inputs.hpp"
#include "libdel/solver/coupled/coupled_run.hpp"
#include "libdel/solver/coupled/coupled_stepper.hpp"
#include "libdel/solver/coupled/dual_system.hpp"
#include "libdel/solver/coupled/snapshots.hpp"
#include "libdel/solver/coupled/status_file.hpp"
#include "libdel/solver/coupled/wing_interface.hpp"
#include "libdel/solver/wing_plate.hpp"

namespace del::coupled {

/// Max |plunge| over the last first-bending period (status file, progress line), and the growth
/// of that amplitude from one period to the next (progress line only).
class Amplitude {
 public:
  explicit Amplitude(double period) : period_(period) {}
  void add(double t, double plunge);
  [[nodiscard]] double value() const;
  /// Amplitude of the last whole period over the one before (0: fewer than two periods seen).
  [[nodiscard]] double growth_per_cycle() const;

 private:
  double period_;
  std::deque<std::pair<double, double>> window_;
  long cycle_ = -1;                ///< index of the period the last sample fell in
  std::vector<double> per_cycle_;  ///< amplitude at the end of each whole period seen
};

class CoupledRun {
 public:
  CoupledRun(const CoupledRunOptions& options, const flowrun::FlowRunOptions& flow,
             const solver::StructureRunOptions& structure, const io::Provenance& provenance, const Log& log);
  CoupledRun(const CoupledRun&) = delete;
  CoupledRun& operator=(const CoupledRun&) = delete;

  /// The phases in order; stopping on purpose throws Error(Exit::stopped) after the checkpoint.
  CoupledRunSummary run();

 private:
  // ---- the phases, in order ----
  void open_folder();
  void build_solvers();
  void build_dual();  ///< build_solvers of --time-scheme dual (dual_solvers.cpp)
  void initial_state();
  void open_outputs();
  void march();
  void finish();

  // ---- march.cpp ----
  [[nodiscard]] bool done() const;
  [[nodiscard]] double next_step_size();
  /// One coupled time step of size dt (the explicit five-stage DEL step of CoupledSystem); on a
  /// compute failure the last good state is checkpointed and the run fails (exit 1).
  void advance(double dt);
  void report_progress(Progress& progress) const;

  // ---- outputs.cpp ----
  void record();  ///< one history row (and a state sample)
  void write_checkpoint_of(const CoupledState& s);
  void update_status(const std::string& state);
  void fail(const std::string& state, const std::string& message);  ///< closes history, status

  // ---- the options ----
  const CoupledRunOptions& o_;
  const flowrun::FlowRunOptions& fo_;
  const solver::StructureRunOptions& so_;
  const io::Provenance& prov_;
  const Log& log_;
  const Timer wall_;  ///< since the start of the run, for --max-wall

  // ---- open_folder ----
  CoupledInputs in_;
  std::filesystem::path run_;
  std::string ckpt_dir_, hist_path_, status_path_;
  std::optional<Checkpoint> resume_from_;
  std::optional<fluid::State> start_w_;
  std::string steady_flow_;  ///< flow.h5 of the start-up computed by this run ("" : none)
  RunStatus status_;

  // ---- build_solvers ----
  par::SingleRank comm_;
  std::optional<fluid::FlowSolver> flow_;
  std::optional<solver::ExplicitPlate> plate_;  ///< none when rigid
  std::optional<WingInterface> wing_;
  std::optional<motion::InteriorMotion> mesh_motion_;
  double plate_dt_;  ///< the plate's stable step (infinite when rigid)
  // The dual scheme's flow, plate model and implicit integrator (--time-scheme dual).
  std::optional<fluid::DualTimeFlow> dual_flow_;
  std::optional<corotational::CorotationalPlate> dual_model_;
  std::optional<corotational::ImplicitDynamics> implicit_;
  std::unique_ptr<CoupledStepper> sys_;  ///< ExplicitStepper or DualSystem

  // ---- initial_state ----
  double period_ = 0, end_time_ = 0;  ///< first-bending period, end of the run (s)

  // ---- open_outputs ----
  std::vector<std::pair<std::string, const io::InputFile*>> inputs_;
  std::optional<io::HistoryWriter> history_;
  std::optional<SnapshotWriter> snapshots_;
  double snapshot_interval_ = 0;
  std::optional<Amplitude> amplitude_;
  double output_seconds_ = 0;  ///< wall time of history, snapshots, checkpoints, status

  // ---- march ----
  long step0_ = 0;
  double dt_last_ = 0, cl_last_ = 0, wall_per_step_ = 0, last_step_wall_ = 0;
  std::string stop_reason_;
  CoupledRunSummary sum_;
};

}  // namespace del::coupled
