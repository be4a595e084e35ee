#pragma once
// Reads the product mesh.h5 (schema del.mesh/1, docs/mesh.md) that mesh_file.cpp writes: the one
// reader of its node, tetrahedron and boundary datasets, for every program that takes a mesh
// (partition, delrun's flow and coupled runs, advfront --export).
#include <cstdint>
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/io/product.hpp"

namespace del::advfront {

/// The datasets of mesh.h5 a consumer computes with (the rest, edges, faces and quality, are
/// derived data a consumer rebuilds or does not need).
struct MeshData {
  Points3 nodes;                            ///< /nodes, n x 3, m
  Tets tets;                                ///< /tets, t x 4, 0-based rows of `nodes`
  Tris boundary_faces;                      ///< /boundary/faces, b x 3 (empty for MeshParts::volume)
  std::vector<std::int32_t> boundary_tags;  ///< /boundary/tags, b (docs/wings.md: 1 wing, 2..7 walls)
};

/// What to read: the volume alone (partition) or with the tagged boundary (the flow solver).
enum class MeshParts { volume, with_boundary };

/// Reads `mesh` (opened with io::schema::mesh). Fails with Exit::bad_input naming the file and
/// the dataset when a dataset is missing, has the wrong shape, or a tetrahedron or boundary
/// triangle names a node the file does not have.
[[nodiscard]] MeshData read_mesh(const io::InputFile& mesh, MeshParts parts = MeshParts::with_boundary);

}  // namespace del::advfront
