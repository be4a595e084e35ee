#include "libdel/solver/coupled/wing_interface.hpp"

#include "libdel/core/error.hpp"
#include "libdel/coupling/aero_loads.hpp"
#include "libdel/coupling/surface_motion.hpp"
#include "libdel/structure/corotational/director.hpp"

namespace del::coupled {
namespace {

corotational::FollowerPressure make_follower(const structure::PlateMesh& plate, const coupling::TriangleRule& rule) {
  Eigen::Matrix<double, corotational::n_load_points, 3> L;
  Eigen::Matrix<double, corotational::n_load_points, 1> w;
  for (int k = 0; k < corotational::n_load_points; ++k) {
    for (int i = 0; i < 3; ++i) L(k, i) = rule.area_coords[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
    w(k) = rule.weights[static_cast<std::size_t>(k)];
  }
  return corotational::FollowerPressure(plate, L, w);
}

}  // namespace

WingInterface::WingInterface(const structure::PlateMesh& plate, coupling::WingCouplingData data)
    : plate_(plate), data_(std::move(data)), follower_(make_follower(plate, data_.rule)) {
  DEL_REQUIRE(data_.n_plate_nodes == plate.n_nodes() && data_.n_plate_tris == plate.n_tris(),
              "wing.h5: the coupling data are for a plate of " << data_.n_plate_nodes << " nodes / "
                                                               << data_.n_plate_tris << " triangles, /structure has "
                                                               << plate.n_nodes() << " / " << plate.n_tris());
  plate_x_.resize(plate.n_nodes(), 3);
  directors_.resize(plate.n_nodes(), 3);
  surface_x_.resize(n_surface(), 3);
  p_.resize(static_cast<std::size_t>(n_surface()));
  dp_.resize(corotational::n_load_points * plate.n_tris());
}

void WingInterface::place_surface(const Eigen::VectorXd& q, Points3& x) {
  DEL_CHECK(x.rows() >= n_surface(), "mesh has fewer nodes than the wing surface");
  for (Index i = 0; i < plate_.n_nodes(); ++i) {
    const auto j = 5 * i;
    plate_x_.row(i) = plate_.nodes.row(i) + q.segment<3>(j).transpose();
    directors_.row(i) = corotational::director_value(q(j + 3), q(j + 4)).transpose();
  }
  coupling::surface_positions(data_.node_hosts, plate_.tris, plate_x_, directors_, surface_x_);
  x.topRows(n_surface()) = surface_x_;
}

void WingInterface::aero_load(const Eigen::VectorXd& q, const fluid::State& w, double gamma, Eigen::VectorXd& f) {
  const Index ns = n_surface();
  for (Index i = 0; i < ns; ++i) {
    const double rho = w(0, i);
    const double ke = 0.5 * (w(1, i) * w(1, i) + w(2, i) * w(2, i) + w(3, i) * w(3, i)) / rho;
    p_[static_cast<std::size_t>(i)] = (gamma - 1.0) * (w(4, i) - ke);
  }
  coupling::pressure_jumps(data_.quadrature, data_.surface.tris, p_, dp_);
  follower_.nodal_forces(q, dp_, f);
}

}  // namespace del::coupled
