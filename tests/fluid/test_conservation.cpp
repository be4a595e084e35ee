// docs/verification.md Flow 2: in a closed box with slip walls, total mass and total energy are
// constant to round-off (the edge fluxes are antisymmetric, the wall flux carries no mass or
// energy, and every Jacobi mass sweep keeps sum_i m_i W_i).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>

#include "box_mesh.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/comm.hpp"

using namespace del;
using namespace del::fluid;

namespace {

/// A pressure and density pulse off-centre with a swirl, so every flux and the dissipation's
/// sensor are active.
State pulse_state(const Points3& x, double gamma) {
  State w(5, x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const Eigen::Vector3d p = x.row(i).transpose() - Eigen::Vector3d(0.4, 0.55, 0.5);
    const double bump = std::exp(-p.squaredNorm() / 0.02);
    const Eigen::Vector3d u = 0.3 * bump * Eigen::Vector3d(-p.y(), p.x(), 0.2);
    w.col(i) = conserved(1.0 + 0.5 * bump, u, 1.0 + 2.0 * bump, gamma).array();
  }
  return w;
}

Eigen::Matrix<double, 5, 1> totals(const State& w, const std::vector<double>& mass_lumped) {
  Eigen::Matrix<double, 5, 1> t = Eigen::Matrix<double, 5, 1>::Zero();
  for (Eigen::Index i = 0; i < w.cols(); ++i) t += mass_lumped[static_cast<std::size_t>(i)] * w.col(i).matrix();
  return t;
}

}  // namespace

BOOST_AUTO_TEST_CASE(closed_box_conserves_mass_and_energy) {
  par::SingleRank comm;
  for (bool lumped : {false, true}) {
    auto mesh = test::make_box(8, 8, 8, {0, 0, 0}, {1, 1, 1});
    test::perturb_interior(mesh, 0.2, 5);
    test::set_all_sides(mesh, BoundaryKind::slip_wall);
    FlowOptions opt;
    opt.lumped_mass = lumped;
    FlowSolver solver(build_edge_topology(mesh.x, mesh.tet, mesh.faces), FreeStream{}, opt, comm, comm);
    solver.set_mesh(mesh.x);
    State w = pulse_state(mesh.x, opt.gamma);
    const auto before = totals(w, solver.geometry().mass_lumped);
    for (int n = 0; n < 60; ++n) solver.step(w, solver.stable_time_step(w));
    const auto after = totals(w, solver.geometry().mass_lumped);
    const double dm = std::abs(after(0) - before(0)) / before(0);
    const double de = std::abs(after(4) - before(4)) / before(4);
    BOOST_TEST_MESSAGE((lumped ? "lumped" : "consistent")
                       << " mass: relative change of mass " << dm << ", energy " << de << " after 60 steps");
    // Round-off: 60 steps x 5 stages of sums over ~730 nodes; 1e-13 is ~500 ulps.
    BOOST_TEST(dm < 1e-13);
    BOOST_TEST(de < 1e-13);
    // The pulse has spread to the walls and reflected, so the test ran through real flow.
    BOOST_TEST((w.row(0) - 1.0).abs().maxCoeff() > 1e-3);
  }
}

BOOST_AUTO_TEST_CASE(closed_box_with_moving_interior_conserves_mass_and_energy) {
  // The interior nodes move (walls fixed): sum_i m_i(t) W_i is still conserved, since the ALE
  // flux is antisymmetric on edges and the walls carry no mass or energy.
  par::SingleRank comm;
  auto mesh = test::make_box(6, 6, 6, {0, 0, 0}, {1, 1, 1});
  test::set_all_sides(mesh, BoundaryKind::slip_wall);
  const Points3 x_ref = mesh.x;
  Eigen::VectorXd psi(x_ref.rows());
  for (Eigen::Index i = 0; i < x_ref.rows(); ++i)
    psi(i) = std::sin(std::numbers::pi * x_ref(i, 0)) * std::sin(std::numbers::pi * x_ref(i, 1)) *
             std::sin(std::numbers::pi * x_ref(i, 2));
  const Eigen::RowVector3d dir(0.5, -1.0, 0.3);
  const double omega = 2.0 * std::numbers::pi;
  MeshMotion motion = [&](double t, Points3& x, Points3& u) {
    x = x_ref + 0.04 * std::sin(omega * t) * psi * dir;
    u = 0.04 * omega * std::cos(omega * t) * psi * dir;
  };
  FlowSolver solver(build_edge_topology(mesh.x, mesh.tet, mesh.faces), FreeStream{}, FlowOptions{}, comm, comm);
  Points3 x, u;
  motion(0.0, x, u);
  solver.set_mesh(x, u);
  State w = pulse_state(x, 1.4);
  const auto before = totals(w, solver.geometry().mass_lumped);
  double t = 0.0;
  for (int n = 0; n < 40; ++n) {
    const double dt = solver.stable_time_step(w);
    solver.step(w, t, dt, motion);
    t += dt;
  }
  const auto after = totals(w, solver.geometry().mass_lumped);
  const double dm = std::abs(after(0) - before(0)) / before(0);
  const double de = std::abs(after(4) - before(4)) / before(4);
  BOOST_TEST_MESSAGE("moving interior: relative change of mass " << dm << ", energy " << de << " at t = " << t);
  BOOST_TEST(dm < 1e-13);  // round-off, as above
  BOOST_TEST(de < 1e-13);
}
