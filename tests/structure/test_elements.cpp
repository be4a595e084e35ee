// The plate element (docs/verification.md Structure 1 and the rigid-body part of 2): CST and DST patch
// tests on an irregular patch, rigid-body motions, element rank, and the thin-plate limit of the
// DST (a Timoshenko cantilever strip and a simply supported square plate, h/L down to 1e-5, with
// no shear locking).
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <boost/test/unit_test.hpp>

#include "libdel/structure/assembly.hpp"
#include "libdel/structure/element.hpp"
#include "plate_cases.hpp"

using namespace del::structure;
namespace tt = boost::test_tools;

namespace {

// A 4 x 4-cell unit square whose interior nodes are moved off the grid (deterministically, by up
// to 0.08 of the 0.25 cell), so that no two elements have the same shape.
PlateMesh irregular_patch() {
  PlateMesh m = testing::rectangle(1.0, 1.0, 4, 4, false);
  for (del::Index j = 1; j < 4; ++j)
    for (del::Index i = 1; i < 4; ++i) {
      const del::Index n = i + 5 * j;
      m.nodes(n, 0) += 0.08 * std::sin(3.1 * n + 0.7);
      m.nodes(n, 1) += 0.08 * std::cos(2.3 * n + 0.1);
    }
  return PlateMesh::build(m.nodes, m.tris, m.clamped, "irregular patch");
}

bool on_boundary(const PlateMesh& m, del::Index n) {
  const double x = m.nodes(n, 0), y = m.nodes(n, 1);
  return x == 0 || y == 0 || x == 1 || y == 1;
}

// Solves K q = f with the freedoms flagged in `fixed` held at the values in `q` (returned filled).
Eigen::VectorXd solve_with(const SparseMatrix& k, const std::vector<bool>& fixed, Eigen::VectorXd q,
                           const Eigen::VectorXd& f) {
  const DofMap dofs(fixed);
  Eigen::VectorXd q_fixed = q;
  for (del::Index g = 0; g < dofs.n_full(); ++g)
    if (!fixed[g]) q_fixed(g) = 0;
  const Eigen::VectorXd rhs = dofs.restrict(f - k * q_fixed);
  Eigen::SimplicialLDLT<SparseMatrix> solver(restrict(k, dofs));
  BOOST_REQUIRE(solver.info() == Eigen::Success);
  const Eigen::VectorXd qf = solver.solve(rhs);
  for (del::Index r = 0; r < dofs.n_free(); ++r) q(dofs.full(r)) = qf(r);
  return q;
}

// Node-major global vector from a field (u, v, w, beta_x, beta_y)(x, y).
template <class Field>
Eigen::VectorXd sample(const PlateMesh& m, Field field) {
  Eigen::VectorXd q(m.n_dofs());
  for (del::Index n = 0; n < m.n_nodes(); ++n)
    q.segment<n_dof_per_node>(n_dof_per_node * n) = field(m.nodes(n, 0), m.nodes(n, 1));
  return q;
}

using Vec5 = Eigen::Matrix<double, n_dof_per_node, 1>;

}  // namespace

