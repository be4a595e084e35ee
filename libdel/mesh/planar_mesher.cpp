#include "libdel/mesh/planar_mesher.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "libdel/core/error.hpp"

namespace del::mesh {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Point = CDT::Point;

// CGAL's guaranteed-termination bound on the squared sine of the smallest angle (20.7 deg).
constexpr double min_sine_squared = 0.125;

// A MeshingCriteria_2 model (CGAL Mesh_2 manual) whose size bound varies in space: a face is
// "imperatively bad" when its longest edge exceeds h at its centroid, "bad" when its smallest
// angle is below the bound. Quality ordering as in CGAL's Delaunay_mesh_size_criteria_2: the
// most oversized faces first, then the smallest angles.
class GradedCriteria {
 public:
  using Face_handle = CDT::Face_handle;
  struct Quality {
    double sine = 0;  // squared sine of the smallest angle
    double size = 0;  // (longest edge / h)^2
    bool operator<(const Quality& q) const {
      if (size > 1) return q.size > 1 ? size > q.size : true;
      if (q.size > 1) return false;
      return sine < q.sine;
    }
  };
  class Is_bad {
   public:
    explicit Is_bad(const SizeField* h) : h_(h) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
      if (q.size > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine < min_sine_squared ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const Face_handle& fh, Quality& q) const {
      const Point& a = fh->vertex(0)->point();
      const Point& b = fh->vertex(1)->point();
      const Point& c = fh->vertex(2)->point();
      const double la = CGAL::squared_distance(b, c), lb = CGAL::squared_distance(c, a),
                   lc = CGAL::squared_distance(a, b);
      const double lmax = std::max({la, lb, lc});
      const double lmid = la + lb + lc - lmax - std::min({la, lb, lc});
      const double h = (*h_)((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3);
      q.size = lmax / (h * h);
      if (q.size > 1) {
        q.sine = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      // sin(smallest angle) = 2 area / (product of the two longest edges).
      const double area2 = 2 * CGAL::area(a, b, c);
      q.sine = area2 * area2 / (lmax * lmid);
      return operator()(q);
    }

   private:
    const SizeField* h_;
  };
  explicit GradedCriteria(const SizeField& h) : h_(&h) {}
  [[nodiscard]] Is_bad is_bad_object() const { return Is_bad(h_); }

 private:
  const SizeField* h_;
};

// Points splitting segment a-b so that each piece holds the same integral of 1/h (one unit when
// h is constant along it), a included, b excluded.
std::vector<Point> split_edge(const std::array<double, 2>& a, const std::array<double, 2>& b, const SizeField& h) {
  constexpr int samples = 400;
  std::vector<double> cum(samples + 1, 0.0);
  const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
  auto at = [&](double t) { return std::array<double, 2>{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])}; };
  for (int i = 1; i <= samples; ++i) {
    const auto p0 = at((i - 1.0) / samples), p1 = at(double(i) / samples);
    cum[i] = cum[i - 1] + 0.5 * (1 / h(p0[0], p0[1]) + 1 / h(p1[0], p1[1])) * len / samples;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(cum[samples] - 1e-9)));
  std::vector<Point> out{Point(a[0], a[1])};
  int j = 0;
  for (int k = 1; k < n; ++k) {
    const double target = cum[samples] * k / n;
    while (cum[j + 1] < target) ++j;
    const double t = (j + (target - cum[j]) / (cum[j + 1] - cum[j])) / samples;
    const auto p = at(t);
    out.emplace_back(p[0], p[1]);
  }
  return out;
}

