#pragma once
// Natural modes of the clamped plate (docs/method.md section 4, "Linear modes"): K0 phi = omega^2 M phi
// with the clamped freedoms removed, mass-normalised shapes, and a label for each mode read off
// its shape (README.md, "Mode labels").
#include <string>
#include <vector>

#include "libdel/structure/assembly.hpp"

namespace del::structure {

/// Mode families: bending (B), torsion (T), chordwise bending (C), in-plane (IP).
enum class ModeFamily { bending, torsion, chordwise, in_plane };

/// How a mode's out-of-plane shape splits over the chords y = const (README.md, "Mode labels").
struct ModeShapeClass {
  ModeFamily family = ModeFamily::bending;
  double bending = 0;    ///< share of the chord-integrated w^2 carried by each chord's mean deflection
  double torsion = 0;    ///< ... by each chord's linear part (twist)
  double chordwise = 0;  ///< ... by the rest (chordwise bending, camber)
  /// Sign changes along the span of the family's chord quantity (mean deflection, twist or
  /// camber): the nodal lines across the span, a cross-check of the label's number.
  int spanwise_nodes = 0;
  std::string label;  ///< "1B", "1T", "2B", "1C", ... set by label_modes
};

/// Family and shares of a mode shape given over all freedoms (n_dof_per_node per node). The span
/// runs along +y from the clamped nodes (from the smallest y when none is clamped); chords are
/// the lines y = const. In-plane when the nodes' u^2 + v^2 outweighs their w^2.
ModeShapeClass classify_mode_shape(const PlateMesh& mesh, const Eigen::VectorXd& shape);

/// Labels modes given in ascending frequency: the k-th mode of a family is "kB", "kT", "kC" or
/// "kIP".
void label_modes(std::vector<ModeShapeClass>& classes);

struct PlateModes {
  Eigen::VectorXd omega;             ///< circular frequencies (rad/s), ascending
  Eigen::VectorXd frequency;         ///< omega / 2 pi (Hz)
  Eigen::VectorXd generalised_mass;  ///< phi^T M phi of each stored shape (1 to round-off)
  Eigen::MatrixXd shapes;            ///< one column per mode over all freedoms (fixed ones 0), m and rad
  std::vector<ModeShapeClass> classes;
  SparseMatrix mass;  ///< the consistent mass M over all freedoms the shapes are normalised with
};

/// The `count` lowest natural modes of the plate clamped at its clamped nodes. Shapes are
/// mass-normalised (phi^T M phi = 1) with the sign that makes their largest |w| positive.
PlateModes plate_modes(const PlateMesh& mesh, const PlateMaterial& material, int count);

}  // namespace del::structure
