#pragma once
// The closed, tagged boundary triangulation the volume mesher fills, and its readers.
// Tags follow docs/wings.md: 1 wing, 2 inflow, 3 outflow, 4 root wall (y = 0), 5 far wall, 6 floor,
// 7 ceiling; any positive integer is accepted from a file.
#include <string>
#include <vector>

#include "libdel/core/arrays.hpp"

namespace del::advfront {

struct Surface {
  Points3 nodes;          ///< n x 3, metres
  Tris tris;              ///< m x 3, 0-based
  std::vector<int> tags;  ///< m, one per triangle (> 0)
  std::string source;     ///< file it came from (for messages)
};

/// MEDIT .mesh (ASCII): sections Dimension 3, Vertices, Triangles (v1 v2 v3 ref). Other
/// sections (Edges, Tetrahedra, Corners, ...) are skipped. Indices in the file are 1-based.
Surface read_medit(const std::string& path);
/// Gmsh .msh version 2.2 ASCII: $Nodes and $Elements; type-2 elements (triangles) are kept
/// with their first tag (the physical group) as face tag; other element types are skipped.
Surface read_gmsh22(const std::string& path);
/// Chooses the reader by extension (.mesh or .msh).
Surface read_surface(const std::string& path);

/// Writes a MEDIT .mesh of the surface (test fixtures, benchmark input for other meshers).
void write_medit(const Surface& s, const std::string& path);

/// Replaces tags by `map` (pairs from -> to); tags not listed are kept.
void remap_tags(Surface& s, const std::vector<std::pair<int, int>>& map);

}  // namespace del::advfront
