// The edge-based residual is the P1 Galerkin residual with interpolated fluxes, and the mass
// matrices integrate exactly what P1 integration must (checked against an element-by-element
// evaluation written independently here, on a randomly perturbed mesh).
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <random>

#include "box_mesh.hpp"
#include "libdel/fluid/edge_geometry.hpp"
#include "libdel/fluid/edge_topology.hpp"
#include "libdel/fluid/kernels.hpp"

using namespace del;
using namespace del::fluid;

namespace {

constexpr double gamma_air = 1.4;

struct Case {
  test::BoxMesh mesh;
  EdgeTopology topo;
  EdgeGeometry geom;
  State w;
  Points3 u_mesh;
};

Case make_case() {
  Case c;
  c.mesh = test::make_box(5, 4, 3, {0, 0, 0}, {1.0, 0.9, 0.7});
  test::perturb_interior(c.mesh, 0.2, 7);
  c.mesh.faces.kind_of = {{test::x_min, BoundaryKind::extrapolate}, {test::x_max, BoundaryKind::extrapolate},
                          {test::y_min, BoundaryKind::slip_wall},   {test::y_max, BoundaryKind::slip_wall},
                          {test::z_min, BoundaryKind::moving_wall}, {test::z_max, BoundaryKind::moving_wall}};
  c.topo = build_edge_topology(c.mesh.x, c.mesh.tet, c.mesh.faces);
  c.geom.update(c.topo, c.mesh.x);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  const Eigen::Index n = c.mesh.x.rows();
  c.w.resize(5, n);
  c.u_mesh.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d u(0.5 * r(gen), 0.5 * r(gen), 0.5 * r(gen));
    c.w.col(i) = conserved(1.0 + 0.2 * r(gen), u, 0.8 + 0.2 * r(gen), gamma_air).array();
    c.u_mesh.row(i) = Eigen::RowVector3d(0.3 * r(gen), 0.3 * r(gen), 0.3 * r(gen));
  }
  return c;
}

/// ALE flux tensor F (5 x 3) of a conserved state w with mesh velocity um, written out from
/// docs/method.md section 1.
Eigen::Matrix<double, 5, 3> ale_flux(const Eigen::Matrix<double, 5, 1>& w, const Eigen::Vector3d& um) {
  const double rho = w(0);
  const Eigen::Vector3d u = w.segment<3>(1) / rho;
  const double p = (gamma_air - 1.0) * (w(4) - 0.5 * rho * u.squaredNorm());
  const Eigen::Vector3d rel = u - um;
  Eigen::Matrix<double, 5, 3> f;
  f.row(0) = rho * rel.transpose();
  for (int c = 0; c < 3; ++c) {
    f.row(1 + c) = rho * u(c) * rel.transpose();
    f(1 + c, c) += p;
  }
  f.row(4) = (w(4) * rel + p * u).transpose();
  return f;
}

