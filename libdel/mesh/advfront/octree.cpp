#include "libdel/mesh/advfront/octree.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace del::advfront {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Doubles to floats rounded down / up, so that a float box holds the double one.
float down(double v) {
  const float f = static_cast<float>(v);
  return f > v ? std::nextafter(f, -kInf) : f;
}
float up(double v) {
  const float f = static_cast<float>(v);
  return f < v ? std::nextafter(f, kInf) : f;
}

}  // namespace

BallOctree::BallOctree(const Box3& root, int bucket, int max_depth) : bucket_(bucket), max_depth_(max_depth) {
  Node n;
  // Pad the root so that centres on its faces, and their float roundings (items are routed by
  // their float centres), fall inside.
  Eigen::Vector3d pad;
  for (int a = 0; a < 3; ++a)
    pad[a] = 1e-6 * std::max({std::abs(root.lo[a]), std::abs(root.hi[a]), std::abs(root.hi[a] - root.lo[a])}) + 1e-12;
  n.box = {root.lo - pad, root.hi + pad};
  nodes_.push_back(std::move(n));
  sync(0);
}

void BallOctree::sync(int k) {
  const Node& n = nodes_[k];
  if (k == 0) {
    for (int a = 0; a < 3; ++a) {
      root_lo_[a] = down(n.box.lo[a] - n.max_r);
      root_hi_[a] = up(n.box.hi[a] + n.max_r);
    }
    return;
  }
  const auto b = static_cast<std::size_t>(block_of(k));
  if (reach_.size() <= b) reach_.resize(b + 1);
  const int lane = (k - 1) & 7;
  Reach& r = reach_[b];
  for (int a = 0; a < 3; ++a) {
    r.lo[a][lane] = down(n.box.lo[a] - n.max_r);
    r.hi[a][lane] = up(n.box.hi[a] + n.max_r);
  }
  r.first_child[lane] = n.first_child;
  r.slab[lane] = n.slab;
  r.count[lane] = n.count;
}

void BallOctree::add_item(int k, Item it) {
  Node& n = nodes_[k];
  if (n.count < bucket_) {
    if (n.slab < 0) {
      if (!free_slabs_.empty()) {
        n.slab = free_slabs_.back();
        free_slabs_.pop_back();
      } else {
        n.slab = static_cast<int>(pool_.size() / static_cast<std::size_t>(bucket_));
        pool_.resize(pool_.size() + static_cast<std::size_t>(bucket_));
      }
    }
    pool_[static_cast<std::size_t>(n.slab) * bucket_ + n.count] = it;
  } else {
    n.extra.push_back(it);
  }
  ++n.count;
  n.max_r = std::max(n.max_r, static_cast<double>(it.r));
  slot_[it.id] = k;
}

void BallOctree::release_slab(Node& n) {
  if (n.slab >= 0) free_slabs_.push_back(n.slab);
  n.slab = -1;
  n.count = 0;
  n.extra = {};
}

void BallOctree::insert(int id, const Eigen::Vector3d& centre, double radius) {
  if (id >= static_cast<int>(slot_.size())) {
    const std::size_t n = std::max<std::size_t>(id + 1, slot_.size() * 3 / 2);
    slot_.resize(n, -1);
  }
  if (slot_[id] >= 0) remove(id);
  // The float ball holds the double one: its radius covers the centre's rounding (the sum of
  // the coordinate errors bounds its length) and, by a relative 4e-7, the rounding of the float
  // distance test in query().
  Item it{{static_cast<float>(centre.x()), static_cast<float>(centre.y()), static_cast<float>(centre.z())}, 0.0f, id};
  double err = 0;
  for (int a = 0; a < 3; ++a) err += std::abs(centre[a] - static_cast<double>(it.c[a]));
  it.r = up((radius + err) * (1 + 4e-7));
  const Eigen::Vector3d c(it.c[0], it.c[1], it.c[2]);
  // Walk down (by the float centre) updating the subtree radius bounds; a full leaf splits
  // first, unless it is as deep as allowed.
  int k = 0;
  for (;;) {
    if (it.r > nodes_[k].max_r) {
      nodes_[k].max_r = it.r;
      sync(k);
    }
    if (nodes_[k].first_child < 0) {
      if (nodes_[k].count < bucket_ || nodes_[k].depth >= max_depth_) break;
      split(k);
    }
    const Eigen::Vector3d mid = 0.5 * (nodes_[k].box.lo + nodes_[k].box.hi);
    const int oct = (c.x() > mid.x() ? 1 : 0) | (c.y() > mid.y() ? 2 : 0) | (c.z() > mid.z() ? 4 : 0);
    k = nodes_[k].first_child + oct;
  }
  add_item(k, it);
  ++count_;
  sync(k);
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
    c.box.lo =
        Eigen::Vector3d((oct & 1) ? mid.x() : b.lo.x(), (oct & 2) ? mid.y() : b.lo.y(), (oct & 4) ? mid.z() : b.lo.z());
    c.box.hi =
        Eigen::Vector3d((oct & 1) ? b.hi.x() : mid.x(), (oct & 2) ? b.hi.y() : mid.y(), (oct & 4) ? b.hi.z() : mid.z());
    nodes_[first + oct] = std::move(c);
  }
  std::vector<Item> items;
  items.reserve(static_cast<std::size_t>(nodes_[k].count));
  for (int i = 0; i < nodes_[k].count; ++i) items.push_back(item_at(nodes_[k], i));
  release_slab(nodes_[k]);
  nodes_[k].first_child = first;
  for (const Item& it : items) {
    const int oct = (it.c[0] > mid.x() ? 1 : 0) | (it.c[1] > mid.y() ? 2 : 0) | (it.c[2] > mid.z() ? 4 : 0);
    add_item(first + oct, it);
  }
  sync(k);
  for (int oct = 0; oct < 8; ++oct) sync(first + oct);
}

