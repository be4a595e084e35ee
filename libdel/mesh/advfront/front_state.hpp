#pragma once
// The containers of the advancing front (front.hpp): the nodes, the tetrahedra made so far,
// the live front faces with their octrees and queue, and the operations that keep them
// consistent (a tetrahedron added or removed opens and closes front faces). No policy lives
// here: which face to try, which apex to take and when to recover is the mesher's (front.cpp),
// whether a tetrahedron is acceptable is candidate_check.hpp's, the final fill pocket_fill.hpp's.
#include <array>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

#include "libdel/mesh/advfront/geometry.hpp"
#include "libdel/mesh/advfront/octree.hpp"
#include "libdel/mesh/advfront/surface.hpp"

namespace del::advfront {

using Tri = std::array<int, 3>;
using Tet = std::array<int, 4>;

/// Faces of a positive tet (0,1,2,3) oriented outward (the opposite vertex on the negative side).
inline constexpr int kOutFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

/// The key of a triangle whatever its orientation (sorted ids, 21 bits each).
inline std::uint64_t face_key(int a, int b, int c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 42) | (static_cast<std::uint64_t>(b) << 21) | static_cast<std::uint64_t>(c);
}

/// Is f a rotation of (a, b, c)?
inline bool same_orientation(const Tri& f, int a, int b, int c) {
  return (f[0] == a && f[1] == b && f[2] == c) || (f[0] == b && f[1] == c && f[2] == a) ||
         (f[0] == c && f[1] == a && f[2] == b);
}

/// A front face: oriented into the unmeshed region.
struct FrontFace {
  Tri v;
  int level = 0;  ///< relaxation level of the next attempt (front.cpp)
  bool alive = true;
  Vec3 centre = Vec3::Zero();  ///< bounding ball, as stored in the face octree
  double radius = 0;
  double size = -1;  ///< background size at the centroid, once asked (a face is tried ~1.3 times)
  double size_bound = std::numeric_limits<double>::infinity();  ///< an upper bound on it, from the face it grew from
  unsigned gen = 0;  ///< times this id was used: queue entries of an earlier face are stale
};

struct QueueEntry {
  int level;
  std::uint64_t order;  ///< FrontState::order_key: area class, then place
  int id;
  unsigned gen;
  bool operator>(const QueueEntry& o) const { return std::tie(level, order, id) > std::tie(o.level, o.order, o.id); }
};

class FrontState {
 public:
  /// The front of the outward surface `s`: its nodes (in order) and every triangle reversed,
  /// all queued. `growth` is the size field's (the Lipschitz constant of the size bounds);
  /// `paranoid` tests each new face against the live faces near it (crossing_face) and ends
  /// in del::Error(compute) naming both faces and the place, with the neighbourhood written
  /// to `debug_path` (when not empty).
  FrontState(const Surface& s, double growth, bool paranoid = false, std::string debug_path = "");

  // --- reading
  [[nodiscard]] const std::vector<Vec3>& x() const { return x_; }
  [[nodiscard]] int n_fixed() const { return n_fixed_; }
  [[nodiscard]] long live_nodes() const { return live_nodes_; }
  [[nodiscard]] bool node_alive(int k) const { return alive_node_[k] != 0; }
  /// Nodes known to the containers (a staged point is not among them).
  [[nodiscard]] int n_registered_nodes() const { return static_cast<int>(node_faces_.size()); }
  [[nodiscard]] const std::vector<int>& faces_at(int node) const { return node_faces_[node]; }
  [[nodiscard]] const std::vector<int>& tets_at(int node) const { return node_tets_[node]; }
  [[nodiscard]] int n_face_ids() const { return static_cast<int>(faces_.size()); }
  [[nodiscard]] const FrontFace& face(int id) const { return faces_[id]; }
  /// Level and size of a face are the mesher's to change; the rest is kept here.
  [[nodiscard]] FrontFace& face(int id) { return faces_[id]; }
  [[nodiscard]] int n_tet_ids() const { return static_cast<int>(tets_.size()); }
  [[nodiscard]] const Tet& tet(int id) const { return tets_[id]; }
  [[nodiscard]] bool tet_alive(int id) const { return alive_tet_[id] != 0; }
  [[nodiscard]] const Box3& box() const { return bbox_; }
  [[nodiscard]] const BallOctree& face_tree() const { return face_tree_; }  ///< live front faces (balls)
  [[nodiscard]] const BallOctree& node_tree() const { return node_tree_; }  ///< nodes on the front
  [[nodiscard]] const BallOctree& all_tree() const { return all_tree_; }    ///< every live node
  [[nodiscard]] long faces_made() const { return faces_made_; }
  [[nodiscard]] long tets_removed() const { return tets_removed_; }
  [[nodiscard]] bool paranoid() const { return paranoid_; }
  [[nodiscard]] const Surface& surface() const { return surface_; }