BOOST_AUTO_TEST_CASE(cst_patch_reproduces_constant_membrane_strain) {
  const PlateMesh m = irregular_patch();
  const PlateMaterial mat = testing::aluminium(0.01);
  // u = 1e-3 (1 + 2x - 3y), v = 1e-3 (-1 + 4x + 5y): eps = 1e-3 (2, 5, 1).
  auto exact = [](double x, double y) {
    Vec5 q;
    q << 1e-3 * (1 + 2 * x - 3 * y), 1e-3 * (-1 + 4 * x + 5 * y), 0, 0, 0;
    return q;
  };
  const Eigen::VectorXd q_exact = sample(m, exact);
  std::vector<bool> fixed(m.n_dofs(), false);
  for (del::Index n = 0; n < m.n_nodes(); ++n)
    for (int c = 0; c < n_dof_per_node; ++c)
      fixed[n_dof_per_node * n + c] = on_boundary(m, n) || c >= Dof::w;  // bending held at 0
  Eigen::VectorXd start = q_exact;
  for (del::Index g = 0; g < m.n_dofs(); ++g)
    if (!fixed[g]) start(g) = 0;
  const Eigen::VectorXd q = solve_with(assemble_stiffness(m, mat), fixed, start, Eigen::VectorXd::Zero(m.n_dofs()));
  BOOST_TEST((q - q_exact).cwiseAbs().maxCoeff() < 1e-14);
  for (del::Index t = 0; t < m.n_tris(); ++t) {
    Eigen::Matrix<double, 6, 1> qm;
    for (int c = 0; c < 3; ++c) qm.segment<2>(2 * c) = q.segment<2>(n_dof_per_node * m.tris(t, c));
    const Eigen::Vector3d eps = cst_strain_matrix(m.corners(t)) * qm;
    BOOST_TEST((eps - Eigen::Vector3d(2e-3, 5e-3, 1e-3)).norm() < 1e-14);
  }
}

// w = a x^2 + b x y + c y^2 + d x + e y + f with beta = -grad w: constant curvature
// kappa = -(2a, 2c, 2b), gamma = 0, an exact solution of Reissner-Mindlin as well as Kirchhoff
// theory (constant moments, no shear force).
struct ConstantCurvature {
  double a = 0.3, b = -0.2, c = 0.5, d = 0.1, e = -0.4, f = 0.05;
  Vec5 operator()(double x, double y) const {
    Vec5 q;
    q << 0, 0, a * x * x + b * x * y + c * y * y + d * x + e * y + f, -(2 * a * x + b * y + d),
        -(b * x + 2 * c * y + e);
    return q;
  }
  Eigen::Vector3d kappa() const { return {-2 * a, -2 * c, -2 * b}; }
};

// Largest error of the patch solution (boundary nodes held at the exact field, interior solved,
// membrane held at 0) against the exact field, relative to the largest exact value.
double patch_error(const PlateMesh& m, const PlateMaterial& mat, const ConstantCurvature& field) {
  const Eigen::VectorXd q_exact = sample(m, field);
  std::vector<bool> fixed(m.n_dofs(), false);
  for (del::Index n = 0; n < m.n_nodes(); ++n)
    for (int k = 0; k < n_dof_per_node; ++k) fixed[n_dof_per_node * n + k] = on_boundary(m, n) || k < Dof::w;
  Eigen::VectorXd start = q_exact;
  for (del::Index g = 0; g < m.n_dofs(); ++g)
    if (!fixed[g]) start(g) = 0;
  const Eigen::VectorXd q = solve_with(assemble_stiffness(m, mat), fixed, start, Eigen::VectorXd::Zero(m.n_dofs()));
  return (q - q_exact).cwiseAbs().maxCoeff() / q_exact.cwiseAbs().maxCoeff();
}

BOOST_AUTO_TEST_CASE(dst_element_reproduces_constant_curvature_exactly) {
  // Element by element, at any thickness: the mid-side corrections vanish, the shear is zero and
  // the curvature is the exact one everywhere in the element.
  const PlateMesh m = irregular_patch();
  const ConstantCurvature field;
  const Eigen::VectorXd q = sample(m, field);
  for (const double h : {0.3, 1e-3}) {
    const PlateMaterial mat = testing::aluminium(h);
    for (del::Index t = 0; t < m.n_tris(); ++t) {
      const DstKinematics dst(m.corners(t), mat);
      Eigen::Matrix<double, 9, 1> qb;
      for (int k = 0; k < 3; ++k) qb.segment<3>(3 * k) = q.segment<3>(n_dof_per_node * m.tris(t, k) + Dof::w);
      BOOST_TEST((dst.midside() * qb).norm() < 1e-14);
      BOOST_TEST((dst.shear() * qb).norm() < 1e-14);
      for (const Eigen::Vector3d& L : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.2, 0.3, 0.5)})
        BOOST_TEST((dst.curvature(L) * qb - field.kappa()).norm() < 1e-13);
      // The rotations interpolate the exact (linear) field.
      const Eigen::Vector3d L(0.2, 0.3, 0.5);
      const Eigen::Vector2d x = L.transpose() * m.corners(t);
      BOOST_TEST((dst.rotations(L) * qb - field(x(0), x(1)).tail<2>()).norm() < 1e-14);
    }
  }
}

