#include "libdel/mesh/advfront/star_fill.hpp"

#include <cmath>
#include <limits>

namespace del::advfront {

Vec3 view_point(const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& faces) {
  // Half-spaces n_i . p >= b_i (unit normals into the pocket), and the pocket's length scale.
  const std::size_t m = faces.size();
  std::vector<Vec3> n(m);
  std::vector<double> b(m);
  Vec3 centre = Vec3::Zero();
  double area = 0, edge = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3 &A = x[faces[i][0]], &B = x[faces[i][1]], &C = x[faces[i][2]];
    const Vec3 nn = (B - A).cross(C - A);
    const double a = nn.norm();
    n[i] = a > 0 ? Vec3(nn / a) : Vec3::Zero();
    b[i] = n[i].dot(A);
    centre += 0.5 * a * (A + B + C) / 3.0;
    area += 0.5 * a;
    edge += ((B - A).norm() + (C - B).norm() + (A - C).norm()) / 3.0;
  }
  centre /= area;
  edge /= static_cast<double>(m);
  // Relaxation for linear inequalities (Agmon 1954; Motzkin & Schoenberg, "The relaxation
  // method for linear inequalities", Canad. J. Math. 6, 1954): move p past the plane of the most
  // violated constraint (over-relaxed, lambda = 1.5). It ends in finitely many steps when the
  // system with margin mu is strictly feasible. Margins from large to small (after the check
  // below that the thinnest is reached at all): the first that succeeds gives a point well
  // inside the kernel (good cells), the smallest accepts a thin one.
  Vec3 best = centre;
  double best_margin = -std::numeric_limits<double>::infinity();
  // One run of the relaxation at margin mu: the point when it reaches the margin, else none
  // (best / best_margin keep the point of largest margin seen).
  auto relax = [&](double mu, Vec3& out) {
    Vec3 q = centre;
    const std::size_t max_steps = 50 * m + 200;
    for (std::size_t step = 0; step < max_steps; ++step) {
      std::size_t worst = 0;
      double s_min = n[0].dot(q) - b[0];
      for (std::size_t i = 1; i < m; ++i) {
        const double s = n[i].dot(q) - b[i];
        if (s < s_min) {
          s_min = s;
          worst = i;
        }
      }
      if (s_min > best_margin) {
        best_margin = s_min;
        best = q;
      }
      if (s_min >= mu) {
        out = q;
        return true;
      }
      q += 1.5 * (mu - s_min) * n[worst];
    }
    return false;
  };
  // The thinnest margin first: when even it is not reached (no kernel: 45 % of the calls on
  // FX-35 production, the pockets that must grow), the wider ones are not tried, which made
  // the failed calls six times dearer and this function 8 % of the mesher's time.
  constexpr double kFracs[] = {0.3, 0.15, 0.06, 0.02, 0.005, 0.001};
  Vec3 thin;
  if (!relax(kFracs[5] * edge, thin)) return best;
  for (int k = 0; k < 5; ++k) {
    Vec3 q;
    if (relax(kFracs[k] * edge, q)) return q;
  }
  return thin;
}

}  // namespace del::advfront
