#pragma once
// The verdict on one run (docs/method.md section 8): from the tip plunge and pitch and, when given,
// the kinetic energy per natural mode, decide whether the response decays, holds its amplitude,
// settled into a limit cycle, grows, or is not decided yet, and which modes carry the energy.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "libdel/post/response.hpp"

namespace del::post {

struct ClassifyOptions {
  double window_cycles = 10;        ///< length of the last window, in cycles of the response
  double confidence = 0.95;         ///< two-sided level of the growth-rate intervals
  double neutral_per_cycle = 0.01;  ///< |amplitude change per cycle| that still counts as constant
  double coupled_share = 0.10;      ///< 1B and 1T both above this energy share: bending-torsion
  double sdof_share = 0.90;         ///< one mode above this share: single-degree-of-freedom
  double period = 0;                ///< cycle length, s; 0 = from the plunge signal itself
};

/// Kinetic energy per mode over time (from modal-ke.h5).
struct ModalEnergies {
  std::vector<double> time;         ///< n_samples
  std::vector<double> energy;       ///< n_samples x n_modes, row-major, J
  std::vector<double> velocity;     ///< n_samples x n_modes, row-major, eta_dot (may be empty)
  std::vector<std::string> labels;  ///< n_modes
  [[nodiscard]] std::size_t n_modes() const { return labels.size(); }
};

/// Growth of one signal over a time window.
struct SignalGrowth {
  GrowthFit fit;
  double per_cycle = 0, per_cycle_lo = 0, per_cycle_hi = 0;  ///< amplitude ratio per cycle minus 1
  double damping_ratio = 0;                                  ///< zeta = -s / omega (positive when decaying)
  double log_decrement = 0;                                  ///< delta = -s T
  double amplitude = 0;  ///< envelope amplitude at the end of the window (signal units)
};

/// Growth of one mode's modal velocity over the window.
struct ModeGrowth {
  std::string label;
  double share = 0;
  SignalGrowth growth;
};

struct Verdict {
  std::string cls;                           ///< stable | neutral | lco | unstable | undecided
  double confidence = 0;                     ///< probability (normal approximation) that the class is right
  double period = 0;                         ///< s
  double frequency = 0;                      ///< Hz
  double window_start = 0, window_end = 0;   ///< s
  double transient_end = 0;                  ///< s: end of the start-up transient, found from the data
  SignalGrowth plunge, pitch, plunge_early;  ///< last window, and the part before it
  double more_cycles = 0;                    ///< for undecided: further cycles that would decide at this noise
  std::vector<std::pair<std::string, double>> dominant;  ///< modes by energy share, last window
  std::vector<ModeGrowth> modes;  ///< growth of each energetic mode (when modal velocities given)
  std::string governing;          ///< the mode whose growth decided the class ("" = tip plunge)
  bool bending_torsion = false, chimney = false, single_dof = false, beating = false;
  std::vector<std::string> notes;
};

/// Decides the class of a run. `plunge` (m) and `pitch` (rad) are sampled at `time` (s);
/// `modal` may be null.
Verdict classify(std::span<const double> time, std::span<const double> plunge, std::span<const double> pitch,
                 const ModalEnergies* modal, const ClassifyOptions& opts);

nlohmann::json to_json(const Verdict& v, const ClassifyOptions& opts);

}  // namespace del::post
