#include "libdel/mesh/advfront/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace del::advfront {

double mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double v = signed_tet_volume(a, b, c, d);
  const double l2 = (b - a).squaredNorm() + (c - a).squaredNorm() + (d - a).squaredNorm() + (c - b).squaredNorm() +
                    (d - b).squaredNorm() + (d - c).squaredNorm();
  if (l2 <= 0) return 0;
  const double s = std::cbrt(3.0 * std::abs(v));
  return std::copysign(12.0 * s * s / l2, v);
}

std::array<double, 6> dihedral_angles(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // Outward face normals n_i (face opposite vertex i); the dihedral angle at the edge shared by
  // faces i and j is pi - angle(n_i, n_j).
  const Vec3 p[4] = {a, b, c, d};
  Vec3 n[4];
  static const int f[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (int i = 0; i < 4; ++i) n[i] = (p[f[i][1]] - p[f[i][0]]).cross(p[f[i][2]] - p[f[i][0]]);
  // Edge (u,v) is shared by the faces opposite the other two vertices.
  static const int e[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  std::array<double, 6> ang{};
  for (int k = 0; k < 6; ++k) {
    int o[2], m = 0;
    for (int i = 0; i < 4; ++i)
      if (i != e[k][0] && i != e[k][1]) o[m++] = i;
    const double nn = n[o[0]].norm() * n[o[1]].norm();
    const double cs = nn > 0 ? std::clamp(n[o[0]].dot(n[o[1]]) / nn, -1.0, 1.0) : 1.0;
    ang[k] = M_PI - std::acos(cs);
  }
  return ang;
}

double radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double det = u.dot(v.cross(w));
  if (det == 0) return 0;
  // Circumcentre offset from a (solve 2 [u v w]^T x = [|u|^2 |v|^2 |w|^2]).
  const Vec3 x =
      (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u) + w.squaredNorm() * u.cross(v)) / (2 * det);
  const double R = x.norm();
  const double area = 0.5 * (u.cross(v).norm() + u.cross(w).norm() + v.cross(w).norm() + (c - b).cross(d - b).norm());
  const double r = std::abs(det) / 2.0 / area;  // 3V / A with V = |det|/6
  return 3.0 * r / R;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double den = 1.0 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

}  // namespace del::advfront