BOOST_AUTO_TEST_CASE(dst_patch_reproduces_constant_curvature) {
  const ConstantCurvature field;
  // Thin plates (the regime of the wings and of every test of docs/verification.md): exact on an
  // irregular patch. Any thickness: exact on a patch of square cells.
  BOOST_TEST(patch_error(irregular_patch(), testing::aluminium(1e-6), field) < 1e-11);
  BOOST_TEST(patch_error(testing::rectangle(1.0, 1.0, 4, 4, false), testing::aluminium(0.3), field) < 1e-12);
  // On an irregular patch of thick elements the published DST (the same in Code_Aster's DST)
  // misses the constant-curvature state by O((h/L)^2): its shear correction couples the three
  // sides through the element's own equilibrium, which neighbouring elements do not share
  // (README.md, "Known limits"). Held here to its measured size, so that a change shows.
  const double e1 = patch_error(irregular_patch(), testing::aluminium(1e-2), field);
  const double e2 = patch_error(irregular_patch(), testing::aluminium(5e-3), field);
  BOOST_TEST_MESSAGE("irregular patch, cells 0.25: error " << e1 << " at h = 0.01, " << e2 << " at h = 0.005");
  BOOST_TEST(e1 < 2e-4);
  BOOST_TEST(e1 / e2 == 4.0, tt::tolerance(0.05));
}

BOOST_AUTO_TEST_CASE(element_has_exactly_the_six_rigid_body_motions) {
  Corners xy;
  xy << 0.1, -0.2, 1.3, 0.15, 0.4, 0.9;
  for (const double h : {0.2, 1e-3}) {
    const PlateMaterial mat = testing::aluminium(h);
    const ElementMatrix k = plate_stiffness(xy, mat);
    BOOST_TEST((k - k.transpose()).norm() < 1e-12 * k.norm());
    // Rigid motions: translations u, v, w; in-plane rotation; the two tilts w = x, w = y.
    Eigen::Matrix<double, 15, 6> rigid = Eigen::Matrix<double, 15, 6>::Zero();
    for (int c = 0; c < 3; ++c) {
      const double x = xy(c, 0), y = xy(c, 1);
      const int o = n_dof_per_node * c;
      rigid(o + Dof::u, 0) = 1;
      rigid(o + Dof::v, 1) = 1;
      rigid(o + Dof::w, 2) = 1;
      rigid(o + Dof::u, 3) = -y, rigid(o + Dof::v, 3) = x;
      rigid(o + Dof::w, 4) = x, rigid(o + Dof::beta_x, 4) = -1;
      rigid(o + Dof::w, 5) = y, rigid(o + Dof::beta_y, 5) = -1;
    }
    BOOST_TEST((k * rigid).norm() < 1e-12 * k.norm());
    // ... and no other zero-energy motion: 15 - 6 = 9 positive eigenvalues.
    const Eigen::SelfAdjointEigenSolver<ElementMatrix> es(k);
    const auto ev = es.eigenvalues();
    for (int i = 0; i < 6; ++i) BOOST_TEST(std::abs(ev(i)) < 1e-10 * ev(14));
    BOOST_TEST(ev(6) > 1e-8 * ev(14));
    const ElementMatrix mass = plate_mass(xy, mat);
    BOOST_TEST(Eigen::SelfAdjointEigenSolver<ElementMatrix>(mass).eigenvalues().minCoeff() > 0);
    // Mass of the rigid translation: rho h A.
    BOOST_TEST(rigid.col(2).dot(mass * rigid.col(2)) == mat.density * h * triangle_area(xy), tt::tolerance(1e-12));
  }
}

