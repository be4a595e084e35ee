#pragma once
// Writes the product mesh.h5 (io::schema::mesh, docs/mesh.md) and its XDMF companion.
#include <string>

#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/quality.hpp"
#include "libdel/mesh/advfront/topology.hpp"

namespace del::advfront {

struct MeshInfo {
  int n_fixed_nodes = 0;         ///< leading node block kept in input order
  std::string fixed_block;       ///< "wing" (tunnel mode) or "surface" (surface-input mode)
  double growth = 0, h_max = 0;  ///< sizing used
  std::string resolution;        ///< named resolution or "explicit"
};

/// Every dataset of del.mesh/1 into `out` (not committed).
void write_mesh(const io::OutputFile& out, const TetMesh& m, const Topology& top, const QualityReport& q,
                const MeshInfo& info);

/// XDMF 3 file beside the mesh, naming its datasets by the file's base name (ParaView opens it).
void write_xdmf(const std::string& h5_path, const std::string& xdmf_path, const TetMesh& m, const Topology& top);

}  // namespace del::advfront