/// Nodal boundary flux G . S of each boundary kind as documented for boundary_flux.
Eigen::Matrix<double, 5, 1> wall_or_outlet_flux(BoundaryKind kind, const Eigen::Matrix<double, 5, 1>& w,
                                                const Eigen::Vector3d& um, const Eigen::Vector3d& s) {
  const double rho = w(0);
  const Eigen::Vector3d u = w.segment<3>(1) / rho;
  const double p = (gamma_air - 1.0) * (w(4) - 0.5 * rho * u.squaredNorm());
  Eigen::Matrix<double, 5, 1> g = Eigen::Matrix<double, 5, 1>::Zero();
  switch (kind) {
    case BoundaryKind::extrapolate:
      return ale_flux(w, um) * s;
    case BoundaryKind::slip_wall:
      g.segment<3>(1) = p * s;
      return g;
    case BoundaryKind::moving_wall:
      g.segment<3>(1) = p * s;
      g(4) = p * um.dot(s);
      return g;
    default:
      BOOST_FAIL("kind not covered by this reference");
      return g;
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(edge_residual_equals_element_galerkin_residual) {
  Case c = make_case();
  const Eigen::Index n = c.w.cols();
  std::vector<double> prim;
  BOOST_REQUIRE_EQUAL(compute_primitives(c.w, gamma_air, prim), -1);
  State q;
  edge_flux(c.topo, c.geom, c.w, prim, c.u_mesh.data(), q);
  std::vector<std::vector<Primitive>> work;
  boundary_flux(c.topo, c.geom, c.w, prim, c.u_mesh.data(), Primitive{{0, 0, 0}, 1, 1}, gamma_air, work, q);

  // Element by element: -int grad(phi_i) . F_h dV with F_h = sum_k phi_k F_k, i.e. per tet
  // -V grad(phi_a) . (sum_b F_b) / 4, gradients from the inverse Jacobian.
  Eigen::Matrix<double, 5, Eigen::Dynamic> ref = Eigen::Matrix<double, 5, Eigen::Dynamic>::Zero(5, n);
  std::vector<Eigen::Matrix<double, 5, 3>> f(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    f[static_cast<std::size_t>(i)] = ale_flux(c.w.col(i).matrix(), c.u_mesh.row(i).transpose());
  double scale = 0.0;
  for (Eigen::Index t = 0; t < c.mesh.tet.rows(); ++t) {
    Eigen::Matrix3d jac;
    for (int j = 0; j < 3; ++j)
      jac.col(j) = (c.mesh.x.row(c.mesh.tet(t, j + 1)) - c.mesh.x.row(c.mesh.tet(t, 0))).transpose();
    const double vol = std::abs(jac.determinant()) / 6.0;
    const Eigen::Matrix3d inv = jac.inverse();
    Eigen::Matrix<double, 4, 3> grad;
    grad.bottomRows<3>() = inv;
    grad.row(0) = -inv.colwise().sum();
    Eigen::Matrix<double, 5, 3> fsum = Eigen::Matrix<double, 5, 3>::Zero();
    for (int b = 0; b < 4; ++b) fsum += f[static_cast<std::size_t>(c.mesh.tet(t, b))];
    for (int a = 0; a < 4; ++a) {
      const Eigen::Matrix<double, 5, 1> term = -vol / 4.0 * fsum * grad.row(a).transpose();
      ref.col(c.mesh.tet(t, a)) += term;
      scale = std::max(scale, term.cwiseAbs().maxCoeff());
    }
  }
  // Boundary: int_f phi_i G_h dS by the edge-midpoint rule (exact for the quadratic phi_i G_h).
  for (Eigen::Index fi = 0; fi < c.mesh.faces.tri.rows(); ++fi) {
    const BoundaryKind kind = c.mesh.faces.kind_of.at(c.mesh.faces.tag[static_cast<std::size_t>(fi)]);
    Index v[3];
    Eigen::Vector3d p[3];
    for (int j = 0; j < 3; ++j) {
      v[j] = c.mesh.faces.tri(fi, j);
      p[j] = c.mesh.x.row(v[j]).transpose();
    }
    // Outward: away from the box centre (the box is convex and the face lies on its side).
    Eigen::Vector3d s = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]);
    const Eigen::Vector3d centre(0.5, 0.45, 0.35);
    if (s.dot(p[0] - centre) < 0) s = -s;
    Eigen::Matrix<double, 5, 1> g[3];
    for (int j = 0; j < 3; ++j)
      g[j] = wall_or_outlet_flux(kind, c.w.col(v[j]).matrix(), c.u_mesh.row(v[j]).transpose(), s);
    for (int a = 0; a < 3; ++a)
      for (int m = 0; m < 3; ++m) {  // midpoint of edge (m, m+1)
        const int b0 = m, b1 = (m + 1) % 3;
        const double phi = (a == b0 || a == b1) ? 0.5 : 0.0;
        ref.col(v[a]) += (1.0 / 3.0) * phi * 0.5 * (g[b0] + g[b1]);
      }
  }
  const double diff = (q.matrix() - ref).cwiseAbs().maxCoeff();
  BOOST_TEST_MESSAGE("edge vs element residual: max difference " << diff << ", term scale " << scale);
  // Round-off: each nodal residual sums ~100 terms of size <= scale, so 1e-13 * scale is ~20x
  // the double-precision error bound; any formula error is O(scale).
  BOOST_TEST(diff < 1e-13 * scale);
}

BOOST_AUTO_TEST_CASE(mass_matrices_integrate_linear_fields_exactly) {
  Case c = make_case();
  const Eigen::Index n = c.w.cols();
  // For f = 1 + 2x - y + 3z: int f dV = sum_i ML_i f_i and int f^2 dV = f^T M f, both exact for
  // P1. Reference: 4-point Gauss rule on each tet (exact for quadratics).
  auto fn = [](const Eigen::Vector3d& p) { return 1.0 + 2.0 * p.x() - p.y() + 3.0 * p.z(); };
  double ref1 = 0.0, ref2 = 0.0, vol = 0.0;
  const double qa = 0.5854101966249685, qb = 0.1381966011250105;
  for (Eigen::Index t = 0; t < c.mesh.tet.rows(); ++t) {
    Eigen::Vector3d p[4];
    for (int j = 0; j < 4; ++j) p[j] = c.mesh.x.row(c.mesh.tet(t, j)).transpose();
    const double v = std::abs((p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]))) / 6.0;
    vol += v;
    for (int q = 0; q < 4; ++q) {
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (int j = 0; j < 4; ++j) x += (j == q ? qa : qb) * p[j];
      ref1 += v / 4.0 * fn(x);
      ref2 += v / 4.0 * fn(x) * fn(x);
    }
  }
  State fw(5, n);
  for (Eigen::Index i = 0; i < n; ++i) fw.col(i).setConstant(fn(c.mesh.x.row(i).transpose()));
  State mf;
  mass_product(c.topo, c.geom, fw, mf);
  double s1 = 0.0, s2 = 0.0, row_sum_err = 0.0;
  State ones = State::Ones(5, n), m1;
  mass_product(c.topo, c.geom, ones, m1);
  for (Eigen::Index i = 0; i < n; ++i) {
    s1 += c.geom.mass_lumped[static_cast<std::size_t>(i)] * fw(0, i);
    s2 += fw(0, i) * mf(0, i);
    row_sum_err = std::max(row_sum_err, std::abs(m1(0, i) - c.geom.mass_lumped[static_cast<std::size_t>(i)]));
  }
  BOOST_TEST_MESSAGE("int f: " << s1 << " vs " << ref1 << "; int f^2: " << s2 << " vs " << ref2);
  // Round-off of sums of a few thousand positive terms: 1e-13 relative.
  BOOST_TEST(std::abs(c.geom.volume - 0.63) < 1e-13);
  BOOST_TEST(std::abs(vol - 0.63) < 1e-13);
  BOOST_TEST(std::abs(s1 - ref1) < 1e-13 * std::abs(ref1));
  BOOST_TEST(std::abs(s2 - ref2) < 1e-13 * std::abs(ref2));
  BOOST_TEST(row_sum_err < 1e-15);
}

BOOST_AUTO_TEST_CASE(edge_coefficients_close_at_every_node) {
  // sum_k eta_ik + sum_f S_f / 3 = 0 at every node: the discrete form of int grad(phi_i) dV =
  // int phi_i n dS, which is what makes a uniform flow an exact steady state.
  Case c = make_case();
  Points3 sum = Points3::Zero(c.w.cols(), 3);
  for (Index e = 0; e < c.topo.n_edges(); ++e) {
    sum.row(c.topo.edge(e, 0)) += c.geom.eta.row(e);
    sum.row(c.topo.edge(e, 1)) -= c.geom.eta.row(e);
  }
  for (std::size_t g = 0; g < c.topo.group.size(); ++g)
    for (Eigen::Index f = 0; f < c.topo.group[g].face.rows(); ++f)
      for (int j = 0; j < 3; ++j) sum.row(c.topo.group[g].face(f, j)) += c.geom.group[g].area_normal.row(f) / 3.0;
  // Areas are ~0.02 here; 1e-15 is a few ulps of the largest term.
  BOOST_TEST(sum.cwiseAbs().maxCoeff() < 1e-15);
}
