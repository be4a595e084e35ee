#include "libdel/coupling/aero_loads.hpp"

#include <Eigen/Geometry>

#include "libdel/core/error.hpp"

namespace del::coupling {

void pressure_jumps(const QuadratureHosts& q, const Tris& surface_tris, const std::vector<double>& p,
                    Eigen::VectorXd& dp) {
  const auto n = static_cast<Index>(q.lower_tri.size());
  DEL_CHECK(q.upper_tri.size() == q.lower_tri.size() && q.lower_coords.rows() == n && q.upper_coords.rows() == n,
            "pressure jumps: quadrature hosts of inconsistent sizes");
  dp.resize(n);
  auto at = [&](Index tri, const Rows<3>& c, Index r) {
    double v = 0;
    for (int i = 0; i < 3; ++i) v += c(r, i) * p[static_cast<std::size_t>(surface_tris(tri, i))];
    return v;
  };
  for (Index r = 0; r < n; ++r) {
    const auto ur = static_cast<std::size_t>(r);
    dp(r) = at(q.lower_tri[ur], q.lower_coords, r) - at(q.upper_tri[ur], q.upper_coords, r);
  }
}

void aero_nodal_forces(const QuadratureHosts& q, const TriangleRule& rule, const Tris& surface_tris,
                       const std::vector<double>& p, const Tris& plate_tris, const Points3& plate_x, Points3& forces) {
  constexpr int nk = TriangleRule::n_points;
  DEL_CHECK(q.points.rows() == nk * plate_tris.rows() && forces.rows() == plate_x.rows(),
            "aero loads: arrays of the wrong size");
  Eigen::VectorXd dp;
  pressure_jumps(q, surface_tris, p, dp);
  forces.setZero();
  for (Eigen::Index t = 0; t < plate_tris.rows(); ++t) {
    const Eigen::Vector3d x1 = plate_x.row(plate_tris(t, 0)), x2 = plate_x.row(plate_tris(t, 1)),
                          x3 = plate_x.row(plate_tris(t, 2));
    // |(x2 - x1) x (x3 - x1)| = 2 A, its direction the current normal: n A = cross / 2.
    const Eigen::Vector3d n_area = 0.5 * (x2 - x1).cross(x3 - x1);
    for (int k = 0; k < nk; ++k) {
      const Eigen::RowVector3d f = (rule.weights[static_cast<std::size_t>(k)] * dp(nk * t + k)) * n_area.transpose();
      for (int i = 0; i < 3; ++i)
        forces.row(plate_tris(t, i)) += rule.area_coords[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] * f;
    }
  }
}

}  // namespace del::coupling
