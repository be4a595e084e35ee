#pragma once
// The wing plate as both runs with a structure use it (the structure-only run and the coupled
// run): the explicit integrator at its stable step, the start by a kick in a mode, and the tip
// response written to history.h5 (docs/history.md). One definition each, so the two runs' tip
// columns and stable steps are the same by construction.
#include <string>

#include <Eigen/Core>

#include "libdel/io/product.hpp"
#include "libdel/solver/structure_run.hpp"
#include "libdel/structure/corotational/dynamics.hpp"
#include "libdel/structure/corotational/mass.hpp"
#include "libdel/structure/corotational/plate_model.hpp"
#include "libdel/structure/mode_table.hpp"
#include "libdel/structure/modes_file.hpp"

namespace del::solver {

/// The corotational plate, its explicit five-stage integrator on the mass with the stable-step
/// remedy of the options (rotary, in-plane and selective in-plane scaling), and the stable step
/// `safety` * 4 / omega_max. Not copyable: the integrator refers to the model.
class ExplicitPlate {
 public:
  ExplicitPlate(const structure::Plate& plate, const StructureRunOptions& options);
  ExplicitPlate(const ExplicitPlate&) = delete;
  ExplicitPlate& operator=(const ExplicitPlate&) = delete;

  [[nodiscard]] const corotational::CorotationalPlate& model() const { return model_; }
  [[nodiscard]] corotational::ExplicitDynamics& dynamics() { return dyn_; }
  /// Highest frequencies of the scaled plate (rad/s), which set the stable step.
  [[nodiscard]] const corotational::FrequencyLimits& limits() const { return limits_; }
  [[nodiscard]] double stable_step() const { return stable_step_; }

 private:
  corotational::CorotationalPlate model_;
  corotational::ExplicitDynamics dyn_;
  corotational::FrequencyLimits limits_;
  double stable_step_;
};

/// The tip chord's leading- and trailing-edge plate nodes, as wing.h5 records them
/// (/structure tip_le_node, tip_te_node; checked to be two nodes of the plate, exit 3), or for a
/// plate written without them the nodes of the outermost span station with the smallest and
/// the largest x (the same nodes for a wingmesh plate).
struct TipChord {
  Index le = -1, te = -1;
};
[[nodiscard]] TipChord read_tip_chord(const io::InputFile& wing, const structure::PlateMesh& mesh);

/// The tip response of plate displacements `q` (empty: the rigid wing, all zero).
struct TipMotion {
  Eigen::Vector3d le = Eigen::Vector3d::Zero(), te = Eigen::Vector3d::Zero();  ///< displacements (m)
  double plunge = 0;                                                           ///< mean w of the two nodes (m)
  double pitch = 0;  ///< rad, nose up positive: the chord's angle from LE to TE
};
[[nodiscard]] TipMotion tip_motion(const structure::PlateMesh& mesh, const TipChord& tip, const Eigen::VectorXd& q);

/// The velocity field of a kick in mode `k`: the mode shape scaled to a peak transverse velocity
/// of `peak_velocity` (m/s). A mode without transverse motion is refused (exit 3 naming `modes_path`).
[[nodiscard]] Eigen::VectorXd mode_kick(const structure::ModeTable& modes, std::size_t k,
                                        const structure::PlateMesh& mesh, double peak_velocity,
                                        const std::string& modes_path);

/// The note of a kick: mode number, label, frequency and peak velocity.
[[nodiscard]] std::string kick_note(const structure::ModeTable& modes, std::size_t k, double peak_velocity);

}  // namespace del::solver
