#pragma once
// The fixed coupling data of the DEL method (docs/method.md section 5), computed once at mesh time:
//  - every wing-surface node's host plate triangle (the one containing its planform point),
//    its area coordinates L_i there and its offset z0 from the plate (+ upper, - lower), so that
//    r = sum_i L_i (x_i + z0 n_d,i) moves the node with the plate;
//  - for every plate triangle the 13 Dunavant points (fixed area coordinates), each located in
//    one upper and one lower surface triangle, with area coordinates in that triangle's own
//    corner order, measured in the planform projection (the skins are graphs over the planform).
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/coupling/dunavant.hpp"
#include "libdel/mesh/plate_mesh.hpp"
#include "libdel/mesh/wing_surface.hpp"

namespace del::coupling {

struct SurfaceNodeHosts {
  std::vector<Index> host;  ///< n_surface: plate triangle
  Rows<3> area_coords;      ///< n_surface x 3, in the plate triangle's corner order
  std::vector<double> z0;   ///< n_surface: offset along the plate normal
};

struct QuadratureHosts {
  static constexpr int per_tri = TriangleRule::n_points;
  Points2 points;                           ///< (m * 13) x 2 planform positions, plate triangle t owns rows 13 t ..
  std::vector<Index> upper_tri, lower_tri;  ///< m * 13 surface triangles
  Rows<3> upper_coords, lower_coords;       ///< (m * 13) x 3 area coordinates in those triangles
};

SurfaceNodeHosts host_surface_nodes(const mesh::PlateMesh& plate, const mesh::WingSurface& surface);
QuadratureHosts host_quadrature_points(const mesh::PlateMesh& plate, const mesh::WingSurface& surface,
                                       const TriangleRule& rule = dunavant13());

}  // namespace del::coupling
