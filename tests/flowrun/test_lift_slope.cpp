// docs/verification.md Flow 6: the subsonic lift-curve slope of both wings within 10 % of the
// DATCOM/Helmbold estimate; and the transonic FX-35 steady case converges. Runs the
// real chain: wingmesh -> advfront (tunnel mesh) -> steady flow runs. Label `validation` (about
// 3-5 minutes on the 2-core VM).
//
// Estimate (USAF DATCOM section 4.1.3.2, the Helmbold/Polhamus form for straight-tapered wings):
//   CL_alpha = 2 pi A / (2 + sqrt(A^2 beta^2 / kappa^2 (1 + tan^2(Lambda_c/2) / beta^2) + 4)),
//   beta = sqrt(1 - M^2), kappa = 1 (thin-section lift slope 2 pi / beta),
//   tan(Lambda_c/2) = tan(Lambda_LE) - (2 / A) (1 - lambda) / (1 + lambda)   (mid-chord sweep),
// A the full-span aspect ratio, lambda the taper (data/wings/*.toml, from docs/wings.md). The half
// model on the root wall (slip wall = symmetry plane) has the full wing's CL on the half area.
// Tunnel: the free stream is inclined by alpha, which slip floor, ceiling and far wall would
// turn back parallel to themselves (the wing would see no incidence), so tags 5-7 are far-field
// boundaries here (free air); the root wall (4) stays a slip wall. Incidence +-2 deg (the slope
// is the difference quotient, so the small CL of the not-mirror-symmetric mesh at 0 cancels).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "run_fixture.hpp"
#include "tests/support/run_program.hpp"

using namespace del;
using namespace del::flowrun;
using namespace del::flowrun::test;

namespace {

double datcom_lift_slope(double aspect, double le_sweep_deg, double taper, double mach) {
  const double beta2 = 1.0 - mach * mach;
  const double tan_half =
      std::tan(le_sweep_deg * std::numbers::pi / 180.0) - 2.0 / aspect * (1.0 - taper) / (1.0 + taper);
  return 2.0 * std::numbers::pi * aspect /
         (2.0 + std::sqrt(aspect * aspect * beta2 * (1.0 + tan_half * tan_half / beta2) + 4.0));
}

void run(const std::string& cmd) { BOOST_REQUIRE_MESSAGE(::del::test::run_program(cmd) == 0, "failed: " << cmd); }

/// wing.h5 and the coarse tunnel mesh.h5 of a wing file (wing surface at `wing_res`). The
/// tunnel is `coarse` at the growth 0.55 these tests were written with: with the growth chosen
/// for 8 k nodes (0.487 on the FX-35 coarse wing) the steady residual at M 0.5, alpha 2 stalls
/// at a drop of 6e-4 (CL steady to 4 digits) in an undamped high-frequency mode at the leading
/// edge near y = 0.11 m, which twice the fourth-difference dissipation (k4 = 1/128) removes;
/// docs/flow-method.md, known limits.
void make_case(const TempDir& d, const std::string& toml, const std::string& wing_res) {
  const std::string bin = DEL_BIN_DIR;
  run(bin + "/wingmesh " + std::string(DEL_SOURCE_DIR) + "/data/wings/" + toml + " --resolution " + wing_res + " -o " +
      d.file("wing.h5") + " -q");
  run(bin + "/advfront " + d.file("wing.h5") + " --resolution coarse --growth 0.55 -o " + d.file("mesh.h5") + " -q");
}

FlowRunSummary steady(const TempDir& d, double mach, double alpha, double drop, long steps, bool free_air,
                      const std::string& name) {
  FlowRunOptions o;
  o.mesh = d.file("mesh.h5");
  o.wing = d.file("wing.h5");
  o.run_dir = d.file(name);
  o.steady = true;
  o.mach = mach;
  o.alpha_deg = alpha;
  o.density = 0.08;
  o.residual_drop = drop;
  o.max_steps = steps;
  o.history_every = 50;
  if (free_air) o.bc = {"5=far_field", "6=far_field", "7=far_field"};
  const Log log("test", true);
  const FlowRunSummary s = run_flow_case(o, test_provenance(), log);
  BOOST_TEST_MESSAGE(name << ": " << s.n_nodes << " nodes, " << s.end.step << " steps, " << s.seconds << " s, drop "
                          << s.end.residual / s.end.residual_first << ", CL " << s.coef.cl << ", CD " << s.coef.cd
                          << ", CM " << s.coef.cm);
  return s;
}

void check_slope(const std::string& toml, const std::string& wing_res, double aspect, double sweep, double taper) {
  TempDir d("lift_" + toml);
  make_case(d, toml, wing_res);
  const double mach = 0.5, alpha = 2.0;
  // Drop 2e-4: CL is then steady to 3 digits (measured on the FX-35: 0.1132 at drop 2.4e-4,
  // 0.1131 at 1e-5).
  const auto up = steady(d, mach, alpha, 2e-4, 2000, true, "up");
  const auto down = steady(d, mach, -alpha, 2e-4, 2000, true, "down");
  BOOST_TEST(up.end.status == "converged");
  BOOST_TEST(down.end.status == "converged");
  const double slope = (up.coef.cl - down.coef.cl) / (2.0 * alpha * std::numbers::pi / 180.0);
  const double estimate = datcom_lift_slope(aspect, sweep, taper, mach);
  BOOST_TEST_MESSAGE(toml << ": CL_alpha " << slope << " /rad, DATCOM/Helmbold " << estimate << " /rad (A " << aspect
                          << ", LE sweep " << sweep << " deg, taper " << taper << ", M " << mach
                          << "): " << 100.0 * (slope / estimate - 1.0) << " %");
  // docs/verification.md Flow 6: within 10 % (the estimate's own scatter against tests is ~5-10 %).
  BOOST_TEST(std::abs(slope / estimate - 1.0) < 0.10);
}

}  // namespace

BOOST_AUTO_TEST_CASE(fx35_lift_slope_matches_datcom) {
  check_slope("fx35-tdt.toml", "coarse", 2.67, 35.0, 0.245);  // docs/wings.md planform table
}

BOOST_AUTO_TEST_CASE(fwing_lift_slope_matches_datcom) {
  // The tiny wing surface in the coarse tunnel (the coarse wing surface did not close in the
  // mesher when this test was written; it does now, the test keeps its case).
  check_slope("fwing-tdt.toml", "tiny", 3.457, 27.0, 0.3866);
}

BOOST_AUTO_TEST_CASE(fx35_transonic_steady_run_converges) {
  // The transonic steady case: Mach 0.93, rho 0.08, air (a 340.29), the tunnel as docs/wings.md (slip walls). Measured
  // (docs/flow-method.md): drop 1e-8 in 1105 steps; the old flux-only walls stalled at 5e-3 on
  // the tiny mesh. Asked here: five orders within 1500 steps.
  TempDir d("m093");
  make_case(d, "fx35-tdt.toml", "coarse");
  const auto s = steady(d, 0.93, 0.0, 1e-5, 1500, false, "run");
  BOOST_TEST(s.end.status == "converged");
  BOOST_TEST(std::abs(s.coef.cl) < 2e-3);  // symmetric wing at zero incidence (mesh not mirrored)
}
