#pragma once
// The wing surface the flow sees: the upper and lower skins of the airfoil shell, z = +-t(x, y)
// above and below the planform, one triangulation of the planform lifted twice. Its size field
// refines toward the leading edge, trailing edge and tip. Nodes on the leading edge, tip and
// trailing edge (thickness 0 there, see geometry/wing_shape.hpp for the tip band) belong to both
// skins, so the surface is closed everywhere except along the root section y = 0, whose outline
// (the root loop) the tunnel-wall mesh must match. Normals point out of the wing, into the air.
#include <cstdint>
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/geometry/wing_shape.hpp"

namespace del::mesh {

struct SurfaceSizing {
  double edge_size = 0;  ///< target edge length at the LE, TE and tip (planform length unit)
  double max_size = 0;   ///< target edge length far from them
  double growth = 0.3;   ///< size increase per unit distance from an edge
};

enum class Side : std::uint8_t { upper = 0, lower = 1, both = 2 };

struct WingSurface {
  Points3 nodes;                        ///< n x 3; 0 .. n_planform-1 are the upper (or shared) nodes
                                        ///< in planform-node order, then the lower-only nodes
  Tris tris;                            ///< m x 3: first the upper triangles, then the lower ones
  std::vector<std::uint8_t> node_side;  ///< n, Side
  std::vector<std::uint8_t> tri_side;   ///< m, Side::upper or Side::lower
  std::vector<Index> root_loop;         ///< the open root outline, ordered: root LE, along the upper
                                        ///< skin to the root TE, back along the lower skin (the
                                        ///< surface's own boundary direction)
  Points2 planform_nodes;               ///< the planform triangulation lifted to both skins
  Tris planform_tris;                   ///< (upper triangle k and lower triangle n_up + k are
                                        ///<  planform triangle k)
  std::vector<Index> lower_of;          ///< planform node -> its lower-skin surface node
};

WingSurface mesh_wing_surface(const geometry::WingShape& shape, const SurfaceSizing& sizing);

/// The size field used for the surface (exposed for tests and statistics).
double surface_size(const geometry::Planform& planform, const SurfaceSizing& s, double x, double y);

}  // namespace del::mesh
