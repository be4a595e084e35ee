#pragma once
// mesh.h5 back out to the formats the import reads: Gmsh .msh 2.2 / 4.1 (ASCII or binary) and
// SU2 .su2, for round-trip tests and for running another solver on exactly the same mesh.
// Boundary groups are the face tags, named as docs/wings.md names them (tag_map.hpp: wing, inflow,
// ..., ceiling; tag_N otherwise); coordinates are written so that they read back bit for bit.
#include <string>

#include "libdel/mesh/import/volume_mesh.hpp"

namespace del::meshimport {

/// Nodes, cells, boundary faces and their tags of a mesh.h5 (del.mesh/1) as a VolumeMesh
/// whose groups are the face tags.
VolumeMesh read_mesh_h5(const std::string& path);

/// Gmsh .msh, version "2.2" or "4.1": one physical surface per face tag (physical number =
/// tag, named), the cells in one physical volume 'fluid'. Triangles grouped by tag in order
/// of first appearance, each group in mesh order; nodes and cells in mesh order.
void write_gmsh(const VolumeMesh& m, const std::string& path, const std::string& version, bool binary);

/// SU2 native ASCII: NDIME= 3, the cells (VTK 10), the points, one marker per face tag (its
/// name), in the same orders as write_gmsh.
void write_su2(const VolumeMesh& m, const std::string& path);

/// By extension (.msh: Gmsh `version`, `binary`; .su2). Written atomically (temporary, rename).
void write_volume_mesh(const VolumeMesh& m, const std::string& path, const std::string& version = "4.1",
                       bool binary = false);

}  // namespace del::meshimport
