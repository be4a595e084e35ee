#include "libdel/structure/corotational/follower_load.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "libdel/core/error.hpp"

namespace del::corotational {

FollowerPressure::FollowerPressure(const structure::PlateMesh& mesh,
                                   const Eigen::Matrix<double, n_load_points, 3>& area_coords,
                                   const Eigen::Matrix<double, n_load_points, 1>& weights)
    : mesh_(mesh), L_(area_coords), w_(weights) {
  for (int k = 0; k < n_load_points; ++k)
    DEL_REQUIRE(std::abs(L_.row(k).sum() - 1) < 1e-12,
                "load rule point " << k << ": area coordinates sum to " << L_.row(k).sum());
  DEL_REQUIRE(std::abs(w_.sum() - 1) < 1e-12, "load rule weights sum to " << w_.sum() << ", not 1");
}

void FollowerPressure::nodal_forces(const Eigen::VectorXd& q, const Eigen::VectorXd& dp, Eigen::VectorXd& f) const {
  DEL_REQUIRE(dp.size() == n_load_points * mesh_.n_tris(),
              "pressure input has " << dp.size() << " values, expected 13 x " << mesh_.n_tris() << " triangles");
  f.setZero(mesh_.n_dofs());
  for (Index t = 0; t < mesh_.n_tris(); ++t) {
    Eigen::Vector3d x[3];
    for (int i = 0; i < 3; ++i) {
      const Index n = mesh_.tris(t, i);
      x[i] = mesh_.nodes.row(n).transpose() + q.segment<3>(5 * n);
    }
    const Eigen::Vector3d half_normal = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]);  // A_current e_z'
    const Eigen::Matrix<double, n_load_points, 1> wp = w_.cwiseProduct(dp.segment<n_load_points>(n_load_points * t));
    const Eigen::Vector3d share = L_.transpose() * wp;  // sum_k w_k dp_k L_i(k)
    for (int i = 0; i < 3; ++i) f.segment<3>(5 * mesh_.tris(t, i)) += share(i) * half_normal;
  }
}

Eigen::Vector3d FollowerPressure::reference_point(Index t, int k) const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) p += L_(k, i) * mesh_.nodes.row(mesh_.tris(t, i)).transpose();
  return p;
}

}  // namespace del::corotational
