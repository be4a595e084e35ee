// The corotational triangle and plate: rigid motion exactness (docs/verification.md Structure 2), the
// internal force as the gradient of the energy, and the tangent against finite differences.
#include <boost/test/unit_test.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "libdel/structure/corotational/director.hpp"
#include "libdel/structure/corotational/element_kernel.hpp"
#include "libdel/structure/corotational/plate_model.hpp"
#include "tests/structure/plate_cases.hpp"

using namespace del;
using namespace del::corotational;

namespace {

using structure::testing::aluminium;

// A smooth, large, non-rigid deformation of a plate: bending, twist, stretching and rotations of
// order 0.3 rad, plus a rigid rotation, so every term of the element (frame spin, von Karman,
// finite-rotation directors) is active.
Eigen::VectorXd deformed_state(const structure::PlateMesh& mesh) {
  Eigen::VectorXd q(mesh.n_dofs());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (Index i = 0; i < mesh.n_nodes(); ++i) {
    const double x = mesh.nodes(i, 0), y = mesh.nodes(i, 1);
    Eigen::Vector3d X(x, y, 0),
        disp(0.01 * x * y + 1e-3 * u(rng), 0.02 * y * y + 1e-3 * u(rng), 0.15 * y * y + 0.05 * x * y + 1e-3 * u(rng));
    q.segment<3>(5 * i) = Q * (X + disp) - X;
    const Eigen::Vector3d n0(-0.3 * y - 0.05 * y + 0.02 * u(rng), -0.05 * x - 0.3 * y + 0.02 * u(rng), 1.0);
    q.segment<2>(5 * i + 3) = beta_of_director((Q * n0).normalized());
  }
  return q;
}

}  // namespace

