#include "libdel/solver/coupled/coupled_run.hpp"

#include <cmath>
#include <limits>

#include "libdel/solver/coupled/coupled_run_phases.hpp"

namespace del::coupled {

void Amplitude::add(double t, double plunge) {
  // A sample in a new period closes the one before: its amplitude is the window's maximum.
  const long cycle = static_cast<long>(std::floor(t / period_));
  if (cycle_ >= 0 && cycle > cycle_) per_cycle_.push_back(value());
  cycle_ = cycle;
  window_.emplace_back(t, std::abs(plunge));
  while (!window_.empty() && window_.front().first < t - period_) window_.pop_front();
}

double Amplitude::value() const {
  double m = 0;
  for (const auto& [t, a] : window_) m = std::max(m, a);
  return m;
}

double Amplitude::growth_per_cycle() const {
  const std::size_t n = per_cycle_.size();
  return n >= 2 && per_cycle_[n - 2] > 0 ? per_cycle_[n - 1] / per_cycle_[n - 2] : 0.0;
}

CoupledRun::CoupledRun(const CoupledRunOptions& options, const flowrun::FlowRunOptions& flow,
                       const solver::StructureRunOptions& structure, const io::Provenance& provenance, const Log& log)
    : o_(options),
      fo_(flow),
      so_(structure),
      prov_(provenance),
      log_(log),
      world_(flow.world ? *flow.world : one_rank_),
      plate_dt_(std::numeric_limits<double>::infinity()) {}

CoupledRunSummary CoupledRun::run() {
  open_folder();
  build_solvers();
  initial_state();
  open_outputs();
  march();
  finish();
  return sum_;
}

CoupledRunSummary run_coupled(const CoupledRunOptions& o, const flowrun::FlowRunOptions& fo,
                              const solver::StructureRunOptions& so, const io::Provenance& prov, const Log& log) {
  CoupledRun run(o, fo, so, prov, log);
  return run.run();
}

}  // namespace del::coupled