// A cantilever strip (span L along y, width b, nu = 0) under a tip shear force P is a Timoshenko
// beam: tip deflection P L^3 / (3 E I) + P L / (k G b h), I = b h^3 / 12. From h/L = 1e-2 (element
// h/L_e = 0.2, as thick as the wings' elements get) down to 1e-5 the answer holds: no locking.
BOOST_AUTO_TEST_CASE(cantilever_strip_is_a_timoshenko_beam_down_to_very_thin) {
  const double len = 1.0, width = 0.1, force = 1.0;
  const PlateMesh m = testing::rectangle(width, len, 2, 16);
  for (const double h : {1e-2, 1e-3, 1e-5}) {
    BOOST_TEST_CONTEXT("h/L = " << h) {
      PlateMaterial mat{1e9, 0.0, 1000, h};
      const double inertia = width * h * h * h / 12;
      const double exact = force * len * len * len / (3 * mat.youngs_modulus * inertia) +
                           force * len / (mat.shear_factor * mat.shear_modulus() * width * h);
      Eigen::VectorXd f = Eigen::VectorXd::Zero(m.n_dofs());
      const del::Index tip = 16 * 3;  // first node of the tip row
      f(n_dof_per_node * tip + Dof::w) = force / 4;
      f(n_dof_per_node * (tip + 1) + Dof::w) = force / 2;
      f(n_dof_per_node * (tip + 2) + Dof::w) = force / 4;
      const DofMap dofs = DofMap::clamped(m);
      Eigen::SimplicialLDLT<SparseMatrix> solver(restrict(assemble_stiffness(m, mat), dofs));
      const Eigen::VectorXd q = dofs.expand(solver.solve(dofs.restrict(f)));
      const double w_tip = q(n_dof_per_node * (tip + 1) + Dof::w);
      BOOST_TEST(w_tip / exact == 1.0, tt::tolerance(2e-3));
    }
  }
}

// Simply supported square plate (w = 0 on the edges, rotations free) under uniform pressure q:
// thin-plate centre deflection 0.00406235 q a^4 / D (Timoshenko and Woinowsky-Krieger, Theory of
// Plates and Shells, table 8). The error must fall with refinement, and be the same for
// a/h = 1e3 and 1e5: no shear locking.
BOOST_AUTO_TEST_CASE(simply_supported_plate_converges_to_kirchhoff_without_locking) {
  const double a = 1.0, q = 1.0, coefficient = 0.00406235;
  for (const double h : {1e-3, 1e-5}) {
    const PlateMaterial mat{1e9, 0.3, 1000, h};
    double previous = 1;
    for (const int n : {4, 8, 16}) {
      const PlateMesh m = testing::rectangle(a, a, n, n, false);
      std::vector<bool> fixed(m.n_dofs(), false);
      Eigen::VectorXd f = Eigen::VectorXd::Zero(m.n_dofs());
      for (del::Index node = 0; node < m.n_nodes(); ++node) {
        fixed[n_dof_per_node * node + Dof::u] = fixed[n_dof_per_node * node + Dof::v] = true;
        fixed[n_dof_per_node * node + Dof::w] = on_boundary(m, node);
      }
      for (del::Index t = 0; t < m.n_tris(); ++t)
        for (int c = 0; c < 3; ++c) f(n_dof_per_node * m.tris(t, c) + Dof::w) += q * triangle_area(m.corners(t)) / 3;
      const Eigen::VectorXd sol = solve_with(assemble_stiffness(m, mat), fixed, Eigen::VectorXd::Zero(m.n_dofs()), f);
      const del::Index centre = n / 2 + (n + 1) * (n / 2);
      const double ratio =
          sol(n_dof_per_node * centre + Dof::w) * mat.bending_stiffness() / (q * a * a * a * a) / coefficient;
      const double error = std::abs(ratio - 1);
      BOOST_TEST_MESSAGE("a/h = " << a / h << ", " << n << " x " << n << ": w_c / w_Kirchhoff = " << ratio);
      BOOST_TEST(error < previous);
      previous = error;
    }
    BOOST_TEST(previous < 0.01);
  }
}