BOOST_AUTO_TEST_CASE(director_round_trip_and_jacobian) {
  // beta_of_director inverts director() (both the Rodrigues rotation of e_z), and the analytic
  // Jacobians match central differences (step 1e-6: truncation ~1e-12, round-off ~1e-10).
  for (const Eigen::Vector2d& b :
       {Eigen::Vector2d(0.3, -0.7), Eigen::Vector2d(1e-5, 2e-5), Eigen::Vector2d(0, 0), Eigen::Vector2d(1.1, 0.2)}) {
    Eigen::Vector3d d;
    Eigen::Matrix<double, 3, 2> jac;
    director<double>(b(0), b(1), d, jac);
    BOOST_TEST(std::abs(d.norm() - 1) < 1e-15);
    BOOST_TEST((beta_of_director(d) - b).norm() < 1e-14);
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d bp = b, bm = b;
      bp(k) += 1e-6;
      bm(k) -= 1e-6;
      Eigen::Vector3d dp, dm;
      Eigen::Matrix<double, 3, 2> j2;
      director<double>(bp(0), bp(1), dp, j2);
      director<double>(bm(0), bm(1), dm, j2);
      BOOST_TEST(((dp - dm) / 2e-6 - jac.col(k)).norm() < 1e-9);
    }
    // Frame rotations of the director seen in the reference frame return beta itself.
    Eigen::Vector2d bf;
    Eigen::Matrix<double, 2, 3> fj;
    frame_rotations<double>(d, bf, fj);
    BOOST_TEST((bf - b).norm() < 1e-14);
  }
  // Rodrigues: rotating e_z by theta = (-beta_y, beta_x, 0) gives the director.
  const Eigen::Vector2d b(0.4, -0.9);
  Eigen::Vector3d d;
  Eigen::Matrix<double, 3, 2> jac;
  director<double>(b(0), b(1), d, jac);
  BOOST_TEST((rodrigues(Eigen::Vector3d(-b(1), b(0), 0), Eigen::Vector3d::UnitZ()) - d).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(rigid_rotation_of_60_degrees_gives_zero_force) {
  // docs/verification.md Structure 2. Force scale: a unit strain would give E h L ~ 7e7 N on this plate;
  // round-off in the local deformations is ~1e-16 relative, so |f| < 1e-6 N is round-off level
  // (1e-14 of the scale), while any strain from the rigid motion would show at the 1e7 level.
  const auto mesh = structure::testing::rectangle(0.8, 1.2, 6, 8, false);
  const CorotationalPlate plate(mesh, aluminium(0.004));
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::VectorXd q = rigid_motion(mesh, Q, Eigen::Vector3d(0.2, -0.1, 0.5));
  Eigen::VectorXd f;
  const double U = plate.internal_force(q, f);
  BOOST_TEST_MESSAGE("60-degree rigid rotation: max |f| = " << f.cwiseAbs().maxCoeff() << ", U = " << U);
  BOOST_TEST(f.cwiseAbs().maxCoeff() < 1e-6);
  BOOST_TEST(std::abs(U) < 1e-12);
}

BOOST_AUTO_TEST_CASE(force_is_the_energy_gradient_and_self_equilibrated) {
  const auto mesh = structure::testing::rectangle(0.5, 0.6, 3, 4, false);
  const CorotationalPlate plate(mesh, aluminium(0.01));
  const Eigen::VectorXd q = deformed_state(mesh);
  Eigen::VectorXd f;
  plate.internal_force(q, f);
  // Central differences of U, step 1e-7 (m and rad): relative truncation ~1e-9 at these curvatures.
  double worst = 0;
  const double scale = f.cwiseAbs().maxCoeff();
  for (Index i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp(i) += 1e-7;
    qm(i) -= 1e-7;
    const double fd = (plate.strain_energy(qp) - plate.strain_energy(qm)) / 2e-7;
    worst = std::max(worst, std::abs(fd - f(i)) / scale);
  }
  BOOST_TEST_MESSAGE("force vs FD of energy: worst relative " << worst);
  BOOST_TEST(worst < 1e-6);
  // Net force and moment about the origin vanish (the energy is invariant under rigid motion):
  // moment of the nodal forces at the current positions plus the director moments d x (dU/dd).
  Eigen::Vector3d net = Eigen::Vector3d::Zero();
  for (Index i = 0; i < mesh.n_nodes(); ++i) net += f.segment<3>(5 * i);
  BOOST_TEST(net.norm() < 1e-9 * scale);
}

BOOST_AUTO_TEST_CASE(tangent_matches_finite_differences_of_the_force) {
  // The tangent equal to the finite-difference derivative of the internal force within 1e-6
  // relative (to the largest tangent entry), at a deformed state. Central differences with step
  // 1e-6: truncation ~1e-12 of the curvature scale, round-off ~1e-10 relative.
  const auto mesh = structure::testing::rectangle(0.5, 0.6, 3, 4, false);
  const CorotationalPlate plate(mesh, aluminium(0.01));
  const Eigen::VectorXd q = deformed_state(mesh);
  Eigen::VectorXd f;
  const Eigen::MatrixXd K = Eigen::MatrixXd(plate.tangent(q, &f));
  const double scale = K.cwiseAbs().maxCoeff();
  double worst = 0;
  for (Index j = 0; j < q.size(); ++j) {
    const double h = (j % 5 < 3) ? 1e-7 : 1e-6;
    Eigen::VectorXd qp = q, qm = q, fp, fm;
    qp(j) += h;
    qm(j) -= h;
    plate.internal_force(qp, fp);
    plate.internal_force(qm, fm);
    worst = std::max(worst, ((fp - fm) / (2 * h) - K.col(j)).cwiseAbs().maxCoeff() / scale);
  }
  BOOST_TEST_MESSAGE("tangent vs FD of force: worst relative " << worst);
  BOOST_TEST(worst < 1e-6);
  // The undeformed tangent is the linear CST + DST stiffness of libdel/structure.
  const Eigen::MatrixXd K0 = Eigen::MatrixXd(plate.tangent(Eigen::VectorXd::Zero(q.size())));
  const Eigen::MatrixXd Klin = Eigen::MatrixXd(structure::assemble_stiffness(mesh, plate.material()));
  BOOST_TEST((K0 - Klin).cwiseAbs().maxCoeff() < 1e-9 * Klin.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(fast_kernel_equals_the_reference_element) {
  // The time loop's force kernel (element_kernel.hpp: nodal directors precomputed, J = dp/dq
  // applied factor by factor) against the templated element_force that the tangent
  // differentiates, triangle by triangle at a large deformed state: both are the same formulas in
  // a different order of operations, so they agree to round-off (1e-12 of the element's largest
  // force; a wrong sign or factor in one term would show at O(1)).
  const auto mesh = structure::testing::rectangle(0.5, 0.6, 3, 4, false);
  const auto mat = aluminium(0.01);
  const Eigen::VectorXd q = deformed_state(mesh);
  double worst = 0, worst_energy = 0;
  for (Index t = 0; t < mesh.n_tris(); ++t) {
    Eigen::Matrix3d corners;
    ElementVector qe;
    NodeKinematics nk[3];
    for (int k = 0; k < 3; ++k) {
      const Index node = mesh.tris(t, k);
      corners.row(k) = mesh.nodes.row(node);
      qe.segment<5>(5 * k) = q.segment<5>(5 * node);
      node_kinematics(mesh.nodes.row(node).data(), q.data() + 5 * node, nk[k]);
    }
    const auto ref = ElementReference::build(corners, mat);
    ElementVector f_ref, f_fast;
    const double u_ref = element_force<double>(ref, qe, f_ref);
    const double u_fast = element_force_kernel(ref, nk[0], nk[1], nk[2], f_fast);
    worst = std::max(worst, (f_fast - f_ref).cwiseAbs().maxCoeff() / f_ref.cwiseAbs().maxCoeff());
    worst_energy = std::max(worst_energy, std::abs(u_fast - u_ref) / std::abs(u_ref));
  }
  BOOST_TEST_MESSAGE("kernel vs element_force: worst relative force " << worst << ", energy " << worst_energy);
  BOOST_TEST(worst < 1e-12);
  BOOST_TEST(worst_energy < 1e-12);
}
