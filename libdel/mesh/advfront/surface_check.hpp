#pragma once
// Checks of the boundary triangulation before any volume meshing (each failure is Exit 3 and
// names what and where), and its orientation: afterwards every triangle's normal (right-hand
// rule) points out of the domain.
#include <string>
#include <vector>

#include "libdel/core/log.hpp"
#include "libdel/mesh/advfront/surface.hpp"

namespace del::advfront {

struct SurfaceCheckOptions {
  /// Smallest allowed gap across the domain (between two non-neighbouring parts of the surface
  /// that face each other), as a fraction of the local surface size.
  double min_feature_ratio = 0.15;
};

struct SurfaceReport {
  int components = 0;             ///< closed surface pieces (box, bodies)
  bool flipped = false;           ///< the input was inward-oriented as a whole and was flipped
  double domain_volume = 0;       ///< m^3, outer volume minus enclosed bodies
  double min_feature_ratio = 0;   ///< smallest gap / local size found
  std::vector<double> node_size;  ///< mean incident edge length per surface node, m
};

/// Node coordinates and a short description "node i (x, y, z)" for messages.
std::string where_node(const Surface& s, int i);

/// Watertight, manifold, consistently oriented, no degenerate or self-intersecting triangle,
/// no unused vertex, and no gap smaller than `min_feature_ratio` of the local size. Orients
/// the surface outward from the domain (flipping all triangles when the input is inward).
SurfaceReport check_and_orient(Surface& s, const SurfaceCheckOptions& opt, const Log& log);

}  // namespace del::advfront
