#pragma once
// The tunnel-mode check shared by the tunnel tests: the wing surface is kept exactly (nodes
// first, in wing.h5 order; triangles first, in order), the volume equals box minus wing, cells
// are positive, faces have one or two cells, the domain is a ball (Euler characteristic 1), and
// the quality bounds hold.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace tunnel_check {

using del::test::TempDir;

/// Meshes data/wings/<model>.toml (wingmesh --resolution wing_res, then advfront --resolution
/// mesh_res) and checks the contract, the volume, the topology, the node count (within
/// [nn_lo, nn_hi]) and the mesh quality goals of docs/verification.md.
inline void check_wing(const std::string& model, double semispan_chords, const std::string& wing_res,
                       const std::string& mesh_res, std::size_t nn_lo, std::size_t nn_hi) {
  TempDir d("advfront-tunnel");
  const std::string bin = DEL_BIN_DIR;
  BOOST_REQUIRE_EQUAL(del::test::run_program(bin + "/wingmesh " + std::string(DEL_SOURCE_DIR) + "/data/wings/" + model +
                                             ".toml --resolution " + wing_res + " -q -o " + d.file("wing.h5")),
                      0);
  BOOST_REQUIRE_EQUAL(del::test::run_program(bin + "/advfront " + d.file("wing.h5") + " --resolution " + mesh_res +
                                             " -o " + d.file("mesh.h5") + " > " + d.file("log.txt") + " 2>&1"),
                      0);
  del::io::InputFile wing(d.file("wing.h5"), del::io::schema::wing);
  del::io::InputFile mesh(d.file("mesh.h5"), del::io::schema::mesh);
  mesh.require_made_from("wing", wing);
  const auto wn = wing.root().read<double>("surface/nodes", {0, 3});
  const auto wt = wing.root().read<std::int32_t>("surface/tris", {0, 3});
  const auto x = mesh.root().read<double>("nodes", {0, 3});
  const auto tets = mesh.root().read<std::int32_t>("tets", {0, 4});
  const auto bf = mesh.root().read<std::int32_t>("boundary/faces", {0, 3});
  const auto tags = mesh.root().read<std::int32_t>("boundary/tags");
  const std::size_t nw = wn.size() / 3, ntw = wt.size() / 3, nn = x.size() / 3, nt = tets.size() / 4;
  BOOST_TEST_MESSAGE(model << ": " << nn << " nodes, " << nt << " tets");
  BOOST_CHECK_MESSAGE(nn >= nn_lo && nn <= nn_hi, nn << " nodes, expected " << nn_lo << ".." << nn_hi);
  BOOST_CHECK_EQUAL(mesh.root().attr_int("n_fixed_nodes"), static_cast<std::int64_t>(nw));
  for (std::size_t i = 0; i < 3 * nw; ++i) BOOST_REQUIRE_EQUAL(x[i], wn[i]);
  // Wing triangles first, same nodes, orientation reversed (wing.h5 points into the air, the
  // boundary faces of mesh.h5 point out of the domain).
  for (std::size_t t = 0; t < ntw; ++t) {
    BOOST_REQUIRE_EQUAL(tags[t], 1);
    const int a = wt[3 * t], b = wt[3 * t + 1], c = wt[3 * t + 2];
    const int p = bf[3 * t], q = bf[3 * t + 1], r = bf[3 * t + 2];
    const bool reversed = (p == a && q == c && r == b) || (p == c && q == b && r == a) || (p == b && q == a && r == c);
    BOOST_REQUIRE(reversed);
  }
  for (std::size_t t = ntw; t < tags.size(); ++t) BOOST_REQUIRE(tags[t] >= 2 && tags[t] <= 7);
  // Volume: box (docs/wings.md defaults: x -2..4, z -2..2, y 0..ceil(2 b/2) root chords, c_r = 1 m)
  // minus the wing. The wing volume, closed by the root plane y = 0, is sum over its
  // triangles of y_centroid * (n_y area) (divergence theorem with the field (0, y, 0), which
  // vanishes on y = 0), from wing.h5 alone.
  double vwing = 0;
  for (std::size_t t = 0; t < ntw; ++t) {
    const double* A = &wn[3 * wt[3 * t]];
    const double* B = &wn[3 * wt[3 * t + 1]];
    const double* C = &wn[3 * wt[3 * t + 2]];
    const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]}, v[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
    const double ny = 0.5 * (u[2] * v[0] - u[0] * v[2]);
    vwing += (A[1] + B[1] + C[1]) / 3.0 * ny;  // wing.h5 normals point out of the wing
  }
  BOOST_CHECK_GT(vwing, 0.0);
  const double box = 6.0 * 4.0 * std::ceil(2 * semispan_chords - 1e-9);
  double vol = 0;
  std::map<std::array<int, 3>, int> faces;
  std::set<std::array<int, 2>> edges;
  std::vector<int> used(nn, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const int* c = &tets[4 * t];
    const double* P[4] = {&x[3 * c[0]], &x[3 * c[1]], &x[3 * c[2]], &x[3 * c[3]]};
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) m[i][k] = P[i + 1][k] - P[0][k];
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    BOOST_REQUIRE_GT(det, 0.0);
    vol += det / 6.0;
    for (int i = 0; i < 4; ++i) {
      used[c[i]] = 1;
      std::array<int, 3> f{c[(i + 1) % 4], c[(i + 2) % 4], c[(i + 3) % 4]};
      std::sort(f.begin(), f.end());
      ++faces[f];
      for (int j = i + 1; j < 4; ++j) edges.insert({std::min(c[i], c[j]), std::max(c[i], c[j])});
    }
  }
  // 1e-10 relative: the cells partition the domain exactly; only summation round-off remains.
  BOOST_CHECK_CLOSE_FRACTION(vol, box - vwing, 1e-10);
  long boundary = 0;
  for (const auto& [f, n] : faces) {
    BOOST_REQUIRE(n == 1 || n == 2);
    boundary += (n == 1);
  }
  BOOST_CHECK_EQUAL(boundary, static_cast<long>(bf.size() / 3));
  BOOST_CHECK(std::all_of(used.begin(), used.end(), [](int u) { return u; }));
  const long chi =
      static_cast<long>(nn) - static_cast<long>(edges.size()) + static_cast<long>(faces.size()) - static_cast<long>(nt);
  BOOST_CHECK_EQUAL(chi, 1);
  // Quality: the mesh quality goals of docs/verification.md, Netgen's class: 1st percentile of the per-cell minimum
  // dihedral at least 25 deg, mean radius ratio at least 0.80, and no cell under 10 deg (none
  // is forced: the wing triangles of these files have no angle under 25 deg). For comparison,
  // Netgen reaches ~30 deg and ~0.83, tetgen -q1.2 ~13 deg and ~0.74 on the same surfaces
  // (docs/mesh.md).
  const auto q = mesh.root().open_group("quality");
  BOOST_TEST_MESSAGE(model << " " << mesh_res << " measured: 1st percentile dihedral "
                           << q.attr_double("p1_min_dihedral") * 180 / M_PI << " deg, mean radius ratio "
                           << q.attr_double("mean_radius_ratio") << ", worst dihedral "
                           << q.attr_double("min_dihedral") * 180 / M_PI << " deg, share under 10 deg "
                           << q.attr_double("share_under_10deg"));
  BOOST_CHECK_GT(q.attr_double("p1_min_dihedral"), 25.0 * M_PI / 180.0);
  BOOST_CHECK_GT(q.attr_double("mean_radius_ratio"), 0.80);
  BOOST_CHECK_EQUAL(q.attr_double("share_under_10deg"), 0.0);
  BOOST_CHECK_GT(q.attr_double("min_dihedral"), 10.0 * M_PI / 180.0);
}

}  // namespace tunnel_check