  /// The live front face with vertices {a, b, c} (either orientation), or -1.
  [[nodiscard]] int find_face(int a, int b, int c) const;
  /// Is the triangle (either orientation) one of the input surface's?
  [[nodiscard]] bool is_input_face(const Tri& v) const { return boundary_face_.count(face_key(v[0], v[1], v[2])) > 0; }
  /// The live front faces joined to `seed` by shared edges (breadth first, deterministic).
  [[nodiscard]] std::vector<int> pocket_of(int seed) const;
  /// The live tetrahedron on the meshed side of front face f, or -1 (an input face).
  [[nodiscard]] int tet_behind(int f) const;
  /// A live front face near face `id` that crosses it (exact), or -1.
  [[nodiscard]] int crossing_face(int id) const;
  /// The tag of the input triangle whose centroid is nearest to m (for reports).
  [[nodiscard]] int nearest_tag(const Vec3& m) const;
  /// Writes the live front faces and the tetrahedra within R of m to `path` (write_debug_vtk);
  /// returns the phrase for the failure message ("" when `path` is empty).
  [[nodiscard]] std::string write_neighbourhood(const std::string& path, const Vec3& m, double R) const;

  // --- changing
  int add_node(const Vec3& p);
  /// A point placed as node x().size() for exact tests only, known to nothing else; undone by
  /// unstage_point() before anything else changes.
  int stage_point(const Vec3& p) {
    x_.push_back(p);
    return static_cast<int>(x_.size()) - 1;
  }
  void unstage_point() { x_.pop_back(); }
  /// Adds a tet; `from` is the front face it was built on (or -1), whose background size
  /// bounds the sizes of the new faces (h is g-Lipschitz).
  void add_tet(const Tet& t, int from = -1);
  void remove_tet(int id);
  /// Tetrahedra whose four faces are all on the front float inside the pocket around them:
  /// removed (repeated: a removal can free a neighbour). `touched` gains their nodes.
  void remove_islands(std::vector<int>& touched);
  /// Interior nodes among `touched` left with no tet are inside a cavity now: dropped.
  void drop_orphans(const std::vector<int>& touched);
  /// While set, the ids of closed faces are used again for new ones (the advance); unset, new
  /// faces are appended (the pocket fill relies on it).
  void set_recycle(bool on) { recycle_ = on; }

  // --- the queue (smallest first by classes of area, see order_key)
  void push(int id);
  [[nodiscard]] bool queue_empty() const { return queue_.empty(); }
  QueueEntry pop() {
    const QueueEntry e = queue_.top();
    queue_.pop();
    return e;
  }
  void clear_queue() {
    while (!queue_.empty()) queue_.pop();
  }

 private:
  int new_face(const Tri& v);
  void remove_face(int id);
  [[nodiscard]] std::uint64_t order_key(double area, const Vec3& c) const;
  [[noreturn]] void fail_crossing(int id, int g) const;

  const Surface& surface_;
  double growth_;
  bool paranoid_;
  std::string debug_path_;
  Box3 bbox_;
  int n_fixed_ = 0;
  long live_nodes_ = 0;
  std::vector<Vec3> x_;
  std::vector<char> alive_node_;
  std::vector<std::vector<int>> node_faces_, node_tets_;
  std::vector<Tet> tets_;
  std::vector<char> alive_tet_;
  std::vector<FrontFace> faces_;
  std::vector<int> free_faces_;  // ids of closed faces, for new_face() while recycle_
  bool recycle_ = false;
  long faces_made_ = 0, tets_removed_ = 0;
  std::unordered_set<std::uint64_t> boundary_face_;  // keys of the input triangles
  BallOctree face_tree_, node_tree_, all_tree_;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<>> queue_;
};

}  // namespace del::advfront
