// The finer versions of docs/verification.md Flow 3 and 4 (label `validation`: tens of seconds).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "sod_case.hpp"
#include "wedge_case.hpp"

using namespace del::fluid::test;

BOOST_AUTO_TEST_CASE(sod_fine_meshes) {
  std::vector<SodResult> runs;
  for (int nx : {200, 400, 800}) {
    runs.push_back(run_sod(nx, 1.0));
    const auto& r = runs.back();
    BOOST_TEST_MESSAGE("Sod nx " << r.nx << " (" << r.nodes << " nodes, " << r.seconds << " s): L1(rho) " << r.l1_rho
                                 << ", shock " << r.shock << " (exact " << r.shock_exact << "), contact " << r.contact
                                 << " (" << r.contact_exact << "), tail level " << r.tail << " (" << r.tail_exact
                                 << ")");
    BOOST_TEST(std::abs(r.shock - r.shock_exact) <= 2.0 * r.h);      // docs/verification.md: two cells
    BOOST_TEST(std::abs(r.contact - r.contact_exact) <= 6.0 * r.h);  // smeared contact, see test_sod.cpp
  }
  for (std::size_t m = 1; m < runs.size(); ++m) {
    const double order = std::log2(runs[m - 1].l1_rho / runs[m].l1_rho);
    BOOST_TEST_MESSAGE("L1 order " << runs[m - 1].nx << " -> " << runs[m].nx << ": " << order);
    BOOST_TEST(order > 0.5);  // as in test_sod.cpp
  }
}

BOOST_AUTO_TEST_CASE(sod_lumped_mass) {
  // The lumped-mass option on the same case: same positions, somewhat larger L1 error
  // (more phase error at the discontinuities), still within the default test's bounds.
  const auto r = run_sod(200, 1.0, true);
  BOOST_TEST_MESSAGE("Sod lumped nx 200: L1(rho) " << r.l1_rho << ", shock " << r.shock << ", contact " << r.contact);
  BOOST_TEST(std::abs(r.shock - r.shock_exact) <= 2.0 * r.h);
  BOOST_TEST(r.l1_rho < 2e-2);
}

BOOST_AUTO_TEST_CASE(sod_perturbed_mesh) {
  // Irregular tets (the tube's centre line moved by up to 20 % of a cell): same bounds as the
  // regular mesh; stations still average the nodes of one x index (position error < 0.2 h).
  const auto r = run_sod(200, 1.0, false, 0.2);
  BOOST_TEST_MESSAGE("Sod perturbed nx 200: L1(rho) " << r.l1_rho << ", shock " << r.shock << ", contact "
                                                      << r.contact);
  BOOST_TEST(std::abs(r.shock - r.shock_exact) <= 2.0 * r.h);
  BOOST_TEST(r.l1_rho < 2e-2);
}

BOOST_AUTO_TEST_CASE(mach2_wedge_fine) {
  const auto r = run_wedge(120, 60, 2.0, 10.0, 3000, 1.5);
  BOOST_TEST_MESSAGE("wedge " << r.nx << " x 2 x " << r.nz << " (" << r.nodes << " nodes, " << r.steps << " steps, "
                              << r.seconds << " s, residual drop " << r.residual_drop << "): shock angle "
                              << r.shock_angle_deg << " deg, p2/p1 " << r.pressure_ratio << ", M2 "
                              << r.mach_downstream);
  // docs/verification.md tolerances: 1 degree and 2 %.
  BOOST_TEST(std::abs(r.shock_angle_deg - 39.31) < 1.0);
  BOOST_TEST(std::abs(r.pressure_ratio / 1.706 - 1.0) < 0.02);
  BOOST_TEST(std::abs(r.mach_downstream / 1.641 - 1.0) < 0.02);
  BOOST_TEST(r.residual_drop < 1e-6);
}
