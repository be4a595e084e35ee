#include "libdel/mesh/advfront/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace del::advfront {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;

P cg(const Vec3& v) { return P(v.x(), v.y(), v.z()); }

}  // namespace

int orient3d(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  return static_cast<int>(CGAL::orientation(cg(p), cg(q), cg(r), cg(s)));
}

bool collinear(const Vec3& p, const Vec3& q, const Vec3& r) { return CGAL::collinear(cg(p), cg(q), cg(r)); }

bool segment_triangle_conflict(int p, int q, int u, int v, int w, const std::vector<Vec3>& x) {
  const bool pu = (p == u || p == v || p == w);
  const bool qu = (q == u || q == v || q == w);
  if (pu && qu) return false;  // the segment is an edge of the triangle
  if (!pu && !qu) {
    return CGAL::do_intersect(K::Segment_3(cg(x[p]), cg(x[q])), K::Triangle_3(cg(x[u]), cg(x[v]), cg(x[w])));
  }
  // One shared vertex s; the segment leaves it towards o. Out of the triangle's plane it meets
  // the plane only at s. In the plane it enters the triangle iff o lies in the closed angle of
  // the triangle at s (both tests below: o not strictly outside either side line through s).
  const int s = pu ? p : q, o = pu ? q : p;
  const int t1 = (s == u) ? v : u, t2 = (s == w) ? v : w;
  const P S = cg(x[s]), O = cg(x[o]), T1 = cg(x[t1]), T2 = cg(x[t2]);
  if (CGAL::orientation(S, T1, T2, O) != CGAL::COPLANAR) return false;
  return CGAL::coplanar_orientation(S, T1, T2, O) != CGAL::NEGATIVE &&
         CGAL::coplanar_orientation(S, T2, T1, O) != CGAL::NEGATIVE;
}

bool triangles_conflict(const int* a, const int* b, const std::vector<Vec3>& x) {
  // Two triangles meet improperly iff an edge of one meets the other improperly (the coplanar
  // cases are covered by the angle test of segment_triangle_conflict).
  for (int e = 0; e < 3; ++e) {
    if (segment_triangle_conflict(a[e], a[(e + 1) % 3], b[0], b[1], b[2], x)) return true;
    if (segment_triangle_conflict(b[e], b[(e + 1) % 3], a[0], a[1], a[2], x)) return true;
  }
  return false;
}

bool in_closed_tet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& s) {
  // Inside or on: s is not strictly outside any face (faces taken with the tet's orientation).
  return orient3d(a, b, c, s) >= 0 && orient3d(a, b, s, d) >= 0 && orient3d(a, s, c, d) >= 0 &&
         orient3d(s, b, c, d) >= 0;
}

}  // namespace del::advfront
