#include "libdel/mesh/advfront/node_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "libdel/mesh/advfront/predicates.hpp"
#include "libdel/mesh/advfront/size_field.hpp"

namespace del::advfront {
namespace {

// The ray direction: irrational-looking tilts off +z, with a positive y part.
const Vec3 kRay = Vec3(0.0137219, 0.0071843, 1.0).normalized();

}  // namespace

RayParity::RayParity(std::vector<Vec3> nodes, std::vector<std::array<int, 3>> tris)
    : x_(std::move(nodes)), tris_(std::move(tris)) {
  box_ = {x_.front(), x_.front()};
  for (const Vec3& p : x_) {
    box_.lo = box_.lo.cwiseMin(p);
    box_.hi = box_.hi.cwiseMax(p);
  }
  tree_ = std::make_unique<BallOctree>(box_);
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    const auto& v = tris_[t];
    const Vec3 c = (x_[v[0]] + x_[v[1]] + x_[v[2]]) / 3.0;
    double r = 0;
    for (int k : v) r = std::max(r, (x_[k] - c).norm());
    tree_->insert(t, c, r * (1 + 1e-9) + 1e-300);
  }
}

bool RayParity::inside(const Vec3& p) const {
  for (int k = 0; k < 3; ++k)
    if (p[k] < box_.lo[k] || p[k] > box_.hi[k]) return false;
  // The ray as a segment just long enough to leave the box (no triangle lies beyond it; a
  // longer one widens the column that is searched by its tilt), and the triangles near it.
  double t_exit = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (kRay[k] != 0) t_exit = std::min(t_exit, ((kRay[k] > 0 ? box_.hi[k] : box_.lo[k]) - p[k]) / kRay[k]);
  const Vec3 q = p + (1.01 * t_exit + 1e-9 * (box_.hi - box_.lo).norm()) * kRay;
  near_.clear();
  tree_->query(p.cwiseMin(q), p.cwiseMax(q), near_);
  int crossings = 0;
  for (int t : near_) {
    const Vec3& a = x_[tris_[t][0]];
    const Vec3& b = x_[tris_[t][1]];
    const Vec3& c = x_[tris_[t][2]];
    // Proper crossing: p and q on opposite sides of the plane, and the line through them
    // passing inside the triangle (the three edge orientations agree).
    const int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
    if (sp == 0 || sq == 0 || sp == sq) continue;
    const int e0 = orient3d(p, q, a, b), e1 = orient3d(p, q, b, c), e2 = orient3d(p, q, c, a);
    if (e0 != 0 && e0 == e1 && e1 == e2) ++crossings;
  }
  return crossings % 2 == 1;
}

double volume_per_node(double growth) { return 0.728 * std::exp(-0.806 * growth); }

double inverse_size_integral(const SizeField& size, const Box3& box, int flat_axis,
                             const std::function<bool(const Vec3&)>& in_domain) {
  // Start from cells about an eighth of the box's longest side, split while a cell is more
  // than twice the size at its centre (depth-first, with an explicit stack).
  const Vec3 ext = box.hi - box.lo;
  const double s0 = ext.maxCoeff() / 8;
  int n[3];
  for (int k = 0; k < 3; ++k) n[k] = k == flat_axis ? 1 : std::max(1, static_cast<int>(std::ceil(ext[k] / s0 - 1e-9)));
  const Vec3 step(ext.x() / n[0], ext.y() / n[1], ext.z() / n[2]);
  std::vector<Box3> stack;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        const Vec3 lo = box.lo + Vec3(i * step.x(), j * step.y(), k * step.z());
        stack.push_back({lo, lo + step});
      }
  const int children = flat_axis < 0 ? 8 : 4;
  double sum = 0;
  while (!stack.empty()) {
    const Box3 c = stack.back();
    stack.pop_back();
    const Vec3 mid = 0.5 * (c.lo + c.hi);
    const double h = size(mid);
    const Vec3 e = c.hi - c.lo;
    if (e.maxCoeff() > 2 * h && e.maxCoeff() > 1e-6 * ext.maxCoeff()) {
      // Halve along every axis but the flat one.
      for (int child = 0; child < children; ++child) {
        Vec3 lo = c.lo;
        for (int k = 0, bit = 0; k < 3; ++k) {
          if (k == flat_axis) continue;
          if (child & (1 << bit++)) lo[k] = mid[k];
        }
        Vec3 hi = lo + 0.5 * e;
        if (flat_axis >= 0) hi[flat_axis] = c.hi[flat_axis];
        stack.push_back({lo, hi});
      }
      continue;
    }
    if (!in_domain(mid)) continue;
    if (flat_axis < 0) {
      sum += e.prod() / (h * h * h);
    } else {
      Vec3 a = e;
      a[flat_axis] = 1;
      sum += a.prod() / (h * h);
    }
  }
  return sum;
}

long estimate_nodes(const SizeField& size, const Box3& box, long surface_nodes,
                    const std::function<bool(const Vec3&)>& in_domain) {
  return surface_nodes +
         static_cast<long>(inverse_size_integral(size, box, -1, in_domain) / volume_per_node(size.growth()));
}

}  // namespace del::advfront
