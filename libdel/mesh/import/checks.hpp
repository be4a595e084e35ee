#pragma once
// The checks an imported mesh passes before anything is written, in this order:
// no unused node, no duplicate node, no zero-volume cell (negative cells are re-oriented and
// counted), the tagged boundary triangles closed and manifold (every edge in exactly two of
// them, one fan of them around every node), every boundary face of the cells one tagged
// triangle and every tagged triangle a boundary face (oriented outward here), every interior
// face shared by exactly two cells on opposite sides, and the cells' total volume equal to the
// volume the boundary encloses. Each failure is exit 3 naming the first offending node, cell
// or face with its coordinates.
#include <vector>

#include "libdel/mesh/import/volume_mesh.hpp"

namespace del::meshimport {

struct CheckOptions {
  /// Two nodes closer than this fraction of the bounding-box diagonal are duplicates. 1e-10:
  /// far below any mesh spacing (a 1e6-cell mesh of a box has spacing ~1e-2 of it), far above
  /// the round-off of coordinates written with 16 digits.
  double duplicate_rel = 1e-10;
  /// A cell with 6|V| below this times its longest edge cubed is a sliver no re-orientation
  /// can fix (the regular tetrahedron has 6V/L^3 = 0.707). 1e-12: a cell the flow solver's
  /// 1/V would amplify beyond round-off.
  double sliver_rel = 1e-12;
  /// Relative difference allowed between the cells' volume and the enclosed volume: sums of
  /// ~1e6 terms in double precision agree to ~1e-12; 1e-9 leaves margin, while one missing or
  /// doubled cell of a 1e6-cell mesh already differs by ~1e-6.
  double volume_rel = 1e-9;
};

struct CheckReport {
  long reoriented_cells = 0;          ///< negative cells made positive by swapping two nodes
  long flipped_triangles = 0;         ///< boundary triangles turned to face out of the domain
  double volume = 0;                  ///< sum of the cell volumes, m^3
  double enclosed_volume = 0;         ///< volume enclosed by the boundary (divergence theorem), m^3
  double min_edge = 0, max_edge = 0;  ///< m
};

/// Checks `m` with the face tags `tags` (one per triangle); orients cells positive and
/// triangles outward in place.
CheckReport check_and_orient(VolumeMesh& m, const std::vector<int>& tags, const CheckOptions& opt = {});

}  // namespace del::meshimport
