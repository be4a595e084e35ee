#pragma once
// A tetrahedral volume mesh as a file gives it, before any check: nodes, cells, the boundary
// triangles with the group (Gmsh physical group, SU2 marker) each belongs to, and the names of
// the groups. Readers fill it; tag_map.hpp turns groups into the face tags of docs/wings.md;
// checks.hpp validates and orients it; import_mesh.hpp makes mesh.h5 of it.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "libdel/mesh/advfront/geometry.hpp"

namespace del::meshimport {

using advfront::Vec3;

struct VolumeMesh {
  std::vector<Vec3> nodes;                 ///< m, 0-based in file order
  std::vector<long long> node_ids;         ///< the file's id of each node (messages), 1-based for Gmsh
  std::vector<std::array<int, 4>> tets;    ///< as in the file (orientation not yet checked)
  std::vector<std::array<int, 3>> tris;    ///< boundary triangles as in the file
  std::vector<int> tri_group;              ///< group number of each triangle
  std::map<int, std::string> group_names;  ///< group number -> name ("" when the file names none)
  std::string source;                      ///< path read
  std::string format;                      ///< e.g. "gmsh 4.1 binary", "su2"
  std::string sha256;                      ///< checksum of the file read (lineage)
};

/// Gmsh .msh 2.2 or 4.1, ASCII or binary. Tetrahedra (type 4) and triangles (type 2) are
/// kept, points and lines skipped, any other element type refused (exit 3) naming each type
/// and how many. Triangles carry their physical group (4.1: the first physical tag of their
/// entity, else the entity tag; 2.2: the first element tag, else the second, the entity).
VolumeMesh read_gmsh(const std::string& path);

/// SU2 native ASCII mesh: NDIME= 3, NELEM (VTK type 10 tetrahedra only; 12 hexahedra, 13
/// prisms, 14 pyramids refused naming how many), NPOIN, NMARK with MARKER_TAG / MARKER_ELEMS
/// of triangles (type 5). Group number = marker position + 1, name = MARKER_TAG.
VolumeMesh read_su2(const std::string& path);

/// By extension: .msh -> read_gmsh, .su2 -> read_su2.
VolumeMesh read_volume_mesh(const std::string& path);

}  // namespace del::meshimport