void BallOctree::remove(int id) {
  if (!contains(id)) return;
  const int leaf = slot_[id];
  Node& n = nodes_[leaf];
  int i = 0;
  while (item_at(n, i).id != id) ++i;
  const double radius = item_at(n, i).r;
  // Keep the order of the others (determinism does not need it, but it keeps queries stable).
  for (int j = i; j + 1 < n.count; ++j) item_at(n, j) = item_at(n, j + 1);
  if (n.count > bucket_) n.extra.pop_back();
  --n.count;
  slot_[id] = -1;
  --count_;
  if (n.count == 0) release_slab(n);
  if (radius >= n.max_r) {
    // The leaf's bound was this ball: tighten it to the balls left (its ancestors keep theirs
    // until they collapse; tightening them too was measured no faster).
    double r = 0;
    for (int j = 0; j < n.count; ++j) r = std::max(r, static_cast<double>(item_at(n, j).r));
    n.max_r = r;
  }
  sync(leaf);
  if (n.parent >= 0) collapse(n.parent);
}

void BallOctree::collapse(int k) {
  // Merge the children back into `k` when they are leaves holding together at most half a
  // bucket (half, so that an insert or two does not split it again at once). Waiting for them
  // to be empty left the wake of the front full of leaves with one or two balls, and the
  // queries walked them all.
  while (k >= 0) {
    const int first = nodes_[k].first_child;
    int total = 0;
    for (int c = 0; c < 8; ++c) {
      const Node& child = nodes_[first + c];
      if (child.first_child >= 0) return;
      total += child.count;
    }
    if (2 * total > bucket_) return;
    nodes_[k].first_child = -1;
    nodes_[k].max_r = 0;
    for (int c = 0; c < 8; ++c) {
      Node& child = nodes_[first + c];
      for (int i = 0; i < child.count; ++i) add_item(k, item_at(child, i));
      release_slab(child);
    }
    free_blocks_.push_back(first);
    sync(k);
    k = nodes_[k].parent;
  }
}

void BallOctree::scan(int k, int slab, int count, const float* qlo, const float* qhi, std::vector<int>& out) const {
  auto test = [&](const Item& it) {
    // squared distance from the centre to the box, in floats (the radius covers the rounding)
    float d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const float v = it.c[a] < qlo[a] ? qlo[a] - it.c[a] : (it.c[a] > qhi[a] ? it.c[a] - qhi[a] : 0.0f);
      d2 += v * v;
    }
    if (d2 <= it.r * it.r) out.push_back(it.id);
  };
  const Item* items = pool_.data() + static_cast<std::size_t>(slab) * bucket_;
  for (int i = 0, n = std::min(count, bucket_); i < n; ++i) test(items[i]);
  if (count > bucket_)
    for (const Item& it : nodes_[k].extra) test(it);
}

void BallOctree::query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const {
  float qlo[3], qhi[3];
  for (int a = 0; a < 3; ++a) {
    qlo[a] = down(lo[a]);
    qhi[a] = up(hi[a]);
    if (root_lo_[a] > qhi[a] || root_hi_[a] < qlo[a]) return;
  }
  const Node& root = nodes_[0];
  if (root.first_child < 0) {
    if (root.count > 0) scan(0, root.slab, root.count, qlo, qhi, out);
    return;
  }
  // Small explicit stack of first children of inner nodes: no recursion, no allocation.
  int stack[8 * 64];
  int top = 0;
  stack[top++] = root.first_child;
  while (top > 0) {
    const int first = stack[--top];
    const Reach& r = reach_[static_cast<std::size_t>(block_of(first))];
    unsigned mask = 0;
    for (int c = 0; c < 8; ++c) {
      const bool meets = (r.lo[0][c] <= qhi[0]) & (r.hi[0][c] >= qlo[0]) & (r.lo[1][c] <= qhi[1]) &
                         (r.hi[1][c] >= qlo[1]) & (r.lo[2][c] <= qhi[2]) & (r.hi[2][c] >= qlo[2]);
      mask |= static_cast<unsigned>(meets) << c;
    }
    // Leaves at once, in order; inner children onto the stack so that they pop in order. (The
    // results come in another order than a plain depth-first walk's, but a fixed one.)
    // The walk waits on memory: ask for every block and slab the mask needs before reading any.
    unsigned inner = 0, leaves = 0;
    for (unsigned m = mask; m; m &= m - 1) {
      const int c = std::countr_zero(m);
      if (r.first_child[c] >= 0) {
        inner |= 1u << c;
        __builtin_prefetch(&reach_[static_cast<std::size_t>(block_of(r.first_child[c]))]);
      } else if (r.count[c] > 0) {
        leaves |= 1u << c;
        const char* slab = reinterpret_cast<const char*>(pool_.data() + static_cast<std::size_t>(r.slab[c]) * bucket_);
        const int bytes = std::min(r.count[c], bucket_) * static_cast<int>(sizeof(Item));
        for (int b = 0; b < bytes; b += 64) __builtin_prefetch(slab + b);
      }
    }
    for (unsigned m = leaves; m; m &= m - 1) {
      const int c = std::countr_zero(m);
      scan(first + c, r.slab[c], r.count[c], qlo, qhi, out);
    }
    while (inner) {
      const int c = 31 - std::countl_zero(inner);
      inner &= ~(1u << c);
      stack[top++] = r.first_child[c];
    }
  }
}

}  // namespace del::advfront
