#pragma once
// Test meshes for the flow run, written as del.mesh/1 files (the datasets delrun reads):
// a channel of nx x ny x nz cubes, each split into six tetrahedra (Kuhn split, conforming), with
// the tunnel's face tags (docs/wings.md): 2 inflow x min, 3 outflow x max, 4 y min, 5 y max,
// 6 floor, 7 ceiling, and 1 "wing" on a bump of the floor sin^2 shaped over [x0, x0 + len].
// `mirror`: the lower half z in [-h, 0] is built and reflected to z in [0, h] (the ceiling
// carries the mirrored bump), so the mesh is exactly mirror-symmetric about z = 0.
#include <string>
#include <vector>

#include "libdel/core/arrays.hpp"

namespace del::flowrun::test {

struct ChannelSpec {
  int nx = 24, ny = 2, nz = 6;                      ///< cubes (nz: of the lower half when mirrored)
  double length = 3.0, width = 0.25, height = 1.0;  ///< x in [0, length], y in [0, width], z in [-height, 0 or height]
  double bump_x0 = 1.0, bump_len = 1.0, bump_thickness = 0.0;
  bool mirror = false;
};

struct ChannelMesh {
  Points3 x;
  Tets tet;
  Tris face;
  std::vector<int> tag;
};

[[nodiscard]] ChannelMesh make_channel(const ChannelSpec& spec);

/// Writes the mesh as `schema`/1 (nodes, tets, boundary faces and tags); returns its uuid.
std::string write_mesh_file(const std::string& path, const ChannelMesh& m, const std::string& schema = "del.mesh");

}  // namespace del::flowrun::test
