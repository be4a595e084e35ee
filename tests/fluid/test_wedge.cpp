// docs/verification.md Flow 4: Mach 2 over a 10 degree wedge. Exact oblique-shock values (theta-beta-M
// relation, NACA Report 1135 / docs/verification.md): beta = 39.31 deg, p2/p1 = 1.706, M2 = 1.641.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "wedge_case.hpp"

using namespace del::fluid::test;

namespace {

/// The oblique-shock relations, written here to check the reference numbers themselves.
void oblique_shock(double m1, double beta, double gamma, double& theta, double& p_ratio, double& m2) {
  const double mn1 = m1 * std::sin(beta);
  theta = std::atan(2.0 / std::tan(beta) * (mn1 * mn1 - 1.0) / (m1 * m1 * (gamma + std::cos(2 * beta)) + 2.0));
  p_ratio = 1.0 + 2.0 * gamma / (gamma + 1.0) * (mn1 * mn1 - 1.0);
  const double mn2 = std::sqrt((1.0 + 0.5 * (gamma - 1.0) * mn1 * mn1) / (gamma * mn1 * mn1 - 0.5 * (gamma - 1.0)));
  m2 = mn2 / std::sin(beta - theta);
}

void check(const WedgeResult& r, double angle_tol_deg, double rel_tol) {
  BOOST_TEST_MESSAGE("wedge " << r.nx << " x 2 x " << r.nz << " (" << r.nodes << " nodes, " << r.steps << " steps, "
                              << r.seconds << " s, residual drop " << r.residual_drop << "): shock angle "
                              << r.shock_angle_deg << " deg, p2/p1 " << r.pressure_ratio << ", M2 "
                              << r.mach_downstream);
  BOOST_TEST(std::abs(r.shock_angle_deg - 39.31) < angle_tol_deg);
  BOOST_TEST(std::abs(r.pressure_ratio / 1.706 - 1.0) < rel_tol);
  BOOST_TEST(std::abs(r.mach_downstream / 1.641 - 1.0) < rel_tol);
}

}  // namespace

BOOST_AUTO_TEST_CASE(reference_values_satisfy_the_oblique_shock_relations) {
  double theta, pr, m2;
  oblique_shock(2.0, 39.31 * M_PI / 180.0, 1.4, theta, pr, m2);
  BOOST_TEST(std::abs(theta * 180.0 / M_PI - 10.0) < 0.01);
  BOOST_TEST(std::abs(pr - 1.706) < 1e-3);
  BOOST_TEST(std::abs(m2 - 1.641) < 1e-3);
}

BOOST_AUTO_TEST_CASE(mach2_wedge_coarse) {
  // docs/verification.md tolerances: 1 degree and 2 %.
  const auto r = run_wedge(60, 30, 2.0, 10.0, 1000, 1.5);
  check(r, 1.0, 0.02);
  // Steady state reached: the density residual fell by at least 1e-6 (local time steps).
  BOOST_TEST(r.residual_drop < 1e-6);
}
