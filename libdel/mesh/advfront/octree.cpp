#include "libdel/mesh/advfront/octree.hpp"

#include <algorithm>

namespace del::advfront {

BallOctree::BallOctree(const Box3& root, int bucket, int max_depth)
    : bucket_(bucket), max_depth_(max_depth) {
  Node n;
  // Pad the root a little so that centres on its faces fall inside.
  const Eigen::Vector3d pad = 1e-9 * (root.hi - root.lo).cwiseAbs() + Eigen::Vector3d::Constant(1e-12);
  n.box = {root.lo - pad, root.hi + pad};
  nodes_.push_back(std::move(n));
  sync(0);
}

void BallOctree::sync(int k) {
  if (reach_.size() < nodes_.size()) reach_.resize(nodes_.size());
  const Node& n = nodes_[k];
  Reach& r = reach_[k];
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = n.box.lo[a] - n.max_r;
    r.hi[a] = n.box.hi[a] + n.max_r;
  }
  r.first_child = n.first_child;
}

void BallOctree::insert(int id, const Eigen::Vector3d& centre, double radius) {
  if (id >= static_cast<int>(slot_.size())) {
    const std::size_t n = std::max<std::size_t>(id + 1, slot_.size() * 3 / 2);
    slot_.resize(n, -1);
    centre_.resize(n);
    radius_.resize(n, 0.0);
  }
  if (slot_[id] >= 0) remove(id);
  centre_[id] = centre;
  radius_[id] = radius;
  // Walk down updating the subtree radius bound.
  int k = 0;
  for (;;) {
    if (radius > nodes_[k].max_r) {
      nodes_[k].max_r = radius;
      sync(k);
    }
    if (nodes_[k].first_child < 0) break;
    const Eigen::Vector3d mid = 0.5 * (nodes_[k].box.lo + nodes_[k].box.hi);
    const int oct = (centre.x() > mid.x() ? 1 : 0) | (centre.y() > mid.y() ? 2 : 0) |
                    (centre.z() > mid.z() ? 4 : 0);
    k = nodes_[k].first_child + oct;
  }
  nodes_[k].items.push_back(id);
  slot_[id] = k;
  ++count_;
  if (static_cast<int>(nodes_[k].items.size()) > bucket_ && nodes_[k].depth < max_depth_) split(k);
}

void BallOctree::split(int k) {
  int first = static_cast<int>(nodes_.size());
  if (!free_blocks_.empty()) {
    first = free_blocks_.back();
    free_blocks_.pop_back();
  } else {
    nodes_.resize(nodes_.size() + 8);
  }
  const Box3 b = nodes_[k].box;
  const Eigen::Vector3d mid = 0.5 * (b.lo + b.hi);
  const int depth = nodes_[k].depth + 1;
  for (int oct = 0; oct < 8; ++oct) {
    Node c;
    c.depth = depth;
    c.parent = k;
    c.box.lo = Eigen::Vector3d((oct & 1) ? mid.x() : b.lo.x(), (oct & 2) ? mid.y() : b.lo.y(),
                               (oct & 4) ? mid.z() : b.lo.z());
    c.box.hi = Eigen::Vector3d((oct & 1) ? b.hi.x() : mid.x(), (oct & 2) ? b.hi.y() : mid.y(),
                               (oct & 4) ? b.hi.z() : mid.z());
    nodes_[first + oct] = std::move(c);
  }
  nodes_[k].first_child = first;
  std::vector<int> items = std::move(nodes_[k].items);
  nodes_[k].items.clear();
  for (int id : items) {
    const Eigen::Vector3d& c = centre_[id];
    const int oct = (c.x() > mid.x() ? 1 : 0) | (c.y() > mid.y() ? 2 : 0) | (c.z() > mid.z() ? 4 : 0);
    Node& child = nodes_[first + oct];
    child.items.push_back(id);
    child.max_r = std::max(child.max_r, radius_[id]);
    slot_[id] = first + oct;
  }
  sync(k);
  for (int oct = 0; oct < 8; ++oct) sync(first + oct);
}

void BallOctree::remove(int id) {
  if (!contains(id)) return;
  auto& items = nodes_[slot_[id]].items;
  auto it = std::find(items.begin(), items.end(), id);
  // Keep the order of the others (determinism does not need it, but it keeps queries stable).
  items.erase(it);
  const int leaf = slot_[id];
  slot_[id] = -1;
  --count_;
  if (radius_[id] >= nodes_[leaf].max_r) {
    // The leaf's bound was this ball: tighten it to the balls left (its ancestors keep theirs
    // until they collapse).
    double r = 0;
    for (int other : items) r = std::max(r, radius_[other]);
    nodes_[leaf].max_r = r;
    sync(leaf);
  }
  if (items.empty() && nodes_[leaf].parent >= 0) collapse(nodes_[leaf].parent);
}

void BallOctree::collapse(int k) {
  while (k >= 0) {
    Node& n = nodes_[k];
    for (int c = 0; c < 8; ++c) {
      const Node& child = nodes_[n.first_child + c];
      if (child.first_child >= 0 || !child.items.empty()) return;
    }
    free_blocks_.push_back(n.first_child);
    n.first_child = -1;
    n.max_r = 0;  // nothing is stored below any more
    sync(k);
    k = n.parent;
  }
}

void BallOctree::query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const {
  // Small explicit stack: no recursion, no allocation beyond `stack`.
  int stack[8 * 64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int k = stack[--top];
    const Reach& r = reach_[k];
    if (r.lo[0] > hi.x() || r.hi[0] < lo.x() || r.lo[1] > hi.y() || r.hi[1] < lo.y() || r.lo[2] > hi.z() ||
        r.hi[2] < lo.z())
      continue;
    if (r.first_child >= 0) {
      for (int c = 7; c >= 0; --c) stack[top++] = r.first_child + c;
      continue;
    }
    const Node& n = nodes_[k];
    for (int id : n.items) {
      const Eigen::Vector3d& c = centre_[id];
      // squared distance from the centre to the box
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double v = c[a] < lo[a] ? lo[a] - c[a] : (c[a] > hi[a] ? c[a] - hi[a] : 0.0);
        d2 += v * v;
      }
      if (d2 <= radius_[id] * radius_[id]) out.push_back(id);
    }
  }
}

}  // namespace del::advfront
