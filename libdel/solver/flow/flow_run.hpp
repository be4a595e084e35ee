#pragma once
// `delrun` flow-only run for a rigid wing: reads mesh.h5 (and optionally wing.h5),
// resolves the conditions, marches the flow steadily (local time steps to a residual drop) or
// time-accurately (the global stable step, for a duration or a step count), and writes the run
// folder (docs/run-folder.md): flow.h5 + flow.xdmf, history.h5 (the program draws cp.png).
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"
#include "libdel/solver/flow/flow_file.hpp"
#include "libdel/solver/flow/flow_run_options.hpp"

namespace del::flowrun {

struct FlowRunSummary {
  RunPoint end;       ///< final state's time, step, residuals, status
  Coefficients coef;  ///< of the final state
  long steps_this_run = 0;
  double seconds = 0;  ///< wall-clock time of the marching
  Index n_nodes = 0, n_tets = 0;
  std::string flow_file;  ///< path of flow.h5
};

/// The whole run; bad input fails (Exit::bad_input) before the run folder is touched; a flow
/// that blows up saves the last good state (status "diverged") and fails with Exit::compute
/// naming node, position and step.
FlowRunSummary run_flow_case(const FlowRunOptions& options, const io::Provenance& provenance, const Log& log);

/// run_flow_case plus the one-line result on stdout.
FlowRunSummary run_flow(const FlowRunOptions& options, const io::Provenance& provenance, const Log& log);

}  // namespace del::flowrun
