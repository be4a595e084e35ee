#pragma once
// What a slab partition costs before a run is made on it (docs/partition.md, "Choosing N and L"):
// per slab the owned and ghost nodes and the cells it computes, and the halo volume of the flow's
// exchanges per time step. The exchange counts follow libdel/fluid/flow_solver.cpp (listed in
// libdel/parallel/README.md); `halo_schedule` is the one place that counts them.
#include <string>
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/parallel/partition.hpp"

namespace del::par {

/// When the ghosts are refreshed. `per_use`: before every use of neighbour data, whatever L (what
/// libdel/fluid/flow_solver.cpp does; the ghost layers beyond the first then only widen the
/// messages). `per_stage` (L >= 2): the state once per stage over all L layers, the stencil's reach
/// computed on the ghost layers (the design of docs/architecture.md, "Parallel design").
enum class HaloMode { per_use, per_stage };

/// Halo exchanges of one explicit time-accurate step (five Runge-Kutta stages, dissipation in
/// stages 1 and 2, `mass_sweeps` Jacobi sweeps of the consistent mass in every stage).
struct HaloSchedule {
  int ghost_layers = 1, mass_sweeps = 3;
  HaloMode mode = HaloMode::per_use;
  bool moving = true;        ///< a moving-mesh (coupled) step; false for the rigid wing
  int state_stage12 = 0;     ///< 5-component exchanges in each of stages 1 and 2
  int state_stage345 = 0;    ///< 5-component exchanges in each of stages 3, 4 and 5
  int state_step_start = 0;  ///< 5-component exchanges once per step, before stage 1
  int scalar_stage12 = 0;    ///< 1-component exchanges (pressure sensor) in each of stages 1 and 2
  [[nodiscard]] int state_per_step() const { return 2 * state_stage12 + 3 * state_stage345 + state_step_start; }
  [[nodiscard]] int scalar_per_step() const { return 2 * scalar_stage12; }
  /// One sentence naming where the exchanges are.
  [[nodiscard]] std::string describe() const;
};

/// The exchanges of a step with `ghost_layers` layers. `per_use` (as the flow solver does today):
/// per stage the state before the residual and the correction before each Jacobi sweep, in stages
/// 1-2 also the undivided Laplacian (5 components) and the pressure sensor (1) before the
/// dissipation's second pass, per step the state before the time-step edge loop and (moving mesh)
/// before the start mass product. `per_stage` (L >= 2, refused for L = 1): the state once per stage;
/// the residual is then right on layers 0..L-2 and each sweep loses one more layer, so the
/// correction is exchanged again only when a sweep would read a layer no longer right.
HaloSchedule halo_schedule(int ghost_layers, int mass_sweeps, bool moving, HaloMode mode = HaloMode::per_use);

/// One slab of a partition.
struct SlabReport {
  int rank = 0;
  Index owned = 0, ghosts = 0;
  double ghost_share = 0;   ///< ghosts / owned
  Index tets_computed = 0;  ///< tets touching an owned node (L = 1) or all local tets (L >= 2)
  double work = 0;          ///< tets_computed / (global tets / N): 1 = no redundant work
  int neighbours = 0;
  Index sent_nodes = 0;  ///< nodes sent per exchange (send-list length)
};

struct Stats {
  double min = 0, mean = 0, max = 0;
};

/// A partition of N slabs with L layers.
struct PartitionReport {
  int n_parts = 0, ghost_layers = 0;
  Index n_nodes = 0, n_tets = 0;
  std::vector<SlabReport> slabs;
  Stats owned, ghosts, ghost_share, work;
  HaloSchedule schedule;
  Index sent_nodes_total = 0, sent_nodes_max = 0;  ///< over all ranks / on the busiest rank
  int messages = 0;                                ///< point-to-point messages per exchange, all ranks
  /// Doubles sent per exchange of a 5-component state, all ranks and the busiest rank.
  [[nodiscard]] Index state_doubles_total() const { return 5 * sent_nodes_total; }
  [[nodiscard]] Index state_doubles_max() const { return 5 * sent_nodes_max; }
  /// Bytes sent per step, all ranks and the busiest rank (5-component and 1-component exchanges).
  [[nodiscard]] double step_bytes_total() const;
  [[nodiscard]] double step_bytes_max() const;
};

/// The report of partition `p` of a mesh with `n_tets` tets under `schedule`.
PartitionReport report_partition(const Partition& p, Index n_tets, const HaloSchedule& schedule);

/// "per-use" / "per-stage".
const char* to_string(HaloMode mode);

/// Slab counts from a list such as "4,8,16", "2:64" (every count from 2 to 64) or "4:64:x2"
/// (4, 8, ..., 64), in ascending order without repeats; each count in [1, max_parts]. Refuses
/// (exit 2) anything else, naming the faulty item.
std::vector<int> parse_slab_counts(const std::string& spec, int max_parts = 4096);

/// The reports as JSON text (docs/partition.md, "The report").
std::string report_json(const std::vector<PartitionReport>& reports, const std::string& mesh_path);

}  // namespace del::par
