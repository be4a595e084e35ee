// Spatial and temporal accuracy on smooth flow: a small acoustic pulse (linear regime) running
// down a tube against the exact linear solution p = p0 + A f(x - (u0 + a) t). The P1 Galerkin
// scheme with the consistent mass and fourth-difference dissipation (an O(h^3) term) must
// converge at second order or better as the mesh and the step are refined together.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "box_mesh.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/comm.hpp"

using namespace del;
using namespace del::fluid;

namespace {

/// Max-norm error of the pressure perturbation relative to its amplitude at t_end.
double pulse_error(int nx, bool lumped, bool wall_projection) {
  const double gamma = 1.4, amp = 1e-5, sigma = 0.08, u0 = 0.2, t_end = 0.3, x0 = 0.3;
  const double h = 1.0 / nx;
  auto mesh = test::make_box(nx, 3, 3, {0, 0, 0}, {1.0, 3 * h, 3 * h});
  test::set_all_sides(mesh, BoundaryKind::slip_wall);
  mesh.faces.kind_of[test::x_min] = BoundaryKind::far_field;
  mesh.faces.kind_of[test::x_max] = BoundaryKind::far_field;
  const FreeStream fs{1.0, Eigen::Vector3d(u0, 0, 0), 1.0 / gamma};  // a = 1
  FlowOptions opt;
  opt.lumped_mass = lumped;
  opt.wall_projection = wall_projection;
  par::SingleRank comm;
  FlowSolver s(build_edge_topology(mesh.x, mesh.tet, mesh.faces), fs, opt, comm, comm);
  s.set_mesh(mesh.x);
  auto shape = [&](double x) { return std::exp(-(x * x) / (2 * sigma * sigma)); };
  State w(5, mesh.x.rows());
  for (Eigen::Index i = 0; i < mesh.x.rows(); ++i) {
    const double dp = amp * shape(mesh.x(i, 0) - x0);  // right-running simple wave: du = dp, drho = dp
    w.col(i) = conserved(1.0 + dp, Eigen::Vector3d(u0 + dp, 0, 0), fs.p + dp, gamma).array();
  }
  // The same CFL-limited step on every mesh, scaled with h so that time and space refine together.
  const int steps = static_cast<int>(std::ceil(t_end / (s.stable_time_step(w))));
  const double dt = t_end / steps;
  for (int n = 0; n < steps; ++n) s.step(w, dt);
  double err = 0.0;
  for (Eigen::Index i = 0; i < w.cols(); ++i) {
    const double exact = amp * shape(mesh.x(i, 0) - x0 - (u0 + 1.0) * t_end);
    err = std::max(err, std::abs(pressure(&w(0, i), gamma) - fs.p - exact));
  }
  return err / amp;
}

}  // namespace

BOOST_AUTO_TEST_CASE(acoustic_pulse_converges_at_second_order) {
  // The Galerkin scheme itself, walls through the boundary flux only (wall_projection off).
  for (bool lumped : {false, true}) {
    const double e1 = pulse_error(20, lumped, false), e2 = pulse_error(40, lumped, false),
                 e3 = pulse_error(80, lumped, false);
    const double o1 = std::log2(e1 / e2), o2 = std::log2(e2 / e3);
    BOOST_TEST_MESSAGE((lumped ? "lumped" : "consistent") << " mass: pulse errors " << e1 << ", " << e2 << ", " << e3
                                                          << " (orders " << o1 << ", " << o2 << ")");
    // Second order (the scheme's formal order in space and time); 1.8 leaves room for the
    // coarsest mesh (sigma = 1.6 cells) not being asymptotic.
    BOOST_TEST(o2 > 1.8);
    BOOST_TEST(e3 < 0.05);  // 5 % of the amplitude on the finest mesh (6.4 cells per sigma)
  }
}

BOOST_AUTO_TEST_CASE(strong_wall_condition_keeps_the_pulse_convergent) {
  // With the default strong wall condition the tube's four box edges are ridges (velocity along
  // x only). With the lumped mass the order stays 2; with the consistent mass the max-norm error
  // sits on the box edges and falls at first order there (measured 0.151, 0.0365, 0.0128 and
  // 0.0059 at nx = 160: orders 2.05, 1.51, 1.12), a known cost of the ridge rule in a tube whose
  // wall nodes are 3/4 of all nodes (docs/flow-method.md). Guarded: convergent, small.
  for (bool lumped : {false, true}) {
    const double e2 = pulse_error(40, lumped, true), e3 = pulse_error(80, lumped, true);
    const double o2 = std::log2(e2 / e3);
    BOOST_TEST_MESSAGE((lumped ? "lumped" : "consistent")
                       << " mass, strong walls: pulse errors " << e2 << ", " << e3 << " (order " << o2 << ")");
    BOOST_TEST(o2 > (lumped ? 1.8 : 1.3));
    BOOST_TEST(e3 < 0.05);
  }
}
