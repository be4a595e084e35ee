#pragma once
// A dynamic loose octree of balls (centre, radius): insert, remove, and "which balls may meet
// this box". It adapts to the strongly graded sizes of a tunnel mesh (fine sheath, coarse far
// field), which a uniform grid cannot. Front faces are stored as their bounding balls, nodes as
// balls of radius 0. Each octree node keeps the largest radius below it, so a box query widens
// by exactly what is needed. The front sweeps through space, so a region fills and empties
// again: an inner node whose children are leaves with half a bucket of balls between them becomes
// a leaf again (its radius bound reset), else the queries would walk ever more nearly empty, deep
// nodes with stale bounds. Query results come in a deterministic order (insertion history
// only), which keeps the mesher deterministic.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace del::advfront {

struct Box3 {
  Eigen::Vector3d lo, hi;
};

class BallOctree {
 public:
  /// `root` must contain every centre that will be inserted.
  explicit BallOctree(const Box3& root, int bucket = 24, int max_depth = 24);

  /// Stores item `id` (any integer >= 0, unique among stored items) as a ball.
  void insert(int id, const Eigen::Vector3d& centre, double radius);
  /// Removes a stored item; does nothing when it is not stored.
  void remove(int id);
  [[nodiscard]] bool contains(int id) const { return id >= 0 && id < static_cast<int>(slot_.size()) && slot_[id] >= 0; }
  /// Appends to `out` the ids of stored balls that may intersect the box [lo, hi]: every ball
  /// that does, and perhaps one within a float rounding of it (centres and radii are kept in
  /// floats, the radius rounded up to cover the centre's rounding; callers test exactly after).
  void query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const;
  [[nodiscard]] std::size_t size() const { return count_; }

 private:
  // A stored ball, kept in its leaf's slab: a query reads a leaf's balls from one short array,
  // not each ball's centre from a table by id (the walk is bound by memory, not arithmetic).
  // Floats halve the bytes; the ball (c, r) holds the double ball it stands for.
  struct Item {
    float c[3];
    float r;
    int id;
  };
  struct Node {
    Box3 box;
    double max_r = 0;
    int first_child = -1;     // 8 consecutive children, or -1 for a leaf
    int slab = -1;            // leaves: its first bucket_ items are pool_[slab * bucket_ ...]
    int count = 0;            // leaves: items held (those past bucket_ in `extra`)
    std::vector<Item> extra;  // leaves at the largest depth only, past a full slab
    int depth = 0;
    int parent = -1;
  };
  void split(int node);
  /// Makes `node` a leaf again, upwards, while its children are leaves with at most half a
  /// bucket of balls together.
  void collapse(int node);
  // By value: `it` may be read from pool_, which a new slab for `leaf` reallocates.
  void add_item(int leaf, Item it);
  void release_slab(Node& n);
  [[nodiscard]] Item& item_at(Node& n, int i) {
    return i < bucket_ ? pool_[static_cast<std::size_t>(n.slab) * bucket_ + i] : n.extra[i - bucket_];
  }

  // What a query reads of the nodes, packed apart from the rest (the walk is bound by memory
  // and by its branches): for each block of 8 siblings, their boxes widened by their radius
  // bounds, rounded outward to floats (a wider box only costs a visit), lane by lane, so that
  // one pass of compares gives the mask of the siblings a query box meets (the compiler
  // vectorises it) instead of one unpredictable branch per child; and, for leaves, where their
  // balls are, so that a query never reads a Node. Block b holds nodes 1 + 8 b .. 8 + 8 b
  // (children are allocated 8 at a time after the root).
  struct Reach {
    float lo[3][8], hi[3][8];
    int first_child[8];  // -1: a leaf
    int slab[8], count[8];
  };
  void sync(int node);
  [[nodiscard]] static int block_of(int node) { return (node - 1) >> 3; }
  void scan(int node, int slab, int count, const float* qlo, const float* qhi, std::vector<int>& out) const;

  std::vector<Node> nodes_;
  std::vector<Reach> reach_;       // by block of siblings
  float root_lo_[3], root_hi_[3];  // the root's widened box
  std::vector<Item> pool_;         // leaf slabs of bucket_ items
  std::vector<int> free_slabs_;
  std::vector<int> free_blocks_;  // first ids of 8-node blocks freed by collapse
  std::vector<int> slot_;         // by id: leaf node holding it, -1 when not stored
  int bucket_, max_depth_;
  std::size_t count_ = 0;
};

}  // namespace del::advfront
