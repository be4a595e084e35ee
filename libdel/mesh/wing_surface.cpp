#include "libdel/mesh/wing_surface.hpp"

#include <algorithm>
#include <cmath>

#include "libdel/core/error.hpp"
#include "libdel/mesh/planar_mesher.hpp"
#include "libdel/mesh/quality.hpp"

namespace del::mesh {
namespace {

// Edges of Planform::corners_ccw(): 0 root, 1 trailing edge, 2 tip, 3 leading edge.
constexpr std::uint8_t root_edge = 1u << 0;
constexpr std::uint8_t shared_edges = (1u << 1) | (1u << 2) | (1u << 3);

double line_distance(const geometry::Point2& a, const geometry::Point2& b, double x, double y) {
  return std::abs((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x)) / std::hypot(b.x - a.x, b.y - a.y);
}

}  // namespace

double surface_size(const geometry::Planform& planform, const SurfaceSizing& s, double x, double y) {
  const auto c = planform.corners_ccw();
  const double d_te = line_distance(c[1], c[2], x, y), d_tip = line_distance(c[2], c[3], x, y),
               d_le = line_distance(c[3], c[0], x, y);
  // The trailing edge of the 64A forms is straight (no curvature to resolve): it gets twice the
  // leading-edge size; the round nose and the tip closure get the edge size itself.
  return std::min(
      {s.max_size, s.edge_size + s.growth * d_le, s.edge_size + s.growth * d_tip, 2 * s.edge_size + s.growth * d_te});
}

WingSurface mesh_wing_surface(const geometry::WingShape& shape, const SurfaceSizing& sizing) {
  const geometry::Planform& pf = shape.planform();
  DEL_REQUIRE(sizing.edge_size > 0 && sizing.edge_size <= sizing.max_size && sizing.growth > 0,
              "surface sizes: need 0 < edge size (" << sizing.edge_size << ") <= max size (" << sizing.max_size
                                                    << ") and growth > 0");
  std::vector<std::array<double, 2>> corners;
  for (const auto& c : pf.corners_ccw()) corners.push_back({c.x, c.y});
  PlanarMeshOptions opt;
  opt.shared_edges = shared_edges;
  const PlanarMesh pm = mesh_convex_polygon(
      corners, [&](double x, double y) { return surface_size(pf, sizing, x, y); }, opt);

  WingSurface s;
  const Eigen::Index np = pm.nodes.rows(), nt = pm.tris.rows();
  s.planform_nodes = pm.nodes;
  s.planform_tris = pm.tris;
  s.lower_of.resize(static_cast<std::size_t>(np));
  Index n = static_cast<Index>(np);
  for (Eigen::Index i = 0; i < np; ++i) {
    const bool shared = pm.edge_mask[static_cast<std::size_t>(i)] & shared_edges;
    s.lower_of[static_cast<std::size_t>(i)] = shared ? static_cast<Index>(i) : n++;
  }
  s.nodes.resize(n, 3);
  s.node_side.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < np; ++i) {
    const double x = pm.nodes(i, 0);
    const double y = (pm.edge_mask[static_cast<std::size_t>(i)] & root_edge) ? 0.0 : pm.nodes(i, 1);
    const bool shared = pm.edge_mask[static_cast<std::size_t>(i)] & shared_edges;
    // On the shared outline the thickness is zero by construction; set it exactly.
    const double t = shared ? 0.0 : shape.half_thickness(x, y);
    DEL_CHECK(shared || t > 0, "surface node at planform point (" << x << ", " << y << ") has no thickness");
    s.nodes.row(i) << x, y, t;
    s.node_side[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(shared ? Side::both : Side::upper);
    const Index lo = s.lower_of[static_cast<std::size_t>(i)];
    if (!shared) {
      s.nodes.row(lo) << x, y, -t;
      s.node_side[static_cast<std::size_t>(lo)] = static_cast<std::uint8_t>(Side::lower);
    }
  }
  s.tris.resize(2 * nt, 3);
  s.tri_side.resize(static_cast<std::size_t>(2 * nt));
  for (Eigen::Index k = 0; k < nt; ++k) {
    const Index a = pm.tris(k, 0), b = pm.tris(k, 1), c = pm.tris(k, 2);
    // Upper skin: counter-clockwise from +z, normal up (out of the wing). Lower skin: reversed.
    s.tris.row(k) << a, b, c;
    s.tris.row(nt + k) << s.lower_of[static_cast<std::size_t>(a)], s.lower_of[static_cast<std::size_t>(c)],
        s.lower_of[static_cast<std::size_t>(b)];
    s.tri_side[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(Side::upper);
    s.tri_side[static_cast<std::size_t>(nt + k)] = static_cast<std::uint8_t>(Side::lower);
  }

  // The only boundary left is the root section: one loop, started at the root LE node.
  auto loops = boundary_loops(s.tris);
  DEL_CHECK(loops.size() == 1, "wing surface has " << loops.size() << " boundary loops, expected the root loop only");
  auto& loop = loops.front();
  constexpr std::uint8_t root_le_corner = root_edge | (1u << 3);  // corner 0: root and LE edges
  Index root_le = -1;
  for (Eigen::Index i = 0; i < np; ++i)
    if ((pm.edge_mask[static_cast<std::size_t>(i)] & root_le_corner) == root_le_corner) root_le = static_cast<Index>(i);
  const auto le = std::find(loop.begin(), loop.end(), root_le);
  DEL_CHECK(le != loop.end(), "root loop does not pass through the root leading edge");
  std::rotate(loop.begin(), le, loop.end());
  for (const Index v : loop) DEL_CHECK(s.nodes(v, 1) == 0.0, "root loop node " << v << " is not on y = 0");
  s.root_loop = std::move(loop);
  return s;
}

}  // namespace del::mesh