// Position of cell (x, y) of an n x n grid (n = 2^order) along the Hilbert curve: the textbook
// bit-by-bit construction with a rotate/flip of the quadrant (H. S. Warren, "Hacker's Delight",
// 2nd ed., section 16-2). Nodes numbered along it are near each other in memory and in space.
std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y, int order) {
  const std::uint32_t n = 1u << order;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
    d += static_cast<std::uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace

PlanarMesh mesh_convex_polygon(const std::vector<std::array<double, 2>>& corners, const SizeField& size,
                               const PlanarMeshOptions& options) {
  const std::size_t nc = corners.size();
  DEL_REQUIRE(nc >= 3 && nc <= 8, "mesh_convex_polygon: need 3 to 8 corners, got " << nc);
  double diameter = 0;
  for (std::size_t k = 0; k < nc; ++k) {
    const auto& a = corners[k];
    const auto& b = corners[(k + 1) % nc];
    const auto& c = corners[(k + 2) % nc];
    DEL_REQUIRE(
        (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) > 0,
        "mesh_convex_polygon: corners are not a convex counter-clockwise polygon (corner " << (k + 1) % nc << ")");
    diameter = std::max(diameter, std::hypot(b[0] - a[0], b[1] - a[1]));
  }

  CDT cdt;
  std::vector<Point> ring;
  for (std::size_t k = 0; k < nc; ++k) {
    const auto pts = split_edge(corners[k], corners[(k + 1) % nc], size);
    ring.insert(ring.end(), pts.begin(), pts.end());
  }
  for (std::size_t i = 0; i < ring.size(); ++i) cdt.insert_constraint(ring[i], ring[(i + 1) % ring.size()]);

  // Which polygon edges a point lies on (distance to the edge's line below round-off scale).
  auto mask_of = [&](const Point& p) {
    std::uint8_t m = 0;
    for (std::size_t k = 0; k < nc; ++k) {
      const auto& a = corners[k];
      const auto& b = corners[(k + 1) % nc];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      const double d = ((b[0] - a[0]) * (p.y() - a[1]) - (b[1] - a[1]) * (p.x() - a[0])) / len;
      if (std::abs(d) < 1e-10 * diameter) m |= static_cast<std::uint8_t>(1u << k);
    }
    return m;
  };

  const GradedCriteria criteria(size);
  for (int pass = 0;; ++pass) {
    CGAL::refine_Delaunay_mesh_2(cdt, criteria);
    if (!options.shared_edges) break;
    // Split inner edges that join two nodes of the shared outline (see PlanarMeshOptions).
    std::vector<Point> steiner;
    for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
      if (cdt.is_constrained(*e)) continue;
      const auto f = e->first;
      if (!f->is_in_domain() && !f->neighbor(e->second)->is_in_domain()) continue;
      const Point& p = f->vertex(CDT::cw(e->second))->point();
      const Point& q = f->vertex(CDT::ccw(e->second))->point();
      if ((mask_of(p) & options.shared_edges) && (mask_of(q) & options.shared_edges))
        steiner.push_back(CGAL::midpoint(p, q));
    }
    if (steiner.empty()) break;
    DEL_CHECK(pass < 20, "mesh_convex_polygon: could not remove inner edges between outline nodes");
    for (const auto& s : steiner) cdt.insert(s);
  }

  // Collect vertices and faces, then number the nodes along a Hilbert curve over the bounding
  // box and the triangles by their first node, so neighbours are close in the arrays.
  std::map<CDT::Vertex_handle, Index> index;
  std::vector<CDT::Vertex_handle> verts;
  std::vector<std::array<Index, 3>> tris;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<Index, 3> t{};
    for (int i = 0; i < 3; ++i) {
      const auto [it, fresh] = index.try_emplace(f->vertex(i), static_cast<Index>(verts.size()));
      if (fresh) verts.push_back(f->vertex(i));
      t[static_cast<std::size_t>(i)] = it->second;
    }
    tris.push_back(t);
  }
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& c : corners) {
    xmin = std::min(xmin, c[0]), xmax = std::max(xmax, c[0]);
    ymin = std::min(ymin, c[1]), ymax = std::max(ymax, c[1]);
  }
  constexpr int order = 16;
  const double cells = (1u << order) - 1;
  const double span = std::max(xmax - xmin, ymax - ymin);
  std::vector<std::pair<std::uint64_t, Index>> keyed;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const auto& p = verts[i]->point();
    const auto cx = static_cast<std::uint32_t>(std::clamp((p.x() - xmin) / span, 0.0, 1.0) * cells);
    const auto cy = static_cast<std::uint32_t>(std::clamp((p.y() - ymin) / span, 0.0, 1.0) * cells);
    keyed.emplace_back(hilbert_key(cx, cy, order), static_cast<Index>(i));
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Index> new_of(verts.size());
  for (std::size_t k = 0; k < keyed.size(); ++k)
    new_of[static_cast<std::size_t>(keyed[k].second)] = static_cast<Index>(k);

  PlanarMesh out;
  out.nodes.resize(static_cast<Eigen::Index>(verts.size()), 2);
  out.edge_mask.assign(verts.size(), 0);
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const Index j = new_of[i];
    out.nodes(j, 0) = verts[i]->point().x();
    out.nodes(j, 1) = verts[i]->point().y();
    out.edge_mask[static_cast<std::size_t>(j)] = mask_of(verts[i]->point());
  }
  for (auto& t : tris) {
    for (auto& v : t) v = new_of[static_cast<std::size_t>(v)];
    // Rotate (keeping the counter-clockwise cycle) so the smallest index comes first.
    while (t[0] > t[1] || t[0] > t[2]) std::rotate(t.begin(), t.begin() + 1, t.end());
  }
  std::sort(tris.begin(), tris.end());
  out.tris.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int i = 0; i < 3; ++i) out.tris(static_cast<Eigen::Index>(t), i) = tris[t][static_cast<std::size_t>(i)];
  return out;
}

}  // namespace del::mesh
