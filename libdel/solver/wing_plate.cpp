#include "libdel/solver/wing_plate.hpp"

#include <cmath>

#include "libdel/core/error.hpp"
#include "libdel/structure/assembly.hpp"

namespace del::solver {

ExplicitPlate::ExplicitPlate(const structure::Plate& plate, const StructureRunOptions& o)
    : model_(plate.mesh, plate.material),
      dyn_(model_, corotational::scaled_mass(plate.mesh, plate.material,
                                             {o.rotary_scaling, o.in_plane_scaling, o.in_plane_selective})),
      limits_(corotational::highest_frequencies(structure::assemble_stiffness(plate.mesh, plate.material), dyn_.mass(),
                                                dyn_.dofs())),
      stable_step_(corotational::stable_step(limits_.max(), o.safety)) {}

TipChord read_tip_chord(const io::InputFile& wing, const structure::PlateMesh& mesh) {
  const auto st = wing.root().open_group("structure");
  const Index n = mesh.n_nodes();
  TipChord t;
  if (st.has_attr("tip_le_node") && st.has_attr("tip_te_node")) {
    t.le = static_cast<Index>(st.attr_int("tip_le_node"));
    t.te = static_cast<Index>(st.attr_int("tip_te_node"));
    DEL_REQUIRE(
        t.le >= 0 && t.le < n && t.te >= 0 && t.te < n && t.le != t.te,
        wing.path() << ": /structure tip_le_node " << t.le << " / tip_te_node " << t.te << " are not two plate nodes");
    return t;
  }
  // A plate written without them: the outermost span station, smallest and largest x.
  const double root_chord = wing.root().open_group("planform").attr_double("root_chord");
  double y_tip = -1e300;
  for (Index i = 0; i < n; ++i) y_tip = std::max(y_tip, mesh.nodes(i, 1));
  for (Index i = 0; i < n; ++i) {
    if (std::abs(mesh.nodes(i, 1) - y_tip) > 1e-9 * root_chord) continue;
    if (t.le < 0 || mesh.nodes(i, 0) < mesh.nodes(t.le, 0)) t.le = i;
    if (t.te < 0 || mesh.nodes(i, 0) > mesh.nodes(t.te, 0)) t.te = i;
  }
  DEL_REQUIRE(t.le >= 0 && t.te != t.le, wing.path() << ": the plate has no tip chord (two nodes at the largest y)");
  return t;
}

TipMotion tip_motion(const structure::PlateMesh& mesh, const TipChord& tip, const Eigen::VectorXd& q) {
  TipMotion m;
  if (q.size() > 0) {
    m.le = q.segment<3>(structure::n_dof_per_node * tip.le);
    m.te = q.segment<3>(structure::n_dof_per_node * tip.te);
  }
  const double x_le = mesh.nodes(tip.le, 0), x_te = mesh.nodes(tip.te, 0);
  m.plunge = 0.5 * (m.le(2) + m.te(2));
  m.pitch = std::atan2(m.le(2) - m.te(2), (x_te + m.te(0)) - (x_le + m.le(0)));  // nose up positive
  return m;
}

Eigen::VectorXd mode_kick(const structure::ModeTable& modes, std::size_t k, const structure::PlateMesh& mesh,
                          double peak_velocity, const std::string& modes_path) {
  const Eigen::VectorXd phi = modes.shape(k);
  double wmax = 0;
  for (Index i = 0; i < mesh.n_nodes(); ++i) wmax = std::max(wmax, std::abs(phi(structure::n_dof_per_node * i + 2)));
  DEL_REQUIRE(wmax > 0, "mode " << modes.labels[k] << " of " << modes_path << " has no transverse motion to kick");
  return (peak_velocity / wmax) * phi;
}

std::string kick_note(const structure::ModeTable& modes, std::size_t k, double peak_velocity) {
  return "kick in mode " + std::to_string(k + 1) + " (" + modes.labels[k] + ", " +
         std::to_string(modes.frequency_hz[k]) + " Hz), peak w_dot " + std::to_string(peak_velocity) + " m/s";
}

}  // namespace del::solver
