#include "libdel/mesh/medit.hpp"

#include <sstream>

#include "libdel/io/product.hpp"

namespace del::mesh {

void write_medit_surface(const std::string& path, const Points3& nodes, const Tris& tris, int face_tag) {
  std::ostringstream f;
  f.precision(17);
  f << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << nodes.rows() << "\n";
  for (Eigen::Index i = 0; i < nodes.rows(); ++i)
    f << nodes(i, 0) << ' ' << nodes(i, 1) << ' ' << nodes(i, 2) << " 0\n";
  f << "Triangles\n" << tris.rows() << "\n";
  for (Eigen::Index t = 0; t < tris.rows(); ++t)
    f << tris(t, 0) + 1 << ' ' << tris(t, 1) + 1 << ' ' << tris(t, 2) + 1 << ' ' << face_tag << "\n";
  f << "End\n";
  io::write_text_atomically(path, f.str());
}

}  // namespace del::mesh
