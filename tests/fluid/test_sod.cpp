// docs/verification.md Flow 3: Sod shock tube at t = 0.2 against the exact Riemann solution.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "exact_riemann.hpp"
#include "sod_case.hpp"

using namespace del::fluid::test;

BOOST_AUTO_TEST_CASE(exact_riemann_solution_matches_published_sod_values) {
  // Toro, table 4.2 (test 1 = Sod): p* = 0.30313, u* = 0.92745; and the positions quoted in
  // docs/verification.md (shock 0.850, contact 0.685, rarefaction tail 0.486 at t = 0.2).
  const ExactRiemann e({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  BOOST_TEST(std::abs(e.p_star() - 0.30313) < 1e-5);
  BOOST_TEST(std::abs(e.u_star() - 0.92745) < 1e-5);
  BOOST_TEST(std::abs(0.5 + 0.2 * e.right_shock_speed() - 0.850) < 1e-3);
  BOOST_TEST(std::abs(0.5 + 0.2 * e.u_star() - 0.685) < 1e-3);
  BOOST_TEST(std::abs(0.5 + 0.2 * e.left_tail_speed() - 0.486) < 1e-3);
}

BOOST_AUTO_TEST_CASE(sod_positions_and_l1_convergence) {
  std::vector<SodResult> runs;
  for (int nx : {50, 100, 200}) {
    runs.push_back(run_sod(nx, 1.0));
    const auto& r = runs.back();
    BOOST_TEST_MESSAGE("Sod nx " << r.nx << " (" << r.nodes << " nodes, " << r.seconds << " s): L1(rho) " << r.l1_rho
                                 << ", shock " << r.shock << " (exact " << r.shock_exact << "), contact " << r.contact
                                 << " (" << r.contact_exact << "), tail level " << r.tail << " (" << r.tail_exact
                                 << ")");
    // Shock within two cells (docs/verification.md).
    BOOST_TEST(std::abs(r.shock - r.shock_exact) <= 2.0 * r.h);
  }
  for (std::size_t m = 1; m < runs.size(); ++m) {
    const double order = std::log2(runs[m - 1].l1_rho / runs[m].l1_rho);
    BOOST_TEST_MESSAGE("L1 order " << runs[m - 1].nx << " -> " << runs[m].nx << ": " << order);
    // With discontinuities the L1 error of a shock-capturing scheme falls like h^(1/2..1)
    // (contact smearing dominates); require a clear fall, at least h^0.5.
    BOOST_TEST(order > 0.5);
  }
  const auto& fine = runs.back();
  // The contact is smeared over more cells than the shock (no compression from the characteristics);
  // the mid-level crossing must still be within four cells; the tail-level crossing within three.
  BOOST_TEST(std::abs(fine.contact - fine.contact_exact) <= 4.0 * fine.h);
  BOOST_TEST(std::abs(fine.tail - fine.tail_exact) <= 3.0 * fine.h);
  // Absolute accuracy on the finest default mesh (h = 0.005): the L1 density error of a
  // second-order central scheme with JST dissipation is ~1e-2 at 200 cells; 2e-2 is the bound.
  BOOST_TEST(fine.l1_rho < 2e-2);
}
