#include "libdel/mesh/advfront/octree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    const double lo = n.box.lo[a] - n.max_r, hi = n.box.hi[a] + n.max_r;
    r.lo[a] = static_cast<float>(lo);
    if (r.lo[a] > lo) r.lo[a] = std::nextafter(r.lo[a], -std::numeric_limits<float>::infinity());
    r.hi[a] = static_cast<float>(hi);
    if (r.hi[a] < hi) r.hi[a] = std::nextafter(r.hi[a], std::numeric_limits<float>::infinity());
  }
  r.first_child = n.first_child;
}

void BallOctree::insert(int id, const Eigen::Vector3d& centre, double radius) {
  if (id >= static_cast<int>(slot_.size())) {
    const std::size_t n = std::max<std::size_t>(id + 1, slot_.size() * 3 / 2);
    slot_.resize(n, -1);
  }
  if (slot_[id] >= 0) remove(id);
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
  nodes_[k].items.push_back({{centre.x(), centre.y(), centre.z()}, radius, id});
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
  std::vector<Item> items = std::move(nodes_[k].items);
  nodes_[k].items = {};
  for (const Item& it : items) {
    const int oct = (it.c[0] > mid.x() ? 1 : 0) | (it.c[1] > mid.y() ? 2 : 0) | (it.c[2] > mid.z() ? 4 : 0);
    Node& child = nodes_[first + oct];
    child.items.push_back(it);
    child.max_r = std::max(child.max_r, it.r);
    slot_[it.id] = first + oct;
  }
  sync(k);
  for (int oct = 0; oct < 8; ++oct) sync(first + oct);
}

void BallOctree::remove(int id) {
  if (!contains(id)) return;
  auto& items = nodes_[slot_[id]].items;
  auto it = std::find_if(items.begin(), items.end(), [id](const Item& i) { return i.id == id; });
  const double radius = it->r;
  // Keep the order of the others (determinism does not need it, but it keeps queries stable).
  items.erase(it);
  const int leaf = slot_[id];
  slot_[id] = -1;
  --count_;
  if (radius >= nodes_[leaf].max_r) {
    // The leaf's bound was this ball: tighten it to the balls left (its ancestors keep theirs
    // until they collapse; tightening them too was measured no faster).
    double r = 0;
    for (const Item& other : items) r = std::max(r, other.r);
    nodes_[leaf].max_r = r;
    sync(leaf);
  }
  if (nodes_[leaf].parent >= 0) collapse(nodes_[leaf].parent);
}

void BallOctree::collapse(int k) {
  // Merge the children back into `k` when they are leaves holding together at most half a
  // bucket (half, so that an insert or two does not split it again at once). Waiting for them
  // to be empty left the wake of the front full of leaves with one or two balls, and the
  // queries walked them all.
  while (k >= 0) {
    Node& n = nodes_[k];
    std::size_t total = 0;
    for (int c = 0; c < 8; ++c) {
      const Node& child = nodes_[n.first_child + c];
      if (child.first_child >= 0) return;
      total += child.items.size();
    }
    if (2 * total > static_cast<std::size_t>(bucket_)) return;
    const int first = n.first_child;
    n.items.clear();
    n.max_r = 0;
    for (int c = 0; c < 8; ++c) {
      Node& child = nodes_[first + c];
      for (const Item& it : child.items) {
        n.items.push_back(it);
        n.max_r = std::max(n.max_r, it.r);
        slot_[it.id] = k;
      }
      child.items = {};
    }
    free_blocks_.push_back(first);
    n.first_child = -1;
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
    for (const Item& it : nodes_[k].items) {
      // squared distance from the centre to the box
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double v = it.c[a] < lo[a] ? lo[a] - it.c[a] : (it.c[a] > hi[a] ? it.c[a] - hi[a] : 0.0);
        d2 += v * v;
      }
      if (d2 <= it.r * it.r) out.push_back(it.id);
    }
  }
}

}  // namespace del::advfront
