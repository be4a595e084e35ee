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
  [[nodiscard]] bool contains(int id) const {
    return id >= 0 && id < static_cast<int>(slot_.size()) && slot_[id] >= 0;
  }
  /// Appends to `out` the ids of stored balls that intersect the box [lo, hi] (a superset is
  /// never returned: the ball-box test is exact up to rounding).
  void query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const;
  [[nodiscard]] std::size_t size() const { return count_; }

 private:
  // A stored ball, kept in its leaf: a query reads a leaf's balls from one array, not each
  // ball's centre from a table by id (the walk is bound by memory, not arithmetic).
  struct Item {
    double c[3];
    double r;
    int id;
  };
  struct Node {
    Box3 box;
    double max_r = 0;
    int first_child = -1;     // 8 consecutive children, or -1 for a leaf
    std::vector<Item> items;  // leaves only
    int depth = 0;
    int parent = -1;
  };
  void split(int node);
  /// Makes `node` a leaf again, upwards, while its children are leaves with at most half a
  /// bucket of balls together.
  void collapse(int node);

  // What a query reads of a node, packed apart from the rest (the walk is bound by memory): the
  // box widened by the node's radius bound, rounded outward to floats (half the bytes of
  // doubles; a wider box only costs a visit), and its children. reach_[k] follows nodes_[k].
  struct Reach {
    float lo[3], hi[3];
    int first_child = -1;
  };
  void sync(int node);

  std::vector<Node> nodes_;
  std::vector<Reach> reach_;
  std::vector<int> free_blocks_;         // first ids of 8-node blocks freed by collapse
  std::vector<int> slot_;  // by id: leaf node holding it, -1 when not stored
  int bucket_, max_depth_;
  std::size_t count_ = 0;
};

}  // namespace del::advfront
