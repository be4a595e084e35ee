// Mirror symmetry of the discrete operator (groundwork for docs/verification.md Flow 5, zero lift of
// a symmetric wing): on a mesh that is its own mirror image in the plane z = 0.5, a mirrored
// state gives a mirrored residual (rho, rho u, rho v, rho e even, rho w odd) to round-off,
// including dissipation, far field and walls.
#include <boost/test/unit_test.hpp>

#include <array>
#include <random>

#include "box_mesh.hpp"
#include "libdel/fluid/flow_solver.hpp"
#include "libdel/parallel/comm.hpp"

using namespace del;
using namespace del::fluid;

namespace {

struct Mirrored {
  Points3 x;
  Tets tet;
  BoundaryFaces faces;
  std::vector<Index> image;  ///< mirror image of every node
};

/// The lower half (a box mesh on z in [0, 0.5]) plus its mirror image in z = 0.5; nodes on the
/// plane are shared, tets and faces are mirrored one to one (z_min faces become z_max).
Mirrored mirror_box(const test::BoxMesh& half) {
  const Index n = static_cast<Index>(half.x.rows());
  std::vector<Index> up(static_cast<std::size_t>(n));
  Index next = n;
  for (Index i = 0; i < n; ++i) up[static_cast<std::size_t>(i)] = half.x(i, 2) == 0.5 ? i : next++;
  Mirrored m;
  m.x.resize(next, 3);
  m.image.resize(static_cast<std::size_t>(next));
  for (Index i = 0; i < n; ++i) {
    const Index j = up[static_cast<std::size_t>(i)];
    m.x.row(i) = half.x.row(i);
    m.x.row(j) = half.x.row(i);
    m.x(j, 2) = 1.0 - half.x(i, 2);
    m.image[static_cast<std::size_t>(i)] = j;
    m.image[static_cast<std::size_t>(j)] = i;
  }
  m.tet.resize(2 * half.tet.rows(), 4);
  for (Eigen::Index t = 0; t < half.tet.rows(); ++t)
    for (int c = 0; c < 4; ++c) {
      m.tet(t, c) = half.tet(t, c);
      m.tet(t + half.tet.rows(), c) = up[static_cast<std::size_t>(half.tet(t, c))];
    }
  std::vector<std::array<Index, 3>> tri;
  for (Eigen::Index f = 0; f < half.faces.tri.rows(); ++f) {
    const int tag = half.faces.tag[static_cast<std::size_t>(f)];
    if (tag == test::z_max) continue;  // the mirror plane is interior
    tri.push_back({half.faces.tri(f, 0), half.faces.tri(f, 1), half.faces.tri(f, 2)});
    m.faces.tag.push_back(tag);
    tri.push_back({up[static_cast<std::size_t>(half.faces.tri(f, 0))],
                   up[static_cast<std::size_t>(half.faces.tri(f, 1))],
                   up[static_cast<std::size_t>(half.faces.tri(f, 2))]});
    m.faces.tag.push_back(tag == test::z_min ? test::z_max : tag);
  }
  m.faces.tri.resize(static_cast<Eigen::Index>(tri.size()), 3);
  for (std::size_t f = 0; f < tri.size(); ++f)
    for (int j = 0; j < 3; ++j) m.faces.tri(static_cast<Eigen::Index>(f), j) = tri[f][static_cast<std::size_t>(j)];
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(mirrored_state_gives_mirrored_residual) {
  auto half = test::make_box(6, 5, 4, {0, 0, 0}, {1.2, 1.0, 0.5});
  test::perturb_interior(half, 0.2, 9);
  Mirrored m = mirror_box(half);
  m.faces.kind_of = {{test::x_min, BoundaryKind::far_field},   {test::x_max, BoundaryKind::far_field},
                     {test::y_min, BoundaryKind::slip_wall},   {test::y_max, BoundaryKind::slip_wall},
                     {test::z_min, BoundaryKind::moving_wall}, {test::z_max, BoundaryKind::moving_wall}};
  const Eigen::Index n = m.x.rows();
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  State w(5, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Index j = m.image[static_cast<std::size_t>(i)];
    if (j < i) continue;
    Eigen::Vector3d u(0.6 + 0.1 * r(gen), 0.1 * r(gen), 0.1 * r(gen));
    if (j == i) u.z() = 0.0;  // on the plane the mirrored state must be itself
    w.col(i) = conserved(1.0 + 0.1 * r(gen), u, 0.7 + 0.05 * r(gen), 1.4).array();
    w.col(j) = w.col(i);
    w(3, j) = -w(3, i);
  }
  par::SingleRank comm;
  const FreeStream fs{1.0, Eigen::Vector3d(0.6, 0, 0), 1.0 / 1.4};
  FlowSolver s(build_edge_topology(m.x, m.tet, m.faces), fs, FlowOptions{}, comm, comm);
  s.set_mesh(m.x);
  s.begin_step(w);
  s.stage_residual(1, w);  // flux, boundary closure and dissipation
  const State& res = s.residual();
  const double scale = res.abs().maxCoeff();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Index j = m.image[static_cast<std::size_t>(i)];
    for (int c = 0; c < 5; ++c) worst = std::max(worst, std::abs(res(c, i) - (c == 3 ? -1.0 : 1.0) * res(c, j)));
  }
  BOOST_TEST_MESSAGE("mirror defect of the residual " << worst << " (residual scale " << scale << ")");
  // Round-off: the two halves sum the same terms in different orders; 1e-13 of the scale.
  BOOST_TEST(worst < 1e-13 * scale);
  // The total z-force-like sum of the rho w residual over the mesh is zero by symmetry.
  BOOST_TEST(std::abs(res.row(3).sum()) < 1e-13 * scale * std::sqrt(static_cast<double>(n)));
}
