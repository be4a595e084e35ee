#include "channel_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "libdel/io/product.hpp"

namespace del::flowrun::test {

ChannelMesh make_channel(const ChannelSpec& s) {
  const int k_lo = -s.nz, k_hi = s.mirror ? s.nz : 0;
  const int nxp = s.nx + 1, nyp = s.ny + 1, nzp = k_hi - k_lo + 1;
  auto node = [&](int i, int j, int k) { return static_cast<Index>(i + nxp * (j + nyp * (k - k_lo))); };
  ChannelMesh m;
  m.x.resize(static_cast<Eigen::Index>(nxp) * nyp * nzp, 3);
  const double hz = s.height / s.nz;
  for (int k = k_lo; k <= k_hi; ++k)
    for (int j = 0; j < nyp; ++j)
      for (int i = 0; i < nxp; ++i) {
        const double x = s.length * i / s.nx, z = hz * k;
        // sin^2 bump on the floor (and mirrored on the ceiling), fading linearly to z = 0.
        double d = 0;
        if (x > s.bump_x0 && x < s.bump_x0 + s.bump_len) {
          const double sn = std::sin(std::numbers::pi * (x - s.bump_x0) / s.bump_len);
          d = s.bump_thickness * sn * sn;
        }
        const double zz = z <= 0 ? z + d * (-z / s.height) : z - d * (z / s.height);
        m.x.row(node(i, j, k)) << x, s.width * j / s.ny, zz;
      }

  std::vector<std::array<Index, 4>> tets;
  std::vector<std::array<Index, 3>> faces;
  auto reflect = [&](Index v) {  // node of (i, j, k) -> node of (i, j, -k)
    const int i = v % nxp, j = (v / nxp) % nyp, k = v / (nxp * nyp) + k_lo;
    return node(i, j, -k);
  };
  const std::array<std::array<int, 3>, 6> perms = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = k_lo; k < 0; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        auto corner = [&](std::array<int, 3> b) { return node(i + b[0], j + b[1], k + b[2]); };
        for (const auto& p : perms) {  // Kuhn path 000 -> e_p0 -> e_p0 + e_p1 -> 111
          std::array<int, 3> b{0, 0, 0};
          std::array<Index, 4> t{};
          t[0] = corner(b);
          for (int q = 0; q < 3; ++q) {
            b[static_cast<std::size_t>(p[static_cast<std::size_t>(q)])] = 1;
            t[static_cast<std::size_t>(q + 1)] = corner(b);
          }
          tets.push_back(t);
          if (s.mirror) tets.push_back({reflect(t[0]), reflect(t[1]), reflect(t[2]), reflect(t[3])});
        }
        // Boundary quads of this cube, split along the diagonal from the face's lowest to its
        // highest corner (the Kuhn tets' face diagonal).
        const std::array<int, 3> cell{i, j, k}, last{s.nx - 1, s.ny - 1, -1};
        for (int a = 0; a < 3; ++a)
          for (int side = 0; side < 2; ++side) {
            const bool on = side == 0 ? (a == 2 ? k == k_lo : cell[static_cast<std::size_t>(a)] == 0)
                                      : cell[static_cast<std::size_t>(a)] == last[static_cast<std::size_t>(a)];
            if (!on) continue;
            const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
            std::array<int, 3> lo{0, 0, 0};
            lo[static_cast<std::size_t>(a)] = side;
            auto hi = lo, c1 = lo, c2 = lo;
            hi[static_cast<std::size_t>(b1)] = hi[static_cast<std::size_t>(b2)] = 1;
            c1[static_cast<std::size_t>(b1)] = 1;
            c2[static_cast<std::size_t>(b2)] = 1;
            const bool top = a == 2 && side == 1;  // z = 0: ceiling (not mirrored) or interior (mirrored)
            if (top && s.mirror) continue;
            for (const auto& tri : {std::array<Index, 3>{corner(lo), corner(c1), corner(hi)},
                                    std::array<Index, 3>{corner(lo), corner(c2), corner(hi)}}) {
              int tag = a == 0 ? 2 + side : a == 1 ? 4 + side : 6 + side;
              if (a == 2 && side == 0 && s.bump_len > 0) {
                bool in = true;
                for (const Index v : tri) {
                  const double x = m.x(v, 0);
                  in = in && x >= s.bump_x0 - 1e-12 && x <= s.bump_x0 + s.bump_len + 1e-12;
                }
                if (in) tag = 1;
              }
              faces.push_back(tri);
              m.tag.push_back(tag);
              if (s.mirror) {
                faces.push_back({reflect(tri[0]), reflect(tri[1]), reflect(tri[2])});
                m.tag.push_back(a == 2 ? (tag == 1 ? 1 : 7) : tag);
              }
            }
          }
      }

