// Follower pressure load (docs/method.md section 5): consistent nodal loads, exact total force and
// moment, and a load that turns with the plate.
#include <boost/test/unit_test.hpp>
#include <Eigen/Geometry>

#include "libdel/coupling/dunavant.hpp"
#include "libdel/structure/corotational/follower_load.hpp"
#include "tests/structure/plate_cases.hpp"

using namespace del;
using namespace del::corotational;

namespace {

FollowerPressure make_load(const structure::PlateMesh& mesh) {
  const auto& rule = coupling::dunavant13();
  Eigen::Matrix<double, n_load_points, 3> L;
  Eigen::Matrix<double, n_load_points, 1> w;
  for (int k = 0; k < n_load_points; ++k) {
    for (int i = 0; i < 3; ++i) L(k, i) = rule.area_coords[k][i];
    w(k) = rule.weights[k];
  }
  return FollowerPressure(mesh, L, w);
}

}  // namespace

BOOST_AUTO_TEST_CASE(uniform_pressure_gives_the_consistent_linear_load) {
  // On the flat plate a uniform p gives f_w,i = p sum over the node's triangles of A/3 (the
  // consistent load of linear shape functions, integral of L_i = A/3), no in-plane force.
  // Tolerance 1e-12 relative: the rule integrates L_i exactly (degree 7 >= 1), round-off only.
  const auto mesh = structure::testing::wing(structure::testing::fx35, 5, 4);
  const auto load = make_load(mesh);
  const double p = 1234.5;
  Eigen::VectorXd f, expected = Eigen::VectorXd::Zero(mesh.n_dofs());
  load.nodal_forces(Eigen::VectorXd::Zero(mesh.n_dofs()), Eigen::VectorXd::Constant(13 * mesh.n_tris(), p), f);
  for (Index t = 0; t < mesh.n_tris(); ++t) {
    const double a = structure::triangle_area(mesh.corners(t));
    for (int i = 0; i < 3; ++i) expected(5 * mesh.tris(t, i) + 2) += p * a / 3;
  }
  BOOST_TEST((f - expected).cwiseAbs().maxCoeff() < 1e-12 * expected.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(total_force_and_moment_are_preserved) {
  // A cubic pressure field on a deformed plate: the nodal forces' resultant and moment about the
  // origin equal the rule's integral of dp n dA and of x dp n dA over the current triangles (the
  // element's flat current shape), to round-off (1e-12 relative).
  const auto mesh = structure::testing::wing(structure::testing::fx35, 4, 4);
  const auto load = make_load(mesh);
  const auto& rule = coupling::dunavant13();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(mesh.n_dofs());
  for (Index i = 0; i < mesh.n_nodes(); ++i) {
    const double x = mesh.nodes(i, 0), y = mesh.nodes(i, 1);
    q.segment<3>(5 * i) << 0.01 * y, -0.02 * x * y, 0.1 * y * y + 0.03 * x * y;
  }
  Eigen::VectorXd dp(13 * mesh.n_tris());
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), Mo = Eigen::Vector3d::Zero();
  for (Index t = 0; t < mesh.n_tris(); ++t) {
    Eigen::Vector3d x[3];
    for (int i = 0; i < 3; ++i) x[i] = mesh.nodes.row(mesh.tris(t, i)).transpose() + q.segment<3>(5 * mesh.tris(t, i));
    const Eigen::Vector3d an = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]);
    for (int k = 0; k < 13; ++k) {
      const Eigen::Vector3d X = load.reference_point(t, k);
      const double v = 1000 + 300 * X(0) - 200 * X(1) * X(1) + 50 * X(0) * X(0) * X(1);
      dp(13 * t + k) = v;
      Eigen::Vector3d xk = Eigen::Vector3d::Zero();
      for (int i = 0; i < 3; ++i) xk += rule.area_coords[k][i] * x[i];
      F += rule.weights[k] * v * an;
      Mo += rule.weights[k] * v * xk.cross(an);
    }
  }
  Eigen::VectorXd f;
  load.nodal_forces(q, dp, f);
  Eigen::Vector3d Fn = Eigen::Vector3d::Zero(), Mn = Eigen::Vector3d::Zero();
  for (Index i = 0; i < mesh.n_nodes(); ++i) {
    const Eigen::Vector3d xi = mesh.nodes.row(i).transpose() + q.segment<3>(5 * i);
    Fn += f.segment<3>(5 * i);
    Mn += xi.cross(f.segment<3>(5 * i));
  }
  BOOST_TEST((Fn - F).norm() < 1e-12 * F.norm());
  BOOST_TEST((Mn - Mo).norm() < 1e-12 * Mo.norm());
}

BOOST_AUTO_TEST_CASE(load_rotates_with_the_plate) {
  // Under a rigid rotation Q (and translation) the follower load of a given dp field is Q times the
  // load on the flat plate, node by node (1e-12 relative: round-off).
  const auto mesh = structure::testing::wing(structure::testing::fx35, 4, 3);
  const auto load = make_load(mesh);
  Eigen::VectorXd dp(13 * mesh.n_tris());
  for (Index i = 0; i < dp.size(); ++i) dp(i) = 500 + 100 * std::sin(0.3 * static_cast<double>(i));
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  Eigen::VectorXd f0, f1;
  load.nodal_forces(Eigen::VectorXd::Zero(mesh.n_dofs()), dp, f0);
  load.nodal_forces(rigid_motion(mesh, Q, Eigen::Vector3d(0.1, 0.2, 0.3)), dp, f1);
  double worst = 0;
  for (Index i = 0; i < mesh.n_nodes(); ++i)
    worst = std::max(worst, (f1.segment<3>(5 * i) - Q * f0.segment<3>(5 * i)).norm());
  BOOST_TEST(worst < 1e-12 * f0.cwiseAbs().maxCoeff());
}
