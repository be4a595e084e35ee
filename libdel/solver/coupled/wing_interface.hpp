#pragma once
// The DEL interface between the plate and the flow (docs/method.md section 5), as the coupled stage
// uses it: the wing-surface fluid nodes (the first rows of mesh.h5, in wing.h5 order) placed from
// a plate state, and the aerodynamic load on the plate from the flow's surface pressures.
//
// Kinematics: libdel/coupling's surface_positions with the plate's current node positions and
// directors (corotational/director.hpp). The mesh velocity of these nodes is not taken from the
// plate's rates: the flow needs the velocity of the mesh it sees, and libdel/motion's
// MeshVelocity gives it from the stage positions for all nodes alike (geometric conservation).
// Loads: the net pressure p_lower - p_upper at the 13 Dunavant points of each plate triangle,
// interpolated in the host surface triangles (fixed area coordinates of wing.h5), applied as a
// follower load by corotational::FollowerPressure: the load path of the structure.
#include <Eigen/Core>
#include <vector>

#include "libdel/coupling/wing_reader.hpp"
#include "libdel/fluid/gas.hpp"
#include "libdel/structure/corotational/follower_load.hpp"

namespace del::coupled {

class WingInterface {
 public:
  /// `plate`: the plate mesh (kept by reference); `data`: wing.h5's coupling data.
  WingInterface(const structure::PlateMesh& plate, coupling::WingCouplingData data);

  [[nodiscard]] Index n_surface() const { return static_cast<Index>(data_.surface.nodes.rows()); }

  /// Writes the positions of the wing-surface nodes for displacement q into rows 0..n_surface-1
  /// of x (the mesh positions).
  void place_surface(const Eigen::VectorXd& q, Points3& x);

  /// Nodal load (all 5n freedoms; rotations 0) of the flow state w at plate displacement q.
  /// Pressures are taken at the first n_surface mesh nodes.
  void aero_load(const Eigen::VectorXd& q, const fluid::State& w, double gamma, Eigen::VectorXd& f);

 private:
  const structure::PlateMesh& plate_;
  coupling::WingCouplingData data_;
  corotational::FollowerPressure follower_;
  Points3 plate_x_, directors_, surface_x_;  // work arrays
  std::vector<double> p_;
  Eigen::VectorXd dp_;
};

}  // namespace del::coupled
