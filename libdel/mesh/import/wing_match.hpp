#pragma once
// The wing of an imported mesh against wing.h5 (docs/wing.md): the nodes of the wing-tagged
// (tag 1) boundary triangles must be exactly the wing-surface nodes, matched one to one by
// position, so that the coupled solver can move them with the structure. A match puts them
// first, in wing.h5 order, with wing.h5's coordinates, as a generated (tunnel-mode) mesh has.
#include <array>
#include <vector>

#include "libdel/mesh/import/volume_mesh.hpp"

namespace del::meshimport {

struct WingSurfaceRef {
  std::vector<Vec3> nodes;               ///< wing.h5 /surface/nodes
  std::vector<std::array<int, 3>> tris;  ///< wing.h5 /surface/tris (normals out of the wing)
  std::string source;                    ///< path, for messages
};

struct WingMatch {
  std::vector<int> mesh_node;   ///< row of the mesh node matching wing-surface node i
  double worst_distance = 0;    ///< largest |mesh node - wing node| over the matches, m
  bool same_triangles = false;  ///< the wing-tagged triangles are wing.h5's triangles
  double tolerance = 0;         ///< m, as used
};

/// Default matching tolerance: 1e-9 of the wing's bounding-box diagonal. Gmsh writes
/// coordinates with 16 significant digits, so a node it kept is within ~1e-15 of its place;
/// any other wing-surface node is at least one surface edge (~1e-3 of the wing) away.
double default_match_tolerance(const WingSurfaceRef& w);

/// Matches (exit 3 on a mismatch, with the worst distance and where: a wing node with no mesh
/// node within `tol`, a wing-tagged mesh node with no wing node, or two wing nodes on one).
WingMatch match_wing(const VolumeMesh& m, const std::vector<int>& tags, const WingSurfaceRef& w, double tol);

}  // namespace del::meshimport
