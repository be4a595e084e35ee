// Contracts of the flow solver: options refused with exit 3, a blow-up named with node and
// position (exit 1), no heap allocation inside the time loop, pressure loads against exact
// integrals.
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>

#include "box_mesh.hpp"
#include "libdel/core/error.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/fluid/surface_loads.hpp"
#include "libdel/parallel/comm.hpp"

// Counting allocator for this test executable only (one program per test file). GCC flags the
// malloc/free pair of a replaced operator new/delete once inlined; the pair is the standard
// replacement, so that warning is silenced here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> n_allocations{0};
}
void* operator new(std::size_t size) {
  ++n_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace del;
using namespace del::fluid;

namespace {

test::BoxMesh small_box(BoundaryKind sides) {
  auto mesh = test::make_box(4, 4, 4, {0, 0, 0}, {1, 1, 1});
  test::set_all_sides(mesh, sides);
  return mesh;
}

Exit code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    BOOST_TEST_MESSAGE("refused: " << e.what());
    return e.code();
  }
  return Exit::ok;
}

}  // namespace

BOOST_AUTO_TEST_CASE(invalid_options_are_refused_as_bad_input) {
  par::SingleRank comm;
  const auto mesh = small_box(BoundaryKind::slip_wall);
  const auto topo = build_edge_topology(mesh.x, mesh.tet, mesh.faces);
  auto make = [&](FlowOptions o, FreeStream fs) { return [=, &comm] { FlowSolver s(topo, fs, o, comm, comm); }; };
  FlowOptions bad_cfl, big_cfl, bad_gamma, bad_sweeps, bad_k4;
  bad_cfl.cfl = 0.0;
  big_cfl.cfl = 3.0;  // beyond every measured stability limit
  bad_gamma.gamma = 1.0;
  bad_sweeps.mass_sweeps = -1;
  bad_k4.k4 = 1.0;
  BOOST_TEST((code_of(make(bad_cfl, FreeStream{})) == Exit::bad_input));
  BOOST_TEST((code_of(make(big_cfl, FreeStream{})) == Exit::bad_input));
  BOOST_TEST((code_of(make(bad_gamma, FreeStream{})) == Exit::bad_input));
  BOOST_TEST((code_of(make(bad_sweeps, FreeStream{})) == Exit::bad_input));
  BOOST_TEST((code_of(make(bad_k4, FreeStream{})) == Exit::bad_input));
  BOOST_TEST((code_of(make(FlowOptions{}, FreeStream{-1.0, Eigen::Vector3d::Zero(), 1.0})) == Exit::bad_input));
  // A tag without a kind, and a face that is not a tet face.
  auto unmapped = mesh;
  unmapped.faces.kind_of.erase(test::z_max);
  BOOST_TEST(
      (code_of([&] { (void)build_edge_topology(unmapped.x, unmapped.tet, unmapped.faces); }) == Exit::bad_input));
  auto wrong_face = mesh;
  wrong_face.faces.tri(0, 2) = mesh.node(2, 2, 2);
  BOOST_TEST(
      (code_of([&] { (void)build_edge_topology(wrong_face.x, wrong_face.tet, wrong_face.faces); }) == Exit::bad_input));
}

BOOST_AUTO_TEST_CASE(blow_up_names_node_and_position) {
  par::SingleRank comm;
  const auto mesh = small_box(BoundaryKind::slip_wall);
  FlowSolver s(build_edge_topology(mesh.x, mesh.tet, mesh.faces), FreeStream{}, FlowOptions{}, comm, comm);
  s.set_mesh(mesh.x);
  State w = uniform_state(mesh.x.rows(), FreeStream{}, 1.4);
  const Index bad = mesh.node(2, 1, 3);
  w(4, bad) = -1.0;  // negative energy: negative pressure
  try {
    s.step(w, 1e-3);
    BOOST_FAIL("a negative pressure was not detected");
  } catch (const Error& e) {
    const std::string what = e.what();
    BOOST_TEST((e.code() == Exit::compute));
    BOOST_TEST(what.find("node " + std::to_string(bad)) != std::string::npos, what);
    BOOST_TEST(what.find("0.5, 0.25, 0.75") != std::string::npos, what);
  }
}

