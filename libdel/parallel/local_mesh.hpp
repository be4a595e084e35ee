#pragma once
// A rank's piece of the global mesh in the local numbering of its `RankPart` (owned nodes
// first, ghost layers after, partition.hpp), in the form the flow solver runs on
// (libdel/fluid/README.md, "Contract for a rank's fluid mesh"): every tet touching an owned node
// and every boundary face touching an owned node, so that each owned node sees exactly the
// stencil it has in the serial mesh. Plain arrays only: the caller turns the faces and tags into
// the flow's BoundaryFaces (this folder does not depend on the fluid).
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/parallel/partition.hpp"

namespace del::par {

/// Which cells of the rank's part to keep.
enum class LocalCells {
  /// Tets and faces with at least one owned node: the fluid contract with one ghost layer. With
  /// more layers the outer ghosts keep their slots (the exchange lists name them) but no cell.
  touching_owned,
  all_local,  ///< every tet and face whose nodes are all local (for stencils reaching into the ghost layers)
};

struct LocalMesh {
  Index n_owned = 0;
  std::vector<Index> local_to_global;  ///< as in the RankPart
  Points3 x;                           ///< n_local x 3 positions
  Tets tets;                           ///< local connectivity, ascending global tet index
  std::vector<Index> tet_global;       ///< global index of each local tet
  Tris faces;                          ///< local boundary faces, ascending global face index
  std::vector<int> face_tag;           ///< tag of each local face
  std::vector<Index> face_global;      ///< global index of each local face
};

/// The rank's local mesh from the global nodes (n x 3), tets (m x 4), boundary faces (f x 3)
/// with a tag per face, and the rank's part. Refuses (exit 3) sizes that do not match and a
/// part whose tets do not cover the chosen cells (a partition of another mesh).
LocalMesh build_local_mesh(const Points3& nodes, const Tets& tets, const Tris& faces, const std::vector<int>& face_tag,
                           const RankPart& part, LocalCells keep = LocalCells::touching_owned);

}  // namespace del::par
