#pragma once
// The cell-volume check after every mesh move (docs/method.md section 6): the smallest ratio of a
// cell's current to its reference volume, the smallest shape quality, and, when a cell has a
// non-positive volume, a description of it (cell, centroid, volumes, the smallest volumes of the
// cells sharing a node with it). The check only reports; the caller writes its checkpoint and
// stops with exit 1 (`VolumeReport::describe()` is the message).
//
// Quality: the mean ratio of Liu & Joe ("Relationship between tetrahedron shape measures",
// BIT 34, 1994), q = 12 (3 |V|)^(2/3) / sum of the six squared edge lengths, 1 for the regular
// tetrahedron, 0 for a flat one; given the sign of V, so an inverted cell has q < 0.
#include <optional>
#include <string>
#include <vector>

#include "libdel/core/arrays.hpp"

namespace del::motion {

struct NearbyCell {
  Index cell = -1;
  double volume = 0.0;  ///< m^3, signed
  double ratio = 0.0;   ///< current / reference volume
};

struct Inversion {
  Index cell = -1;                    ///< the cell of smallest volume ratio (<= 0)
  Eigen::Vector3d centroid{0, 0, 0};  ///< m, current positions
  double volume = 0.0;                ///< m^3, signed
  double reference_volume = 0.0;      ///< m^3
  std::vector<NearbyCell> nearby;     ///< cells sharing a node with it, smallest ratio first (<= 8)
};

struct VolumeReport {
  double min_ratio = 1.0;  ///< min over cells of V / V_ref
  Index min_ratio_cell = -1;
  double min_quality = 1.0;  ///< min over cells of the signed mean ratio
  Index min_quality_cell = -1;
  Index n_inverted = 0;  ///< cells with V <= 0
  std::optional<Inversion> inversion;
  [[nodiscard]] bool ok() const { return n_inverted == 0; }
  /// One-paragraph message: the inverted cell, where it is, the volumes around it.
  [[nodiscard]] std::string describe() const;
};

class VolumeCheck {
 public:
  /// Refuses (exit 3) a tet index out of range or a reference cell with volume <= 0.
  VolumeCheck(const Points3& x_ref, const Tets& tets);

  /// Volumes and qualities at positions x (n x 3). No allocation unless a cell is inverted.
  [[nodiscard]] VolumeReport check(const Points3& x) const;

  [[nodiscard]] const std::vector<double>& reference_volumes() const { return v_ref_; }

  /// det[x1-x0, x2-x0, x3-x0] / 6 of cell t.
  [[nodiscard]] static double signed_volume(const Points3& x, const Tets& tets, Index t);
  /// Signed mean ratio of cell t (see the header comment).
  [[nodiscard]] static double mean_ratio(const Points3& x, const Tets& tets, Index t);

 private:
  Tets tets_;
  std::vector<double> v_ref_, inv_v_ref_;
  std::vector<Index> node_cell_start_, node_cell_;  ///< node -> cells (CSR), for "nearby"
};

}  // namespace del::motion
