#include "libdel/solver/flow/flow_mesh.hpp"

#include <set>
#include <utility>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/mesh_reader.hpp"

namespace del::flowrun {

FlowMesh read_flow_mesh(const io::InputFile& mesh, const FlowConditions& c) {
  advfront::MeshData file = advfront::read_mesh(mesh, advfront::MeshParts::with_boundary);
  FlowMesh m;
  m.x = std::move(file.nodes);
  m.tets = std::move(file.tets);
  m.faces.tri = std::move(file.boundary_faces);
  m.faces.tag = std::move(file.boundary_tags);
  DEL_REQUIRE(m.x.rows() > 0 && m.tets.rows() > 0, mesh.path() << ": the mesh has no nodes or no tetrahedra");

  const std::set<int> present(m.faces.tag.begin(), m.faces.tag.end());
  for (const int tag : present) {
    const auto it = c.bc.find(tag);
    DEL_REQUIRE(it != c.bc.end(), mesh.path() << ":/boundary/tags: tag " << tag
                                              << " has no boundary kind; give one with --bc " << tag << "=KIND");
    m.faces.kind_of[tag] = it->second;
  }
  for (const int tag : c.bc_given)
    DEL_REQUIRE(present.count(tag), "boundary kind given for tag " << tag << ", but " << mesh.path()
                                                                   << ":/boundary/tags has no face with that tag");
  return m;
}

Reference resolve_reference(const FlowConditions& c, const std::vector<double>& moment_ref, const io::InputFile* wing) {
  Reference ref;
  ref.area = c.ref_area;
  ref.chord = c.ref_chord;
  Eigen::Vector3d root_le = Eigen::Vector3d::Zero();
  if (wing) {
    const auto pl = wing->root().open_group("planform");
    if (ref.area <= 0) ref.area = pl.attr_double("area");
    if (ref.chord <= 0) ref.chord = pl.attr_double("root_chord");
    const auto outline = pl.read<double>("outline", {4, 2});
    root_le = Eigen::Vector3d(outline[0], outline[1], 0.0);
  }
  DEL_REQUIRE(ref.area > 0, "the reference area is unknown: give --ref-area (m^2) or wing.h5");
  DEL_REQUIRE(ref.chord > 0, "the reference chord is unknown: give --ref-chord (m) or wing.h5");
  if (!moment_ref.empty()) {
    DEL_REQUIRE(moment_ref.size() == 3, "option --moment-ref: expected 3 numbers x y z (m)");
    ref.moment_point = Eigen::Vector3d(moment_ref[0], moment_ref[1], moment_ref[2]);
  } else {
    ref.moment_point = root_le + Eigen::Vector3d(0.25 * ref.chord, 0.0, 0.0);
  }
  return ref;
}

}  // namespace del::flowrun
