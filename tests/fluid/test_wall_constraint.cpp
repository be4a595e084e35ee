// The strong wall condition (libdel/fluid/wall_constraint.hpp): normals counted right on a box
// (faces 1, edges 2, corners 3, also where two wall kinds meet), the velocity relative to the
// wall has no normal component after a stage on fixed and moving meshes, and a closed box keeps
// mass and energy exactly with the condition on.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "box_mesh.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/comm.hpp"

using namespace del;
using namespace del::fluid;

namespace {

/// Number of box sides (planes x = lo/hi, ...) a node of a 4 x 3 x 2 unit-cell box lies on.
int sides_of(const test::BoxMesh& m, Index v) {
  int n = 0;
  const double hi[3] = {4.0, 3.0, 2.0};
  for (int d = 0; d < 3; ++d) n += (m.x(v, d) == 0.0 || m.x(v, d) == hi[d]) ? 1 : 0;
  return n;
}

/// Largest |(u - U) . n_j| / |u| over the wall nodes, n_j the directions the projector removes.
double normal_velocity(const WallConstraint& c, const State& w, const Points3* u_mesh) {
  double worst = 0.0;
  for (std::size_t a = 0; a < c.node.size(); ++a) {
    const Index v = c.node[a];
    Eigen::Vector3d rel(w(1, v) / w(0, v), w(2, v) / w(0, v), w(3, v) / w(0, v));
    const double speed = rel.norm();
    if (u_mesh && c.moving[a]) rel -= u_mesh->row(v).transpose();
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> p(&c.projector[9 * a]);
    worst = std::max(worst, (rel - p * rel).norm() / speed);  // the removed part must be zero
  }
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(normals_are_counted_by_faces_edges_and_corners) {
  auto mesh = test::make_box(4, 3, 2, {0, 0, 0}, {4, 3, 2});
  test::set_all_sides(mesh, BoundaryKind::slip_wall);
  mesh.faces.kind_of[test::z_max] = BoundaryKind::moving_wall;  // two wall kinds meet on its edges
  const auto topo = build_edge_topology(mesh.x, mesh.tet, mesh.faces);
  EdgeGeometry geom;
  geom.update(topo, mesh.x);
  WallConstraint c;
  c.update(topo, geom, mesh.x, 0.1);
  BOOST_TEST(c.node.size() == static_cast<std::size_t>(mesh.x.rows() - 3 * 2 * 1));  // all but the 3 x 2 x 1 interior
  for (std::size_t a = 0; a < c.node.size(); ++a) {
    BOOST_TEST(c.n_normals[a] == sides_of(mesh, c.node[a]));
    BOOST_TEST(static_cast<bool>(c.moving[a]) == (mesh.x(c.node[a], 2) == 2.0));
    // The projector keeps exactly the axis directions whose side the node is not on.
    const double hi[3] = {4.0, 3.0, 2.0};
    double worst = 0.0;
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) {
        const double x = mesh.x(c.node[a], r);
        const double expected = r == q && !(x == 0.0 || x == hi[r]) ? 1.0 : 0.0;
        worst = std::max(
            worst,
            std::abs(c.projector[9 * a + 3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(q)] - expected));
      }
    BOOST_TEST(worst < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(no_normal_velocity_after_a_stage_and_closed_box_conserves) {
  par::SingleRank comm;
  auto mesh = test::make_box(6, 5, 4, {0, 0, 0}, {1.2, 1.0, 0.8});
  test::perturb_interior(mesh, 0.2, 7);
  test::set_all_sides(mesh, BoundaryKind::slip_wall);
  const FreeStream fs{1.0, Eigen::Vector3d(0.3, 0.2, -0.1), 1.0 / 1.4};  // oblique: crosses every wall
  FlowSolver s(build_edge_topology(mesh.x, mesh.tet, mesh.faces), fs, FlowOptions{}, comm, comm);
  s.set_mesh(mesh.x);
  State w = uniform_state(mesh.x.rows(), fs, 1.4);
  auto totals = [&](const State& st) {
    Eigen::Matrix<double, 5, 1> t = Eigen::Matrix<double, 5, 1>::Zero();
    for (Index i = 0; i < s.topology().n_nodes; ++i)
      t += s.geometry().mass_lumped[static_cast<std::size_t>(i)] * st.col(i).matrix();
    return t;
  };
  const auto before = totals(w);
  for (int n = 0; n < 30; ++n) s.step(w, s.stable_time_step(w));
  const auto after = totals(w);
  // Round-off: the projection changes only momentum, the sweeps keep sum m_i W_i.
  BOOST_TEST(std::abs(after(0) - before(0)) / before(0) < 1e-14);
  BOOST_TEST(std::abs(after(4) - before(4)) / before(4) < 1e-14);
  BOOST_TEST(normal_velocity(s.walls(), w, nullptr) < 1e-13);
}

BOOST_AUTO_TEST_CASE(moving_wall_condition_is_on_the_relative_velocity) {
  // A wall moving in its own normal direction (a piston face at x = 0 moving with +0.1 in x):
  // after every stage u . n = U . n there, i.e. (u - U) . n = 0; the interior gas is at rest.
  par::SingleRank comm;
  auto mesh = test::make_box(8, 2, 2, {0, 0, 0}, {1.0, 0.25, 0.25});
  test::set_all_sides(mesh, BoundaryKind::slip_wall);
  mesh.faces.kind_of[test::x_min] = BoundaryKind::moving_wall;
  const Points3 x_ref = mesh.x;
  Points3 x = x_ref, u = Points3::Zero(x_ref.rows(), 3);
  auto place = [&](double t) {
    for (Index i = 0; i < x_ref.rows(); ++i) {
      const double shape = 1.0 - x_ref(i, 0);  // 1 on the piston, 0 at the far end
      x(i, 0) = x_ref(i, 0) + 0.1 * t * shape;
      u(i, 0) = 0.1 * shape;
    }
  };
  place(0.0);
  FlowSolver s(build_edge_topology(x, mesh.tet, mesh.faces), FreeStream{}, FlowOptions{}, comm, comm);
  s.set_mesh(x, u);
  State w = uniform_state(x.rows(), FreeStream{}, 1.4);
  const double dt = 0.5 * s.stable_time_step(w);
  s.begin_step(w);
  for (int k = 1; k <= 5; ++k) {
    s.stage_residual(k, w);
    place(rk_alpha[static_cast<std::size_t>(k - 1)] * dt);
    s.set_mesh(x, u);
    s.stage_update(k, w, dt);
    double worst = 0.0;  // on the piston face: u_x must equal the wall speed 0.1
    for (Index i = 0; i < x.rows(); ++i)
      if (x_ref(i, 0) == 0.0) worst = std::max(worst, std::abs(w(1, i) / w(0, i) - 0.1));
    BOOST_TEST(worst < 1e-14);
  }
}
