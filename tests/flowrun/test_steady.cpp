// (b) A mirror-symmetric body at zero incidence has zero lift to round-off (docs/verification.md Flow 5)
// and (e) steady convergence on a small bump channel reaches the requested residual drop.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "channel_mesh.hpp"
#include "libdel/fluid/gas.hpp"
#include "run_fixture.hpp"

using namespace del;
using namespace del::flowrun;
using namespace del::flowrun::test;

BOOST_AUTO_TEST_CASE(symmetric_body_at_zero_incidence_has_zero_lift) {
  TempDir d("symmetric");
  // floor bump and its mirror image on the ceiling, both tag 1 (the body)
  // 6 % of the bump length
  const ChannelSpec spec{.nx = 24, .nz = 5, .bump_thickness = 0.06, .mirror = true};
  const auto mesh = make_channel(spec);
  write_mesh_file(d.file("mesh.h5"), mesh);
  const Log log("test", true);
  FlowRunOptions o = base_options(d.file("mesh.h5"), d.file("run"));
  o.steady = true;
  o.mach = 0.6;
  o.max_steps = 300;
  const FlowRunSummary s = run_flow_case(o, test_provenance(), log);

  const io::InputFile flow(s.flow_file, del::io::schema::flow);
  const auto cp = flow.root().read<double>("surface/cp");
  const auto xs = flow.root().read<double>("surface/x");
  double cp_max = 0;
  for (const double v : cp) cp_max = std::max(cp_max, std::abs(v));
  // Each half of the body carries a lift of order cp_max * (its planform / ref area); the sum
  // cancels by symmetry up to the round-off of summing ~1e2 face loads in different orders.
  double half_lift = 0;  // |force| on the lower half alone, from the surface Cp (trapezoid per face)
  const auto tri = flow.root().read<std::int32_t>("surface/tris");
  for (std::size_t f = 0; f < tri.size() / 3; ++f) {
    const auto i = static_cast<std::size_t>(tri[3 * f]), j = static_cast<std::size_t>(tri[3 * f + 1]),
               k = static_cast<std::size_t>(tri[3 * f + 2]);
    if (xs[3 * i + 2] > 0 || xs[3 * j + 2] > 0 || xs[3 * k + 2] > 0) continue;
    const Eigen::Vector3d a(xs[3 * i], xs[3 * i + 1], xs[3 * i + 2]), b(xs[3 * j], xs[3 * j + 1], xs[3 * j + 2]),
        c(xs[3 * k], xs[3 * k + 1], xs[3 * k + 2]);
    half_lift += 0.5 * (b - a).cross(c - a).z() * (cp[i] + cp[j] + cp[k]) / 3.0;
  }
  BOOST_TEST_MESSAGE("symmetric body: CL " << s.coef.cl << ", one half alone " << half_lift << ", max |Cp| " << cp_max
                                           << ", residual drop " << s.end.residual / s.end.residual_first);
  BOOST_TEST(cp_max > 0.05);                // the flow is not trivial
  BOOST_TEST(std::abs(half_lift) > 1e-3);   // each half is lifted
  BOOST_TEST(std::abs(s.coef.cl) < 1e-12);  // the sum is zero to round-off
  // Cp at mirror nodes agrees: pair each lower node with its mirror (same x, y, -z).
  double worst = 0;
  for (std::size_t i = 0; i < cp.size(); ++i) {
    if (xs[3 * i + 2] >= 0) continue;
    for (std::size_t j = 0; j < cp.size(); ++j)
      if (std::abs(xs[3 * j] - xs[3 * i]) < 1e-12 && std::abs(xs[3 * j + 1] - xs[3 * i + 1]) < 1e-12 &&
          std::abs(xs[3 * j + 2] + xs[3 * i + 2]) < 1e-12)
        worst = std::max(worst, std::abs(cp[i] - cp[j]));
  }
  BOOST_TEST(worst < 1e-11);
}

BOOST_AUTO_TEST_CASE(steady_run_reaches_the_requested_residual_drop) {
  TempDir d("steady");
  FlowRunOptions o = channel_run(d, 24, 6, 0.05);
  const Log log("test", true);
  o.steady = true;
  o.mach = 0.5;
  o.max_steps = 4000;
  o.residual_drop = 1e-5;
  const FlowRunSummary s = run_flow_case(o, test_provenance(), log);
  const double drop = s.end.residual / s.end.residual_first;
  BOOST_TEST_MESSAGE("bump channel " << s.n_nodes << " nodes: " << s.end.status << " in " << s.end.step
                                     << " steps, drop " << drop << ", " << s.seconds << " s, CL " << s.coef.cl << " CD "
                                     << s.coef.cd);
  BOOST_TEST(s.end.status == "converged");
  BOOST_TEST(drop <= 1e-5);
  BOOST_TEST(s.end.step < 4000);

  // Steady state conserves mass: the inflow and outflow mass fluxes (nodal rho u_x integrated
  // over the x faces) agree. Tolerance 1e-3: the nodal trapezoid is not the scheme's boundary
  // flux (which uses the far-field states), and the residual is 1e-5 of its start, not zero.
  const io::InputFile flow(s.flow_file, del::io::schema::flow);
  const auto w = flow.root().read<double>("flow/W");
  const auto x = flow.root().read<double>("mesh/nodes");
  const io::InputFile mesh(d.file("mesh.h5"), del::io::schema::mesh);
  const auto faces = mesh.root().read<std::int32_t>("boundary/faces");
  const auto tags = mesh.root().read<std::int32_t>("boundary/tags");
  double flux[2] = {0, 0};
  for (std::size_t f = 0; f < tags.size(); ++f) {
    if (tags[f] != 2 && tags[f] != 3) continue;
    Eigen::Vector3d p[3];
    double m = 0;
    for (int q = 0; q < 3; ++q) {
      const auto v = static_cast<std::size_t>(faces[3 * f + static_cast<std::size_t>(q)]);
      p[q] = Eigen::Vector3d(x[3 * v], x[3 * v + 1], x[3 * v + 2]);
      m += w[5 * v + 1] / 3.0;
    }
    flux[tags[f] - 2] += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm() * m;
  }
  BOOST_TEST_MESSAGE("mass flux in " << flux[0] << ", out " << flux[1]);
  BOOST_TEST(std::abs(flux[0] - flux[1]) / flux[0] < 1e-3);
}