  // Orientation of mesh.h5: tets positive, boundary faces outward (away from the centroid of
  // the tet on them is not needed here: the domain is convex in y and x, and for the floor and
  // ceiling the outward normal points away from z = 0).
  m.tet.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    auto t = tets[e];
    const Eigen::Vector3d x0 = m.x.row(t[0]), a = m.x.row(t[1]).transpose() - x0, b = m.x.row(t[2]).transpose() - x0,
                          c = m.x.row(t[3]).transpose() - x0;
    if (a.cross(b).dot(c) < 0) std::swap(t[2], t[3]);
    for (int q = 0; q < 4; ++q) m.tet(static_cast<Eigen::Index>(e), q) = t[static_cast<std::size_t>(q)];
  }
  const Eigen::Vector3d mid(0.5 * s.length, 0.5 * s.width, s.mirror ? 0.0 : -0.5 * s.height);
  m.face.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    auto t = faces[f];
    const Eigen::Vector3d x0 = m.x.row(t[0]),
                          n = (m.x.row(t[1]).transpose() - x0).cross(m.x.row(t[2]).transpose() - x0);
    const int tag = m.tag[f];
    Eigen::Vector3d out = x0 - mid;  // sides: the axis direction of the side
    if (tag == 2 || tag == 3) out = Eigen::Vector3d(tag == 2 ? -1 : 1, 0, 0);
    if (tag == 4 || tag == 5) out = Eigen::Vector3d(0, tag == 4 ? -1 : 1, 0);
    if (tag == 6 || tag == 7 || tag == 1) out = Eigen::Vector3d(0, 0, x0.z() < -1e-12 || (tag == 6) ? -1 : 1);
    if (n.dot(out) < 0) std::swap(t[1], t[2]);
    for (int q = 0; q < 3; ++q) m.face(static_cast<Eigen::Index>(f), q) = t[static_cast<std::size_t>(q)];
  }
  return m;
}

std::string write_mesh_file(const std::string& path, const ChannelMesh& m, const std::string& schema) {
  io::OutputFile out(path, schema, 1, io::Provenance{"test_flowrun", "make_channel", ""});
  const auto& r = out.root();
  const auto n = static_cast<std::uint64_t>(m.x.rows()), t = static_cast<std::uint64_t>(m.tet.rows()),
             f = static_cast<std::uint64_t>(m.face.rows());
  r.set_attr("n_nodes", static_cast<std::int64_t>(n));
  r.set_attr("n_tets", static_cast<std::int64_t>(t));
  r.write<double>("nodes", std::span<const double>(m.x.data(), n * 3), {n, 3});
  r.write<std::int32_t>("tets", std::span<const std::int32_t>(m.tet.data(), t * 4), {t, 4});
  const auto b = r.create_group("boundary");
  b.write<std::int32_t>("faces", std::span<const std::int32_t>(m.face.data(), f * 3), {f, 3});
  std::vector<std::int32_t> tags(m.tag.begin(), m.tag.end());
  b.write("tags", tags);
  const std::string uuid = out.uuid();
  out.commit();
  return uuid;
}

}  // namespace del::flowrun::test
