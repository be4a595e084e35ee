// DEL kinematics and loads on a real wing:
//  - a rigid motion of the plate (nodes and directors) moves every surface node rigidly, and a
//    rigid velocity field gives the rigid surface velocity v0 + w x r (exact up to round-off);
//  - a hydrostatic pressure p = p0 - rho g z gives Archimedes' buoyancy rho g V upward, with its
//    centre at the centroid of the wing volume (V and centroid computed independently from the
//    surface by the divergence theorem), and a uniform pressure gives no net force;
//  - the loads are follower forces: rotating the plate rotates them.
#include <boost/test/unit_test.hpp>
#include <Eigen/Geometry>

#include "libdel/coupling/aero_loads.hpp"
#include "libdel/coupling/surface_motion.hpp"
#include "libdel/coupling/wing_model.hpp"
#include "wing_cases.hpp"

using namespace del;

namespace {

coupling::WingModel model() {
  coupling::WingMeshOptions opt;
  opt.resolution = "coarse";
  return coupling::build_wing_model(test::wing("fwing-tdt"), opt);
}

Points3 directors_of(const Eigen::Matrix3d& r, Eigen::Index n) {
  Points3 d(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) d.row(i) = (r * Eigen::Vector3d::UnitZ()).transpose();
  return d;
}

}  // namespace

BOOST_AUTO_TEST_CASE(rigid_plate_motion_moves_the_surface_rigidly) {
  const auto m = model();
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -1.0, 0.5).normalized()).toRotationMatrix();
  const Eigen::RowVector3d shift(0.2, -0.1, 0.05);
  const Eigen::Index np = m.plate.nodes.rows(), ns = m.surface.nodes.rows();
  Points3 x(np, 3), v(np, 3), ndot(np, 3), r(ns, 3), rdot(ns, 3);
  for (Eigen::Index i = 0; i < np; ++i) x.row(i) = m.plate.nodes.row(i) * rot.transpose() + shift;
  coupling::surface_positions(m.node_hosts, m.plate.tris, x, directors_of(rot, np), r);
  double err = 0;
  for (Eigen::Index s = 0; s < ns; ++s)
    err = std::max(err, (r.row(s) - (m.surface.nodes.row(s) * rot.transpose() + shift)).norm());
  BOOST_TEST(err < 1e-12);  // round-off on metre-sized coordinates

  // Rigid velocity field about the origin: v = v0 + w x x, director rate w x n.
  const Eigen::Vector3d w(0.4, -2.0, 1.5), v0(3.0, 0.0, -1.0);
  for (Eigen::Index i = 0; i < np; ++i) {
    v.row(i) = (v0 + w.cross(Eigen::Vector3d(m.plate.nodes.row(i)))).transpose();
    ndot.row(i) = w.cross(Eigen::Vector3d::UnitZ()).transpose();
  }
  coupling::surface_velocities(m.node_hosts, m.plate.tris, v, ndot, rdot);
  err = 0;
  for (Eigen::Index s = 0; s < ns; ++s)
    err = std::max(err, (rdot.row(s).transpose() - (v0 + w.cross(Eigen::Vector3d(m.surface.nodes.row(s))))).norm());
  BOOST_TEST(err < 1e-12);
}

BOOST_AUTO_TEST_CASE(hydrostatic_pressure_gives_archimedes_buoyancy) {
  const auto m = model();
  const double rho_g = 1000 * 9.81, p0 = 1e5;
  const Eigen::Index ns = m.surface.nodes.rows(), np = m.plate.nodes.rows();
  std::vector<double> p(static_cast<std::size_t>(ns));
  for (Eigen::Index s = 0; s < ns; ++s) p[static_cast<std::size_t>(s)] = p0 - rho_g * m.surface.nodes(s, 2);
  Points3 f(np, 3);
  coupling::aero_nodal_forces(m.quadrature, coupling::dunavant13(), m.surface.tris, p, m.plate.tris, m.plate.nodes, f);
  const Eigen::Vector3d total = f.colwise().sum().transpose();

  // Volume and its x-centroid from the closed surface (origin on the root plane y = 0, so the
  // missing root cap contributes nothing): tetrahedra (0, a, b, c).
  double v = 0, vx = 0;
  for (Eigen::Index t = 0; t < m.surface.tris.rows(); ++t) {
    const Eigen::Vector3d a = m.surface.nodes.row(m.surface.tris(t, 0)), b = m.surface.nodes.row(m.surface.tris(t, 1)),
                          c = m.surface.nodes.row(m.surface.tris(t, 2));
    const double vt = a.dot(b.cross(c)) / 6;
    v += vt;
    vx += vt * (a.x() + b.x() + c.x()) / 4;
  }
  double moment_y = 0;  // sum x_i F_z,i: the x position of the buoyancy centre times the force
  for (Eigen::Index i = 0; i < np; ++i) moment_y += m.plate.nodes(i, 0) * f(i, 2);
  BOOST_TEST_MESSAGE("buoyancy " << total.z() << " N vs rho g V " << rho_g * v << " N; centre x "
                                 << moment_y / total.z() << " vs " << vx / v);
  // The 13-point rule on plate triangles integrates the skins' piecewise-linear gap, which the
  // surface triangles kink inside a plate triangle: ~1e-4 relative (tolerance 1e-3).
  BOOST_TEST(total.z() == rho_g * v, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(moment_y / total.z() == vx / v, boost::test_tools::tolerance(1e-3));
  // p0 cancels between the skins; the flat plate takes no in-plane load.
  BOOST_TEST(std::abs(total.x()) < 1e-9 * total.z());
  BOOST_TEST(std::abs(total.y()) < 1e-9 * total.z());
  std::vector<double> uniform(static_cast<std::size_t>(ns), p0);
  coupling::aero_nodal_forces(m.quadrature, coupling::dunavant13(), m.surface.tris, uniform, m.plate.tris,
                              m.plate.nodes, f);
  BOOST_TEST(f.cwiseAbs().maxCoeff() < 1e-9 * p0 * m.shape.planform().area());
}

BOOST_AUTO_TEST_CASE(loads_follow_the_plate) {
  const auto m = model();
  const Eigen::Index ns = m.surface.nodes.rows(), np = m.plate.nodes.rows();
  std::vector<double> p(static_cast<std::size_t>(ns));
  for (Eigen::Index s = 0; s < ns; ++s)
    p[static_cast<std::size_t>(s)] =
        1e4 * std::sin(3 * m.surface.nodes(s, 0)) * (1 + m.surface.nodes(s, 1)) - 5e5 * m.surface.nodes(s, 2);
  Points3 f0(np, 3), f1(np, 3), x(np, 3);
  coupling::aero_nodal_forces(m.quadrature, coupling::dunavant13(), m.surface.tris, p, m.plate.tris, m.plate.nodes, f0);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (Eigen::Index i = 0; i < np; ++i) x.row(i) = m.plate.nodes.row(i) * rot.transpose();
  coupling::aero_nodal_forces(m.quadrature, coupling::dunavant13(), m.surface.tris, p, m.plate.tris, x, f1);
  const double scale = f0.cwiseAbs().maxCoeff();
  BOOST_TEST(scale > 0);
  BOOST_TEST((f1 - f0 * rot.transpose()).cwiseAbs().maxCoeff() < 1e-12 * scale);
}
