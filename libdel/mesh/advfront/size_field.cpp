#include "libdel/mesh/advfront/size_field.hpp"

#include <algorithm>
#include <numeric>

#include "libdel/core/error.hpp"

namespace del::advfront {

SizeField::SizeField(std::vector<Eigen::Vector3d> points, std::vector<double> sizes, double growth, double h_max)
    : growth_(growth), h_max_(h_max) {
  // The callers build the points and sizes and check the user's growth and largest size
  // (run_advfront.cpp): a violation here is a bug, not bad input.
  DEL_CHECK(!points.empty() && points.size() == sizes.size(), "internal error: size field needs one size per point");
  DEL_CHECK(growth > 0, "internal error: size growth rate must be positive, got " << growth);
  DEL_CHECK(h_max > 0, "internal error: maximum size must be positive, got " << h_max);
  // Sort (point, size) together through the kd-tree build.
  pts_ = std::move(points);
  h_ = std::move(sizes);
  h_min_ = *std::min_element(h_.begin(), h_.end());
  tree_.reserve(2 * pts_.size() / 4 + 2);
  build(0, static_cast<int>(pts_.size()), 0);
}

int SizeField::build(int begin, int end, int depth) {
  Node n;
  n.begin = begin;
  n.end = end;
  n.lo = n.hi = pts_[begin];
  n.min_h = h_[begin];
  for (int i = begin; i < end; ++i) {
    n.lo = n.lo.cwiseMin(pts_[i]);
    n.hi = n.hi.cwiseMax(pts_[i]);
    n.min_h = std::min(n.min_h, h_[i]);
  }
  const int id = static_cast<int>(tree_.size());
  tree_.push_back(n);
  if (end - begin > 8 && depth < 40) {
    int axis = 0;
    (n.hi - n.lo).maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    // Permute points and sizes together: sort an index range, then apply.
    std::vector<int> idx(end - begin);
    std::iota(idx.begin(), idx.end(), begin);
    std::nth_element(idx.begin(), idx.begin() + (mid - begin), idx.end(), [&](int a, int b) {
      return pts_[a][axis] < pts_[b][axis] || (pts_[a][axis] == pts_[b][axis] && a < b);
    });
    std::vector<Eigen::Vector3d> p(idx.size());
    std::vector<double> h(idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      p[k] = pts_[idx[k]];
      h[k] = h_[idx[k]];
    }
    std::copy(p.begin(), p.end(), pts_.begin() + begin);
    std::copy(h.begin(), h.end(), h_.begin() + begin);
    const int l = build(begin, mid, depth + 1);
    const int r = build(mid, end, depth + 1);
    tree_[id].left = l;
    tree_[id].right = r;
  }
  return id;
}

void SizeField::search(int k, const Eigen::Vector3d& x, double& best) const {
  const Node& n = tree_[k];
  const double d = (x - x.cwiseMax(n.lo).cwiseMin(n.hi)).norm();
  if (n.min_h + growth_ * d >= best) return;
  if (n.left < 0) {
    for (int i = n.begin; i < n.end; ++i) best = std::min(best, h_[i] + growth_ * (x - pts_[i]).norm());
    return;
  }
  // Visit the nearer child first so the bound tightens early.
  const Node& a = tree_[n.left];
  const Node& b = tree_[n.right];
  const double da = (x - x.cwiseMax(a.lo).cwiseMin(a.hi)).squaredNorm();
  const double db = (x - x.cwiseMax(b.lo).cwiseMin(b.hi)).squaredNorm();
  if (da <= db) {
    search(n.left, x, best);
    search(n.right, x, best);
  } else {
    search(n.right, x, best);
    search(n.left, x, best);
  }
}

double SizeField::operator()(const Eigen::Vector3d& x, double upper) const {
  double best = std::min(h_max_, upper);
  search(0, x, best);
  return best;
}

}  // namespace del::advfront
