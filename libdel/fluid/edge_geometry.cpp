// Edge coefficients, mass matrices and boundary normals from node positions (see the header).
#include "libdel/fluid/edge_geometry.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "libdel/core/error.hpp"

namespace del::fluid {

namespace {

/// Edge vectors a = x1 - x0, b = x2 - x0, d = x3 - x0 of tet v.
inline void edge_vectors(const double* xp, const Index* v, double a[3], double b[3], double d[3]) {
  const double* x0 = xp + 3 * v[0];
  for (int j = 0; j < 3; ++j) {
    a[j] = xp[3 * v[1] + j] - x0[j];
    b[j] = xp[3 * v[2] + j] - x0[j];
    d[j] = xp[3 * v[3] + j] - x0[j];
  }
}

/// det = a . (b x d) > 0 or the exit-1 failure naming tet c; returns the volume det / 6.
inline double checked_volume(Index c, const Index* v, const double a[3], const double g1[3]) {
  const double det = a[0] * g1[0] + a[1] * g1[1] + a[2] * g1[2];
  DEL_CHECK(det > 0.0, "tet " << c << " (nodes " << v[0] << ", " << v[1] << ", " << v[2] << ", " << v[3]
                              << ") has non-positive volume " << det / 6.0 << ": the mesh is tangled");
  return det / 6.0;
}

}  // namespace

void EdgeGeometry::reset_mass(Index n_edges, Index n_nodes) {
  mass_edge.assign(static_cast<std::size_t>(n_edges), 0.0);
  mass_diag.assign(static_cast<std::size_t>(n_nodes), 0.0);
  mass_lumped.assign(static_cast<std::size_t>(n_nodes), 0.0);
  volume = 0.0;
}

void EdgeGeometry::add_tet_mass(const Index* v, const Index* te, double vol) {
  volume += vol;
  const double m20 = vol / 20.0, m10 = vol / 10.0, m4 = vol / 4.0;
  for (int p = 0; p < 6; ++p) mass_edge[static_cast<std::size_t>(te[p])] += m20;
  for (int j = 0; j < 4; ++j) {
    mass_diag[static_cast<std::size_t>(v[j])] += m10;
    mass_lumped[static_cast<std::size_t>(v[j])] += m4;
  }
}

void EdgeGeometry::finish_mass() {
  mass_lumped_inv.resize(mass_lumped.size());
  for (std::size_t i = 0; i < mass_lumped.size(); ++i) mass_lumped_inv[i] = 1.0 / mass_lumped[i];
}

void EdgeGeometry::update(const EdgeTopology& topo, const Points3& x) {
  const Index n = topo.n_nodes;
  const Index n_e = topo.n_edges();
  DEL_REQUIRE(x.rows() == n, "positions have " << x.rows() << " rows for a mesh of " << n << " nodes");
  eta.setZero(n_e, 3);
  reset_mass(n_e, n);

  const double* xp = x.data();
  double* ep = eta.data();
  for (Index c = 0; c < topo.n_tets(); ++c) {
    const Index* v = &topo.tet(c, 0);
    double a[3], b[3], d[3];
    edge_vectors(xp, v, a, b, d);
    // Rows of the adjugate of J = [a b d] (columns): g1 = b x d, g2 = d x a, g3 = a x b, so that
    // grad(phi_a) = g_a / det and det = a . (b x d).
    double g[4][3];
    g[1][0] = b[1] * d[2] - b[2] * d[1];
    g[1][1] = b[2] * d[0] - b[0] * d[2];
    g[1][2] = b[0] * d[1] - b[1] * d[0];
    g[2][0] = d[1] * a[2] - d[2] * a[1];
    g[2][1] = d[2] * a[0] - d[0] * a[2];
    g[2][2] = d[0] * a[1] - d[1] * a[0];
    g[3][0] = a[1] * b[2] - a[2] * b[1];
    g[3][1] = a[2] * b[0] - a[0] * b[2];
    g[3][2] = a[0] * b[1] - a[1] * b[0];
    for (int j = 0; j < 3; ++j) g[0][j] = -(g[1][j] + g[2][j] + g[3][j]);
    const double vol = checked_volume(c, v, a, g[1]);
    // The six edges written out (tet_edge_pair order), the orientation sign as arithmetic rather
    // than a data-dependent branch.
    const Index* te = &topo.tet_edge(c, 0);
    const unsigned forward = topo.tet_edge_forward[static_cast<std::size_t>(c)];
    auto add_edge = [&](int p, int la, int lb) {
      // eta for the edge oriented from -> to: V/4 (grad phi_to - grad phi_from) = (g_to - g_from) / 24
      // (the orientation is the topology's, by global node number, so a rank's sign is the serial one).
      const double s = static_cast<double>(2 * static_cast<int>((forward >> p) & 1u) - 1) * (1.0 / 24.0);
      double* eq = ep + 3 * te[p];
      eq[0] += s * (g[lb][0] - g[la][0]);
      eq[1] += s * (g[lb][1] - g[la][1]);
      eq[2] += s * (g[lb][2] - g[la][2]);
    };
    add_edge(0, 0, 1);
    add_edge(1, 0, 2);
    add_edge(2, 0, 3);
    add_edge(3, 1, 2);
    add_edge(4, 1, 3);
    add_edge(5, 2, 3);
    add_tet_mass(v, te, vol);
  }

  eta_norm.resize(static_cast<std::size_t>(n_e));
  for (Index e = 0; e < n_e; ++e)
    eta_norm[static_cast<std::size_t>(e)] =
        std::sqrt(ep[3 * e] * ep[3 * e] + ep[3 * e + 1] * ep[3 * e + 1] + ep[3 * e + 2] * ep[3 * e + 2]);
  finish_mass();

  group.resize(topo.group.size());
  for (std::size_t gi = 0; gi < topo.group.size(); ++gi) {
    const auto& tg = topo.group[gi];
    auto& bg = group[gi];
    bg.area_normal.resize(tg.face.rows(), 3);
    bg.node_normal.setZero(static_cast<Eigen::Index>(tg.node.size()), 3);
    for (Eigen::Index f = 0; f < tg.face.rows(); ++f) {
      const Eigen::Vector3d p0 = x.row(tg.face(f, 0));
      const Eigen::Vector3d s =
          0.5 * (Eigen::Vector3d(x.row(tg.face(f, 1))) - p0).cross(Eigen::Vector3d(x.row(tg.face(f, 2))) - p0);
      bg.area_normal.row(f) = s;
      for (int j = 0; j < 3; ++j) bg.node_normal.row(tg.face_local(f, j)) += s.transpose();
    }
    for (Eigen::Index i = 0; i < bg.node_normal.rows(); ++i) bg.node_normal.row(i).normalize();
  }
}

void EdgeGeometry::update_mass(const EdgeTopology& topo, const Points3& x) {
  DEL_REQUIRE(x.rows() == topo.n_nodes,
              "positions have " << x.rows() << " rows for a mesh of " << topo.n_nodes << " nodes");
  reset_mass(topo.n_edges(), topo.n_nodes);
  const double* xp = x.data();
  for (Index c = 0; c < topo.n_tets(); ++c) {
    const Index* v = &topo.tet(c, 0);
    double a[3], b[3], d[3];
    edge_vectors(xp, v, a, b, d);
    // g1 = b x d as update() forms it, so the volume rounds the same.
    const double g1[3] = {b[1] * d[2] - b[2] * d[1], b[2] * d[0] - b[0] * d[2], b[0] * d[1] - b[1] * d[0]};
    add_tet_mass(v, &topo.tet_edge(c, 0), checked_volume(c, v, a, g1));
  }
  finish_mass();
}

void EdgeGeometry::interpolate_mass(const EdgeGeometry& m0, const EdgeGeometry& m1, double a) {
  DEL_REQUIRE(m0.mass_edge.size() == m1.mass_edge.size() && m0.mass_diag.size() == m1.mass_diag.size(),
              "mass interpolation between geometries of different meshes");
  const double b = 1.0 - a;
  auto mix = [&](const std::vector<double>& p, const std::vector<double>& q, std::vector<double>& out) {
    out.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = b * p[i] + a * q[i];
  };
  mix(m0.mass_edge, m1.mass_edge, mass_edge);
  mix(m0.mass_diag, m1.mass_diag, mass_diag);
  mix(m0.mass_lumped, m1.mass_lumped, mass_lumped);
  finish_mass();
  volume = b * m0.volume + a * m1.volume;
}

}  // namespace del::fluid
