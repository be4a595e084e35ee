#pragma once
// Flow snapshots of a coupled run (docs/run-folder.md): <run>/snapshots/flow-<index>.h5 with the
// current node positions and the flow (density, pressure, Mach number, velocity) and the wing
// surface (positions, Cp), the connectivity once in snapshots/topology.h5, and the temporal
// collection flow-series.xdmf in the run folder, rewritten atomically after every snapshot, so
// ParaView animates the flow on the deforming mesh and the moving wing (open flow-series.xdmf).
#include <string>
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/fluid/gas.hpp"

namespace del::coupled {

struct SnapshotContext {
  std::string run_dir;
  Tets tets;       ///< volume cells
  Tris wing_tris;  ///< wing surface triangles (first n_surface nodes)
  Index n_nodes = 0, n_surface = 0;
  double gamma = 1.4, p_inf = 0, q_inf = 0;  ///< for Mach and Cp
};

class SnapshotWriter {
 public:
  /// Writes snapshots/topology.h5 (once per run folder; kept when it exists on resume).
  explicit SnapshotWriter(SnapshotContext c);
  /// Keeps the first `count` snapshots (resume from a checkpoint) and forgets the rest.
  void resume(long count, std::vector<double> times);
  /// Writes snapshot number count() at time t and the XDMF collection.
  void write(double t, const Points3& x, const fluid::State& w);
  [[nodiscard]] long count() const { return static_cast<long>(times_.size()); }
  [[nodiscard]] const std::vector<double>& times() const { return times_; }

 private:
  void write_xdmf() const;
  SnapshotContext c_;
  std::vector<double> times_;
};

/// Times of the snapshots of a run folder's flow-series.xdmf, from the snapshot files (for resume).
std::vector<double> snapshot_times(const std::string& run_dir, long count);

}  // namespace del::coupled
