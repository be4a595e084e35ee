#pragma once
// The inputs of a flow run: the tetrahedral mesh (mesh.h5, del.mesh/1, docs/mesh.md) as the flow
// solver takes it, and the reference geometry of the force coefficients (options, or wing.h5's
// /planform: half-wing area, root chord, moment about the quarter root chord).
#include <optional>
#include <string>

#include <Eigen/Core>

#include "libdel/fluid/edge_topology.hpp"
#include "libdel/io/product.hpp"
#include "libdel/solver/flow/conditions.hpp"

namespace del::flowrun {

struct FlowMesh {
  Points3 x;
  Tets tets;
  fluid::BoundaryFaces faces;  ///< tags of /boundary/tags, kinds from the conditions
};

/// Reads /nodes, /tets, /boundary/faces and /boundary/tags (advfront::read_mesh); maps every tag to its kind and
/// refuses (exit 3) a tag of the mesh without a kind and a --bc tag the mesh does not have.
[[nodiscard]] FlowMesh read_flow_mesh(const io::InputFile& mesh, const FlowConditions& c);

struct Reference {
  double area = 0, chord = 0;
  Eigen::Vector3d moment_point = Eigen::Vector3d::Zero();
};

/// Area and chord from the conditions, else from wing.h5 /planform (exit 3 when neither); the
/// moment point from the option, else the quarter root chord on the root leading edge
/// (wing.h5 /planform/outline row 0), else (chord/4, 0, 0).
[[nodiscard]] Reference resolve_reference(const FlowConditions& c, const std::vector<double>& moment_ref,
                                          const io::InputFile* wing);

}  // namespace del::flowrun
