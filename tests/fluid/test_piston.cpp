// A moving boundary on a moving mesh: a piston pushed at constant speed u_p into gas at rest
// drives a shock (exact: Rankine-Hugoniot, e.g. Anderson, Modern Compressible Flow, 3rd ed.,
// section 7.7). Exercises the moving-wall condition (u - U).n = 0 with its pressure work, the
// ALE flux on compressing cells and the time-dependent mass matrix together.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "box_mesh.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/comm.hpp"

using namespace del;
using namespace del::fluid;

BOOST_AUTO_TEST_CASE(piston_driven_shock) {
  const double gamma = 1.4, u_p = 0.5, length = 1.0, t_end = 0.4;
  const int nx = 100, ny = 4;
  const double h = length / nx;
  // Exact: the shock Mach number Ms solves u_p / a1 = 2/(gamma+1) (Ms - 1/Ms) (a1 = 1 here).
  const double q = 0.25 * (gamma + 1.0) * u_p;
  const double ms = q + std::sqrt(q * q + 1.0);
  const double p1 = 1.0 / gamma;
  const double p2 = p1 * (1.0 + 2.0 * gamma / (gamma + 1.0) * (ms * ms - 1.0));
  const double x_shock = ms * t_end;  // shock leaves the piston face x = 0 at t = 0

  auto mesh = test::make_box(nx, ny, ny, {0, 0, 0}, {length, ny * h, ny * h});
  test::set_all_sides(mesh, BoundaryKind::slip_wall);  // side nodes slide along their walls
  mesh.faces.kind_of[test::x_min] = BoundaryKind::moving_wall;
  const Points3 x_ref = mesh.x;
  // Uniform compression: x = X + u_p t (1 - X/L), so the piston (X = 0) moves at u_p and the
  // far end stays.
  MeshMotion motion = [&](double t, Points3& x, Points3& u) {
    for (Eigen::Index i = 0; i < x_ref.rows(); ++i) {
      const double s = 1.0 - x_ref(i, 0) / length;
      x(i, 0) = x_ref(i, 0) + u_p * t * s;
      x(i, 1) = x_ref(i, 1);
      x(i, 2) = x_ref(i, 2);
      u(i, 0) = u_p * s;
      u(i, 1) = 0.0;
      u(i, 2) = 0.0;
    }
  };
  par::SingleRank comm;
  const FreeStream rest{1.0, Eigen::Vector3d::Zero(), p1};
  FlowSolver s(build_edge_topology(mesh.x, mesh.tet, mesh.faces), rest, FlowOptions{}, comm, comm);
  Points3 x(x_ref.rows(), 3), u(x_ref.rows(), 3);
  motion(0.0, x, u);
  s.set_mesh(x, u);
  State w = uniform_state(x.rows(), rest, gamma);
  auto total_energy = [&] {
    double e = 0.0;
    for (Eigen::Index i = 0; i < w.cols(); ++i) e += s.geometry().mass_lumped[static_cast<std::size_t>(i)] * w(4, i);
    return e;
  };
  const double e0 = total_energy();
  double t = 0.0;
  while (t < t_end - 1e-14) {
    const double dt = std::min(s.stable_time_step(w), t_end - t);
    s.step(w, t, dt, motion);
    t += dt;
  }
  // Pressure along the tube (station averages), on the current (compressed) mesh.
  const Points3& xc = s.positions();
  std::vector<double> px(static_cast<std::size_t>(nx + 1), 0.0), xs(static_cast<std::size_t>(nx + 1), 0.0);
  for (int i = 0; i <= nx; ++i) {
    for (int k = 0; k <= ny; ++k)
      for (int j = 0; j <= ny; ++j) px[static_cast<std::size_t>(i)] += pressure(&w(0, mesh.node(i, j, k)), gamma);
    px[static_cast<std::size_t>(i)] /= (ny + 1) * (ny + 1);
    xs[static_cast<std::size_t>(i)] = xc(mesh.node(i, 0, 0), 0);
  }
  double shock = -1.0;
  const double level = 0.5 * (p1 + p2);
  for (int i = nx; i > 0; --i)
    if (px[static_cast<std::size_t>(i - 1)] >= level && px[static_cast<std::size_t>(i)] < level) {
      const double a = px[static_cast<std::size_t>(i - 1)], b = px[static_cast<std::size_t>(i)];
      shock = xs[static_cast<std::size_t>(i - 1)] +
              (a - level) / (a - b) * (xs[static_cast<std::size_t>(i)] - xs[static_cast<std::size_t>(i - 1)]);
      break;
    }
  double p_mean = 0.0;
  int count = 0;
  for (int i = 0; i <= nx; ++i) {
    const double xi = xs[static_cast<std::size_t>(i)];
    if (xi > u_p * t_end + 3 * h && xi < x_shock - 6 * h) {
      p_mean += px[static_cast<std::size_t>(i)];
      ++count;
    }
  }
  p_mean /= count;
  // Energy: the piston's work p2 u_p A t (A = cross-section) is the exact gain of total energy.
  const double area = ny * h * ny * h;
  const double gain = total_energy() - e0, work = p2 * u_p * area * t_end;
  BOOST_TEST_MESSAGE("piston: shock at " << shock << " (exact " << x_shock << "), p2 " << p_mean << " (exact " << p2
                                         << "), energy gain " << gain << " vs piston work " << work);
  // Cells are h(1 - u_p t / L) >= 0.8 h long behind the piston; the shock within two cells.
  BOOST_TEST(std::abs(shock - x_shock) < 2.0 * h);
  // Post-shock plateau within 1 % (central scheme: small oscillations behind the shock).
  BOOST_TEST(std::abs(p_mean / p2 - 1.0) < 0.01);
  // The energy balance holds to the start-up transient of the piston face (first cells): 1 %.
  BOOST_TEST(std::abs(gain / work - 1.0) < 0.01);
}
