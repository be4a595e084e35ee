// Natural modes (docs/verification.md Structure 2 and 3): a free plate has exactly six zero-frequency
// modes; the modes are M-orthonormal and K-orthogonal; the cantilever square plate of Leissa on a
// coarse mesh (the converged-mesh version is the validation test test_leissa.cpp) with its labels.
#include <Eigen/Eigenvalues>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "libdel/structure/eigensolver.hpp"
#include "libdel/structure/modes.hpp"
#include "leissa.hpp"
#include "plate_cases.hpp"

using namespace del::structure;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(free_plate_has_exactly_six_rigid_body_modes) {
  const PlateMesh m = testing::trapezoid(1.0, 0.4, 0.9, 0.5, 5, 6, false);
  const PlateMaterial mat = testing::aluminium(0.004);
  const SparseMatrix k = assemble_stiffness(m, mat), mass = assemble_mass(m, mat);
  const EigenPairs p = lowest_eigenpairs(k, mass, 10);
  const double first_elastic = p.values(6);
  BOOST_TEST(first_elastic > 0);
  for (int i = 0; i < 6; ++i)
    BOOST_TEST(std::abs(p.values(i)) < 1e-9 * first_elastic, "lambda_" << i << " = " << p.values(i));
  BOOST_TEST_MESSAGE("free plate: |lambda_1..6| <= " << p.values.head(6).cwiseAbs().maxCoeff()
                                                     << ", lambda_7 = " << first_elastic << " rad^2/s^2");
}

BOOST_AUTO_TEST_CASE(modes_are_mass_orthonormal_and_stiffness_orthogonal) {
  const PlateMesh m = testing::wing(testing::fx35, 6, 6);
  const PlateMaterial mat = testing::aluminium(testing::fx35.tunnel_thickness);
  const DofMap dofs = DofMap::clamped(m);
  const SparseMatrix k = restrict(assemble_stiffness(m, mat), dofs), mass = restrict(assemble_mass(m, mat), dofs);
  const EigenPairs p = lowest_eigenpairs(k, mass, 8);
  const Eigen::MatrixXd mm = p.vectors.transpose() * (mass * p.vectors);
  const Eigen::MatrixXd kk = p.vectors.transpose() * (k * p.vectors);
  BOOST_TEST((mm - Eigen::MatrixXd::Identity(8, 8)).cwiseAbs().maxCoeff() < 1e-10);
  BOOST_TEST((kk - Eigen::MatrixXd(p.values.asDiagonal())).cwiseAbs().maxCoeff() < 1e-9 * p.values(7));
  for (int i = 1; i < 8; ++i) BOOST_TEST(p.values(i) >= p.values(i - 1));
  // Each pair satisfies K phi = lambda M phi.
  for (int i = 0; i < 8; ++i)
    BOOST_TEST((k * p.vectors.col(i) - p.values(i) * (mass * p.vectors.col(i))).norm() <
               1e-8 * p.values(i) * (mass * p.vectors.col(i)).norm());

  // The block-by-block solution (membrane and bending apart) equals a dense solution of the whole
  // pencil (Eigen's, independent of LAPACK and of the splitting).
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> whole(Eigen::MatrixXd(k), Eigen::MatrixXd(mass),
                                                                        Eigen::EigenvaluesOnly);
  const PlateModes modes = plate_modes(m, mat, 8);
  for (int i = 0; i < 8; ++i) {
    // Round-off of either solver: eps times the largest eigenvalue (the rotary-inertia modes).
    BOOST_TEST(std::abs(p.values(i) - whole.eigenvalues()(i)) < 1e-13 * whole.eigenvalues().maxCoeff());
    BOOST_TEST(modes.omega(i) * modes.omega(i) == p.values(i), tt::tolerance(1e-12));
    BOOST_TEST(modes.generalised_mass(i) == 1.0, tt::tolerance(1e-10));
  }
}

BOOST_AUTO_TEST_CASE(leissa_cantilever_square_plate_coarse) {
  // 12 x 12 cells; the unit suite's tolerance is 3 % (the validation suite: 1 % at 32 x 32).
  const auto rows = leissa::run({8, 12});
  for (std::size_t i = 0; i < leissa::reference.size(); ++i) {
    BOOST_TEST_CONTEXT("mode " << i + 1 << " (" << leissa::labels[i] << ")") {
      BOOST_TEST(std::abs(rows[1].error[i]) < 0.03);
      BOOST_TEST(leissa::converging(rows[0].error[i], rows[1].error[i], i));
      BOOST_TEST(rows[1].label[i] == leissa::labels[i]);
    }
  }
}