BOOST_AUTO_TEST_CASE(time_loop_does_not_allocate) {
  par::SingleRank comm;
  auto mesh = small_box(BoundaryKind::far_field);
  mesh.faces.kind_of[test::y_min] = BoundaryKind::slip_wall;
  mesh.faces.kind_of[test::z_min] = BoundaryKind::moving_wall;
  const FreeStream fs{1.0, Eigen::Vector3d(0.6, 0.1, 0), 1.0 / 1.4};
  {
    FlowSolver s(build_edge_topology(mesh.x, mesh.tet, mesh.faces), fs, FlowOptions{}, comm, comm);
    s.set_mesh(mesh.x);
    State w = uniform_state(mesh.x.rows(), fs, 1.4);
    w(0, 40) *= 1.1;
    s.step(w, s.stable_time_step(w));  // the first step sizes the workspace
    const long before = n_allocations.load();
    for (int n = 0; n < 3; ++n) s.step(w, s.stable_time_step(w));
    (void)s.step_local(w);
    BOOST_TEST(n_allocations.load() - before == 0);
  }
  {
    const Points3 x_ref = mesh.x;
    MeshMotion motion = [&](double t, Points3& x, Points3& u) {  // allocation-free motion
      for (Eigen::Index i = 0; i < x_ref.rows(); ++i) {
        const double psi = std::sin(std::numbers::pi * x_ref(i, 0)) * std::sin(std::numbers::pi * x_ref(i, 1)) *
                           std::sin(std::numbers::pi * x_ref(i, 2));
        for (int d = 0; d < 3; ++d) {
          x(i, d) = x_ref(i, d) + (d == 2 ? 0.02 * std::sin(t) * psi : 0.0);
          u(i, d) = d == 2 ? 0.02 * std::cos(t) * psi : 0.0;
        }
      }
    };
    FlowSolver s(build_edge_topology(mesh.x, mesh.tet, mesh.faces), fs, FlowOptions{}, comm, comm);
    Points3 x(x_ref.rows(), 3), u(x_ref.rows(), 3);
    motion(0.0, x, u);
    s.set_mesh(x, u);
    State w = uniform_state(mesh.x.rows(), fs, 1.4);
    s.step(w, 0.0, s.stable_time_step(w), motion);
    const long before = n_allocations.load();
    for (int n = 1; n < 4; ++n) s.step(w, 0.01 * n, s.stable_time_step(w), motion);
    BOOST_TEST(n_allocations.load() - before == 0);
  }
}

BOOST_AUTO_TEST_CASE(pressure_load_matches_exact_integrals) {
  // Linear pressure p = p0 - c z on a closed (perturbed-interior) box: the pressure force of the
  // fluid on the walls, sum S_f p, equals int grad(p) dV = (0, 0, -c V) exactly (Gauss; the face
  // rule is exact for linear p). Constant pressure gives zero force and zero moment.
  auto mesh = test::make_box(5, 4, 3, {0, 0, 0}, {1.0, 0.8, 0.6});
  test::set_all_sides(mesh, BoundaryKind::slip_wall);
  const auto topo = build_edge_topology(mesh.x, mesh.tet, mesh.faces);
  EdgeGeometry geom;
  geom.update(topo, mesh.x);
  const double c = 0.3, volume = 0.48;
  State w(5, mesh.x.rows());
  for (Eigen::Index i = 0; i < mesh.x.rows(); ++i)
    w.col(i) = conserved(1.0, Eigen::Vector3d::Zero(), 1.0 - c * mesh.x(i, 2), 1.4).array();
  const par::SingleRank one;
  const auto load = pressure_load(topo, mesh.x, w, 1.4, BoundaryKind::slip_wall, 0.0, Eigen::Vector3d::Zero(), one);
  // Round-off of ~200 face terms of size ~0.05: 1e-14.
  BOOST_TEST(std::abs(load.force.z() + c * volume) < 1e-14);
  BOOST_TEST(load.force.head<2>().norm() < 1e-14);
  BOOST_TEST(std::abs(load.area - 2 * (0.8 + 0.6 + 0.48)) < 1e-13);
  const State uniform = uniform_state(mesh.x.rows(), FreeStream{}, 1.4);
  const auto zero =
      pressure_load(topo, mesh.x, uniform, 1.4, BoundaryKind::slip_wall, 0.0, Eigen::Vector3d(0.3, 0.2, 0.1), one);
  BOOST_TEST(zero.force.norm() < 1e-14);
  BOOST_TEST(zero.moment.norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(time_step_follows_the_edge_formula) {
  // Cubes of side h = 0.25, u = (0.5, 0, 0), a = 1: dt_ik = |dx|^2 / (|u . dx| + a |dx|) is
  // smallest on the x edges, h / 1.5 (diagonals: h sqrt(2) / (0.5/sqrt(2) + 1) and longer).
  par::SingleRank comm;
  const auto mesh = small_box(BoundaryKind::far_field);
  const FreeStream fs{1.0, Eigen::Vector3d(0.5, 0, 0), 1.0 / 1.4};
  FlowSolver s(build_edge_topology(mesh.x, mesh.tet, mesh.faces), fs, FlowOptions{}, comm, comm);
  s.set_mesh(mesh.x);
  State w = uniform_state(mesh.x.rows(), fs, 1.4);
  const double expected = s.options().cfl * 0.25 / 1.5;
  BOOST_TEST(std::abs(s.stable_time_step(w) - expected) < 1e-15);
  // A mesh moving with the flow sees only the sound speed: dt = cfl h / a.
  Points3 u_mesh = Points3::Zero(mesh.x.rows(), 3);
  u_mesh.col(0).setConstant(0.5);
  s.set_mesh(mesh.x, u_mesh);
  BOOST_TEST(std::abs(s.stable_time_step(w) - s.options().cfl * 0.25) < 1e-15);
}
