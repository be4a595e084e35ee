#pragma once
// Quality triangulation of a convex polygon with a size field: CGAL 2-D constrained Delaunay
// refinement (Ruppert/Shewchuk, as in CGAL's Delaunay_mesher_2) with a minimum-angle bound of
// 20.7 deg (CGAL's guaranteed bound, squared-sine 0.125) and edges no longer than the local
// size h(x, y). The boundary is pre-split by the size field, so edge lengths on the outline
// follow h too. Used for the plate (uniform h) and the wing-surface planform (graded h).
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "libdel/core/arrays.hpp"

namespace del::mesh {

/// Local target edge length at (x, y); must be positive inside the polygon.
using SizeField = std::function<double(double x, double y)>;

struct PlanarMesh {
  Points2 nodes;  ///< n x 2
  Tris tris;      ///< m x 3, counter-clockwise
  /// Per node, bit k set when the node lies on polygon edge k (corner k to corner k+1);
  /// corners carry two bits, interior nodes none.
  std::vector<std::uint8_t> edge_mask;
};

struct PlanarMeshOptions {
  /// Polygon edges (bit k = edge k) whose end nodes are "shared": no mesh edge may join two
  /// nodes that lie on such edges unless it is itself a piece of the outline. Offending edges
  /// are split by an interior node. (The wing surface needs this: nodes on the leading edge,
  /// tip and trailing edge belong to both surfaces, and an inner edge between two of them would
  /// pinch the upper and lower surfaces together.)
  std::uint8_t shared_edges = 0;
};

/// `corners`: a convex polygon, counter-clockwise, at most 8 corners.
PlanarMesh mesh_convex_polygon(const std::vector<std::array<double, 2>>& corners, const SizeField& size,
                               const PlanarMeshOptions& options = {});

}  // namespace del::mesh
