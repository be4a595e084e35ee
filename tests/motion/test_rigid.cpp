// Spring motion of an inner "wing" block: rigid translation and rotation carry the whole mesh
// rigidly when the outer boundary follows; with the outer boundary fixed the displacement obeys
// the discrete maximum principle, decays monotonically from the body to the wall, and every
// cell stays positive for a small amplitude.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <Eigen/Geometry>
#include <numbers>

#include "box_tets.hpp"
#include "libdel/motion/spring_mesh.hpp"

using namespace del;
using namespace del::motion;
using namespace del::motion::test;

namespace {

constexpr double h = 0.1;

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// Largest |x_i - expected_i| over all nodes.
double max_error(const Points3& x, const Points3& expected) { return (x - expected).rowwise().norm().maxCoeff(); }

}  // namespace

BOOST_AUTO_TEST_CASE(translation_moves_everything_rigidly_when_the_outer_boundary_is_free) {
  // Free outer boundary: constants are in the kernel of the spring operator on any mesh, so the
  // equilibrium for a translated body is the translated mesh. Perturbed (irregular) mesh.
  auto box = make_box_tets(10, 8, 8, h);
  auto roles = block_roles(box, 4, 6, 3, 5, 3, 5, NodeRole::free);
  perturb(box, roles, h, 0.2, 7);
  const SpringMesh springs(box.x, box.edges, roles, SpringOptions{});
  const Eigen::RowVector3d a(0.031, -0.017, 0.023);
  Points3 x = box.x;
  for (Index n = 0; n < x.rows(); ++n)
    if (roles[static_cast<std::size_t>(n)] == NodeRole::prescribed) x.row(n) += a;
  const auto rep = springs.move(x, 0, 1e-14);
  BOOST_TEST_MESSAGE("translation, free outer boundary: " << rep.sweeps << " sweeps");
  BOOST_TEST(rep.converged);
  Points3 expected = box.x;
  expected.rowwise() += a;
  // Gauss-Seidel error ~ correction / (1 - rho); 1e-14 x |a| per sweep leaves far below 1e-9 |a|.
  BOOST_TEST(max_error(x, expected) < 1e-9 * a.norm());
}

BOOST_AUTO_TEST_CASE(rotation_moves_everything_rigidly_when_the_outer_boundary_follows) {
  // Outer boundary prescribed with the same rigid rotation. On the Kuhn mesh every interior
  // node's stencil is centrally symmetric (edge d and -d, equal lengths, equal stiffness), so
  // sum_j k_ij (x_j - x_i) = 0 and every affine map, rotation included, is an equilibrium.
  auto box = make_box_tets(10, 9, 8, h);
  auto roles = block_roles(box, 4, 6, 3, 5, 3, 5, NodeRole::prescribed);
  const Eigen::Vector3d centre(0.5, 0.4, 0.4);
  const Eigen::Matrix3d r = rotation({0.3, -0.5, 1.0}, 10.0 * std::numbers::pi / 180.0);
  for (const double p : {1.0, 2.0}) {
    SpringOptions opt;
    opt.stiffness_exponent = p;
    const SpringMesh springs(box.x, box.edges, roles, opt);
    Points3 expected(box.x.rows(), 3), x = box.x;
    for (Index n = 0; n < x.rows(); ++n) {
      expected.row(n) = (centre + r * (box.x.row(n).transpose() - centre)).transpose();
      if (roles[static_cast<std::size_t>(n)] == NodeRole::prescribed) x.row(n) = expected.row(n);
    }
    const auto rep = springs.move(x, 0, 1e-14);
    BOOST_TEST_MESSAGE("rotation, outer boundary following, p = " << p << ": " << rep.sweeps << " sweeps, error "
                                                                  << max_error(x, expected) << " m");
    BOOST_TEST(rep.converged);
    BOOST_TEST(max_error(x, expected) < 1e-9 * rep.scale);
  }
}

BOOST_AUTO_TEST_CASE(fixed_outer_boundary_displacement_decays_and_cells_stay_positive) {
  auto box = make_box_tets(12, 10, 10, h);
  const auto roles = block_roles(box, 5, 7, 4, 6, 4, 6, NodeRole::fixed);
  const SpringMesh springs(box.x, box.edges, roles, SpringOptions{});
  const double a = 0.3 * h;  // a small amplitude: 30 % of a cell
  Points3 x = box.x;
  for (Index n = 0; n < x.rows(); ++n)
    if (roles[static_cast<std::size_t>(n)] == NodeRole::prescribed) x(n, 0) += a;
  BOOST_TEST(springs.move(x, 0, 1e-12).converged);
  // Weights are positive and sum to one: each displacement component of a free node lies between
  // the extremes of the boundary data (discrete maximum principle), here [0, a].
  for (Index n = 0; n < x.rows(); ++n) {
    const double d = x(n, 0) - box.x(n, 0);
    BOOST_TEST(d >= -1e-12 * a);
    BOOST_TEST(d <= a * (1 + 1e-12));
  }
  // Along the grid line from the body's face (i = 7) to the outflow wall (i = 12) at mid-height,
  // the displacement falls strictly from a to 0.
  double previous = a;
  for (int i = 8; i <= 12; ++i) {
    const double d = x(box.node(i, 5, 5), 0) - box.x(box.node(i, 5, 5), 0);
    BOOST_TEST_MESSAGE("i = " << i << ": d/a = " << d / a);
    BOOST_TEST(d < previous);
    previous = d;
  }
  BOOST_TEST(previous == 0.0);
  for (Index t = 0; t < box.tets.rows(); ++t) BOOST_TEST(tet_volume(x, box.tets, t) > 0.0);

  // The same for a small rotation (3 degrees about z through the block centre).
  const Eigen::Vector3d centre(0.6, 0.5, 0.5);
  const Eigen::Matrix3d r = rotation({0, 0, 1}, 3.0 * std::numbers::pi / 180.0);
  Points3 y = box.x;
  for (Index n = 0; n < y.rows(); ++n)
    if (roles[static_cast<std::size_t>(n)] == NodeRole::prescribed)
      y.row(n) = (centre + r * (box.x.row(n).transpose() - centre)).transpose();
  BOOST_TEST(springs.move(y, 0, 1e-12).converged);
  for (Index t = 0; t < box.tets.rows(); ++t) BOOST_TEST(tet_volume(y, box.tets, t) > 0.0);
}
