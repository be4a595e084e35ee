#include "libdel/mesh/advfront/front.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <queue>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/octree.hpp"
#include "libdel/mesh/advfront/predicates.hpp"
#include "libdel/mesh/advfront/star_fill.hpp"

namespace del::advfront {
namespace {

using Tri = std::array<int, 3>;
using Tet = std::array<int, 4>;

// Faces of a positive tet (0,1,2,3) oriented outward (the opposite vertex on the negative side).
constexpr int kOutFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

// Attempt levels of a face: quality threshold (mean ratio) and candidate search radius (in
// local sizes). A face that fails a level is put back behind the others and retried at the
// next; past the last it triggers recovery.
constexpr int kLevels = 4;
#ifndef ADVFRONT_IMMEDIATE
#define ADVFRONT_IMMEDIATE 1
#endif
constexpr int kImmediateLevels = ADVFRONT_IMMEDIATE;
// Recoveries at one place before its stuck faces are parked for the star fill at the end
// (each recovery with a larger cavity and a larger perturbation; more rarely helps, see README).
constexpr int kMaxSiteAttempts = 6;
// Rounds of growing a pocket (view point, then the tets behind the faces that see it badly)
// before giving up with exit 1.
constexpr int kMaxPocketRounds = 30;
// Times a pocket that would not become star-shaped is handed back to the front (with more
// recoveries and another perturbation) before the mesher gives up.
constexpr int kMaxRefronts = 6;
// Recoveries granted for each such hand-back.
constexpr int kRefrontRecoveries = 5;
// The last level used to accept mean ratio 1e-4 (the recovery needed it); with the pocket fill
// behind it, a face that cannot get a tet of 0.04 is parked instead.
constexpr double kLevelQuality[kLevels] = {0.30, 0.15, 0.04, 0.02};
// A tet made only of boundary nodes (on a nearly flat skin) could never be swapped or smoothed
// away later: it needs at least this mean ratio, else the face goes to the recovery.
constexpr double kBoundaryTetFloor = 0.2;
constexpr double kLevelRadius[kLevels] = {1.1, 1.6, 2.3, 3.2};
// Smallest distance of a new point from the front faces and nodes, in local sizes: a point
// too close makes slivers later, but a squeezed cavity needs one anyway.
constexpr double kLevelClearance[kLevels] = {0.3, 0.2, 0.12, 0.06};

std::uint64_t face_key(int a, int b, int c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 42) | (static_cast<std::uint64_t>(b) << 21) | static_cast<std::uint64_t>(c);
}

bool same_orientation(const Tri& f, int a, int b, int c) {
  // f is a rotation of (a,b,c)?
  return (f[0] == a && f[1] == b && f[2] == c) || (f[0] == b && f[1] == c && f[2] == a) ||
         (f[0] == c && f[1] == a && f[2] == b);
}

struct Face {
  Tri v;
  int level = 0;
  bool alive = true;
  Vec3 centre = Vec3::Zero();  // bounding ball, as stored in the face octree
  double radius = 0;
  double size = -1;            // background size at the centroid, once asked (a face is tried ~1.3 times)
  double size_bound = std::numeric_limits<double>::infinity();  // an upper bound on it, from the face it grew from
  unsigned gen = 0;            // times this id was used: queue entries of an earlier face are stale
};

struct QueueEntry {
  int level;
  std::uint64_t order;  // Mesher::order_key: area class, then place
  int id;
  unsigned gen;
  bool operator>(const QueueEntry& o) const { return std::tie(level, order, id) > std::tie(o.level, o.order, o.id); }
};

struct RecoverySite {
  Vec3 centre;
  double radius;  // a stuck face this close is the same place again
  int count;      // recoveries here so far
  double reach;   // faces this close are re-meshed with a perturbed ideal point
};

// A deterministic pseudo-random direction per face and attempt (splitmix64 of the ids).
Vec3 jitter_direction(const std::array<int, 3>& v, int salt) {
  std::uint64_t z = (static_cast<std::uint64_t>(v[0]) * 73856093u) ^ (static_cast<std::uint64_t>(v[1]) * 19349663u) ^
                    (static_cast<std::uint64_t>(v[2]) * 83492791u) ^ (static_cast<std::uint64_t>(salt) << 40);
  Vec3 d;
  for (int k = 0; k < 3; ++k) {
    z += 0x9e3779b97f4a7c15ull;
    std::uint64_t r = z;
    r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ull;
    r = (r ^ (r >> 27)) * 0x94d049bb133111ebull;
    r ^= r >> 31;
    d[k] = static_cast<double>(r >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  }
  return d;
}

class Mesher {
 public:
  Mesher(const Surface& s, const SizeField& size, const FrontOptions& opt, const Log& log)
      : size_(size), opt_(opt), log_(log), surface_(s), bbox_(make_box(s)), face_tree_(bbox_), node_tree_(bbox_),
        all_tree_(bbox_) {
    n_fixed_ = static_cast<int>(s.nodes.rows());
    DEL_REQUIRE(opt.max_nodes < (1L << 21), "max_nodes " << opt.max_nodes << " is above the mesher's limit of 2^21");
    x_.reserve(n_fixed_ * 4);
    for (int i = 0; i < n_fixed_; ++i) add_node(s.nodes.row(i).transpose());
    // Front: every boundary face, reversed (the surface is outward, the front points inward).
    for (Index t = 0; t < s.tris.rows(); ++t) {
      new_face({s.tris(t, 0), s.tris(t, 2), s.tris(t, 1)});
      boundary_face_.insert(face_key(s.tris(t, 0), s.tris(t, 1), s.tris(t, 2)));
    }
  }

  TetMesh run(FrontStats* stats) {
    Timer timer;
    max_recoveries_ = opt_.max_recoveries;
    // A pocket that cannot be made star-shaped goes back to the front (fill_pockets); the
    // front and the fill then run again, a bounded number of times.
    for (int round = 0;; ++round) {
      advance();
      if (fill_pockets(round + 1 < kMaxRefronts)) break;
    }
    TetMesh out;
    std::vector<int> map(x_.size(), -1);
    for (int i = 0; i < static_cast<int>(x_.size()); ++i)
      if (alive_node_[i]) {
        map[i] = static_cast<int>(out.nodes.size());
        out.nodes.push_back(x_[i]);
      }
    for (int t = 0; t < static_cast<int>(tets_.size()); ++t)
      if (alive_tet_[t]) out.tets.push_back({map[tets_[t][0]], map[tets_[t][1]], map[tets_[t][2]], map[tets_[t][3]]});
    out.n_boundary_nodes = n_fixed_;
    if (stats) {
      stats->recoveries = recoveries_;
      stats->tets_removed = tets_removed_;
      stats->face_attempts = attempts_;
      stats->pockets_filled = pockets_filled_;
      stats->pocket_tets = pocket_tets_;
      stats->refronts = refronts_;
      stats->seconds = timer.seconds();
    }
    return out;
  }

 private:
  // The advancing front proper: faces from the queue, smallest first (by classes of area, see
  // order_key), until it is empty.
  void advance() {
    // Face ids are used again only here: fill_pockets() relies on new faces being appended.
    recycle_ = true;
    advance_queue();
    recycle_ = false;
  }
  void advance_queue() {
    while (!queue_.empty()) {
      const QueueEntry e = queue_.top();
      queue_.pop();
      Face& f = faces_[e.id];
      if (!f.alive || f.level != e.level || f.gen != e.gen) continue;  // stale entry
      ++attempts_;
      DEL_CHECK(attempts_ < 40 * faces_made_ + 1000000,
                "advancing front made no progress after " << attempts_ << " face attempts");
      if (try_face(e.id)) continue;
      // The first relaxation is tried at once (a face a little squeezed is common); further
      // ones wait until the rest of the front has moved.
      if (f.level < kImmediateLevels) {
        ++f.level;
        if (try_face(e.id)) continue;
      }
      if (f.level + 1 < kLevels) {
        ++f.level;
        push(e.id);
      } else {
        recover(e.id);  // or parks the face for fill_pockets
      }
    }
  }

  static Box3 make_box(const Surface& s) {
    Box3 b{s.nodes.colwise().minCoeff().transpose(), s.nodes.colwise().maxCoeff().transpose()};
    const Vec3 pad = 0.01 * (b.hi - b.lo) + Vec3::Constant(1e-9);
    return {b.lo - pad, b.hi + pad};
  }

  int add_node(const Vec3& p) {
    const int id = static_cast<int>(x_.size());
    x_.push_back(p);
    alive_node_.push_back(1);
    node_faces_.emplace_back();
    node_tets_.emplace_back();
    all_tree_.insert(id, p, 0.0);
    ++live_nodes_;
    return id;
  }

  // The queue's order within a level: by area, but in classes of a factor sqrt 2 (edges within
  // 19 %), and within a class along a Morton curve through the centroids. Strict smallest first
  // jumps across the whole tunnel at every step (faces of one size are everywhere), and every
  // octree leaf, face and node it reads is a cache miss; the curve keeps consecutive faces
  // close. FX-35 production front 27 % faster; quality unchanged to the figures reported
  // (1st-percentile dihedral 34.5 deg, mean radius ratio 0.858). Coarser classes (a factor 2)
  // were faster again but lost 0.01 of mean radius ratio on F-Wing coarse.
  std::uint64_t order_key(double area, const Vec3& c) const {
    const long octave2 = static_cast<long>(std::floor(2.0 * std::log2(std::max(area, 1e-300))));
    const auto cls = static_cast<std::uint64_t>(std::clamp<long>(octave2 + 2048, 0, 4095));
    std::uint64_t morton = 0;
    for (int a = 0; a < 3; ++a) {
      const double u = std::clamp((c[a] - bbox_.lo[a]) / (bbox_.hi[a] - bbox_.lo[a]), 0.0, 1.0);
      const auto q = static_cast<std::uint64_t>(u * 1023.0);  // 10 bits per axis
      for (int b = 0; b < 10; ++b) morton |= ((q >> b) & 1u) << (3 * b + a);
    }
    return (cls << 30) | morton;
  }

  void push(int id) {
    const Tri& v = faces_[id].v;
    const double area = 0.5 * (x_[v[1]] - x_[v[0]]).cross(x_[v[2]] - x_[v[0]]).norm();
    queue_.push({faces_[id].level, order_key(area, (x_[v[0]] + x_[v[1]] + x_[v[2]]) / 3.0), id, faces_[id].gen});
  }

  int new_face(const Tri& v) {
    const Vec3 c = (x_[v[0]] + x_[v[1]] + x_[v[2]]) / 3.0;
    double r = 0;
    for (int k = 0; k < 3; ++k) {
      r = std::max(r, (x_[v[k]] - c).norm());
      if (node_faces_[v[k]].empty()) node_tree_.insert(v[k], x_[v[k]], 0.0);
    }
    r = r * (1 + 1e-9) + 1e-300;
    // While the front advances, the ids of closed faces are used again: the live front then
    // stays in a small part of faces_ (the history is a million faces on production meshes,
    // the front a few per cent of it), which keeps the checks' reads in cache.
    int id;
    if (recycle_ && !free_faces_.empty()) {
      id = free_faces_.back();
      free_faces_.pop_back();
      const unsigned gen = faces_[id].gen + 1;
      faces_[id] = {v, 0, true, c, r};
      faces_[id].gen = gen;
    } else {
      id = static_cast<int>(faces_.size());
      faces_.push_back({v, 0, true, c, r});
    }
    ++faces_made_;
    for (int k = 0; k < 3; ++k) node_faces_[v[k]].push_back(id);
    face_tree_.insert(id, c, r);
    push(id);
#ifdef ADVFRONT_PARANOID
    check_new_face(id);
#endif
    return id;
  }

  void remove_face(int id) {
    Face& f = faces_[id];
    f.alive = false;
    face_tree_.remove(id);
    for (int k = 0; k < 3; ++k) {
      auto& nf = node_faces_[f.v[k]];
      nf.erase(std::find(nf.begin(), nf.end(), id));
      if (nf.empty()) node_tree_.remove(f.v[k]);
    }
    free_faces_.push_back(id);
  }

  // The live front face with vertices {a, b, c} (either orientation), or -1: from a's faces,
  // a short list the checks have just read (a table of all front faces missed the cache at
  // every lookup).
  int find_face(int a, int b, int c) const {
    for (int g : node_faces_[a]) {
      const Tri& v = faces_[g].v;
      if ((v[0] == b || v[1] == b || v[2] == b) && (v[0] == c || v[1] == c || v[2] == c)) return g;
    }
    return -1;
  }

  /// Adds a tet; `from` is the front face it was built on (or -1), whose background size
  /// bounds the sizes of the new faces (h is g-Lipschitz).
  void add_tet(const Tet& t, int from = -1) {
    double from_size = -1;
    Vec3 from_centre = Vec3::Zero();
    if (from >= 0 && faces_[from].size >= 0) {
      from_size = faces_[from].size;
      from_centre = faces_[from].centre;
    }
    const int id = static_cast<int>(tets_.size());
    tets_.push_back(t);
    alive_tet_.push_back(1);
    for (int k = 0; k < 4; ++k) node_tets_[t[k]].push_back(id);
    for (const auto& lf : kOutFace) {
      const int a = t[lf[0]], b = t[lf[1]], c = t[lf[2]];
      const int f = find_face(a, b, c);
      if (f >= 0) {
        remove_face(f);  // the face closes: meshed on both sides now
      } else {
        const int g = new_face({a, b, c});  // outward of the new tet = into the unmeshed region
        if (from_size >= 0) {
          // Widened a little: a bound rounded below the exact minimum would change the value.
          Face& nf = faces_[g];
          nf.size_bound = (from_size + size_.growth() * (nf.centre - from_centre).norm()) * (1 + 1e-9);
        }
      }
    }
  }

  void remove_tet(int id) {
    alive_tet_[id] = 0;
    const Tet& t = tets_[id];
    for (int k = 0; k < 4; ++k) {
      auto& nt = node_tets_[t[k]];
      nt.erase(std::find(nt.begin(), nt.end(), id));
    }
    for (const auto& lf : kOutFace) {
      const int a = t[lf[0]], b = t[lf[1]], c = t[lf[2]];
      const int f = find_face(a, b, c);
      if (f >= 0)
        remove_face(f);  // the unmeshed region beyond it merges with the removed tet
      else
        new_face({a, c, b});  // now faces into the removed tet
    }
    ++tets_removed_;
  }

  // The outward face planes of a tet, for the separating-plane filter below (computed once per
  // candidate, used for every front face near it).
  struct TetPlanes {
    Vec3 a[4], n[4];
    int v[4][3];
  };
  TetPlanes planes_of(const Tet& t) const {
    TetPlanes p;
    for (int f = 0; f < 4; ++f) {
      for (int k = 0; k < 3; ++k) p.v[f][k] = t[kOutFace[f][k]];
      p.a[f] = x_[p.v[f][0]];
      p.n[f] = (x_[p.v[f][1]] - p.a[f]).cross(x_[p.v[f][2]] - p.a[f]);
    }
    return p;
  }
  // Cheap separating-plane filter: is triangle g strictly outside one face plane of the tet
  // (vertices shared with that face count as on it)? Then the exact tests cannot find a conflict.
  // The margin dwarfs the rounding error of the double determinants.
  bool separated(const TetPlanes& p, const Tri& g, double eps) const {
    for (int f = 0; f < 4; ++f) {
      bool all_out = true;
      for (int k = 0; k < 3 && all_out; ++k) {
        const int v = g[k];
        if (v == p.v[f][0] || v == p.v[f][1] || v == p.v[f][2]) continue;
        all_out = p.n[f].dot(x_[v] - p.a[f]) > eps;
      }
      if (all_out) return true;
    }
    return false;
  }

  // The other way round: are the tet's vertices not on triangle g strictly on one side of g's
  // plane? Then the tet meets g's plane only at shared vertices, where no crossing is counted
  // (segment_triangle_conflict). A front face beside a good candidate usually has the tet on
  // its inner side, which the tet's own planes do not always show. The margin covers the
  // rounding of the normal for any shape of g (it scales with the edge lengths, not the area).
  bool plane_separates(const Tet& t, const Tri& g) const {
    const Vec3& a = x_[g[0]];
    const Vec3 e1 = x_[g[1]] - a, e2 = x_[g[2]] - a;
    const Vec3 n = e1.cross(e2);
    const double scale = 1e-10 * e1.lpNorm<Eigen::Infinity>() * e2.lpNorm<Eigen::Infinity>();
    int side = 0;
    for (int k : t) {
      if (k == g[0] || k == g[1] || k == g[2]) continue;
      const Vec3 r = x_[k] - a;
      const double s = n.dot(r), tol = scale * r.lpNorm<Eigen::Infinity>();
      const int sk = s > tol ? 1 : (s < -tol ? -1 : 0);
      if (sk == 0 || (side != 0 && sk != side)) return false;
      side = sk;
    }
    return side != 0;
  }

#ifdef ADVFRONT_PARANOID
  // Debug builds (-DADVFRONT_PARANOID): the front must never cross itself. Each new face is
  // tested exactly against the live faces near it when it is made, which names the step that
  // first breaks the front (a crossing needs a new face; nodes do not move here). About twice
  // the normal run time.
  void check_new_face(int id) {
    const Tri& v = faces_[id].v;
    std::vector<int> nf;
    face_tree_.query(x_[v[0]].cwiseMin(x_[v[1]]).cwiseMin(x_[v[2]]), x_[v[0]].cwiseMax(x_[v[1]]).cwiseMax(x_[v[2]]), nf);
    for (int g : nf)
      if (g != id && triangles_conflict(faces_[g].v.data(), v.data(), x_)) {
        fprintf(stderr, "PARANOID: new front face %d (%d %d %d) crosses front face %d (%d %d %d); %zu tets, %ld recoveries, %ld pockets filled\n",
                id, v[0], v[1], v[2], g, faces_[g].v[0], faces_[g].v[1], faces_[g].v[2], tets_.size(), recoveries_, pockets_filled_);
        abort();
      }
  }
#endif
  // Tally of why candidates were refused (reported when the mesher gives up).
  bool reject(int why) {
    ++rejects_[why];
    return false;
  }
  static constexpr const char* kRejectNames[7] = {"not positive", "face behind", "new point near a face",
                                                  "edge crosses front", "front crosses face", "new point near a node",
                                                  "node inside"};

  // Is tetrahedron (a,b,c,d) on front face `fid` = (a,b,c) acceptable?
  bool valid(int fid, const Tet& t, bool new_point, double h, int level) {
    const double clear2 = kLevelClearance[level] * kLevelClearance[level] * h * h;
    const int a = t[0], b = t[1], c = t[2], d = t[3];
    if (orient3d(x_[a], x_[b], x_[c], x_[d]) <= 0) return reject(0);
    Vec3 lo = x_[a].cwiseMin(x_[b]).cwiseMin(x_[c]).cwiseMin(x_[d]);
    Vec3 hi = x_[a].cwiseMax(x_[b]).cwiseMax(x_[c]).cwiseMax(x_[d]);
    const double L = (hi - lo).maxCoeff();
    const double eps = 1e-10 * L * L * L;
    // A new point also looks for faces and nodes within its clearance: the query box is the
    // tet's box joined with the cube of that clearance around the point (not the tet's box
    // widened by it all round, three times the volume for the same answers).
    const Vec3 pad = Vec3::Constant(1e-9 * L);
    if (new_point) {
      const Vec3 cl = Vec3::Constant(kLevelClearance[level] * h);
      lo = lo.cwiseMin(x_[d] - cl);
      hi = hi.cwiseMax(x_[d] + cl);
    }
    const int new_face_v[3][3] = {{a, b, d}, {b, c, d}, {c, a, d}};
    const std::uint64_t new_key[3] = {face_key(a, b, d), face_key(b, c, d), face_key(c, a, d)};
    const TetPlanes planes = planes_of(t);
    // Conflict of the tet with front face g: the reason (as reject()), or -1.
    auto conflict = [&](int g) -> int {
      const Tri& gv = faces_[g].v;
      // A front face that coincides with a side of the tet must face into it (it will close).
      bool coincide = false;
      const std::uint64_t key = face_key(gv[0], gv[1], gv[2]);
      for (int j = 0; j < 3; ++j) {
        const auto& nf = new_face_v[j];
        if (key != new_key[j]) continue;
        coincide = true;
        // nf is oriented outward of the tet; the front face must point into the tet, the
        // other way (else the tet would lie on the meshed side of it).
        if (same_orientation(gv, nf[0], nf[1], nf[2])) return 1;
      }
      if (coincide) return -1;
      // Keep a new point off the front faces nearby: a point too close makes slivers later. (A
      // face whose bounding ball is farther than the clearance cannot be that close.)
      if (new_point && (faces_[g].centre - x_[d]).norm() - faces_[g].radius < kLevelClearance[level] * h) {
        const Vec3 q = closest_point_on_triangle(x_[d], x_[gv[0]], x_[gv[1]], x_[gv[2]]);
        if ((q - x_[d]).squaredNorm() < clear2) return 2;
      }
      if (separated(planes, gv, eps) || plane_separates(t, gv)) return -1;
      for (int k = 0; k < 3; ++k)
        if (segment_triangle_conflict(t[k], d, gv[0], gv[1], gv[2], x_)) return 3;
      for (int k = 0; k < 3; ++k)
        for (const auto& nf : new_face_v)
          if (segment_triangle_conflict(gv[k], gv[(k + 1) % 3], nf[0], nf[1], nf[2], x_)) {
#ifdef ADVFRONT_PARANOID
            if (explain_) fprintf(stderr, "  tet %d %d %d %d: front edge %d-%d (face %d: %d %d %d) crosses new face %d %d %d\n", a, b, c, d, gv[k], gv[(k + 1) % 3], g, gv[0], gv[1], gv[2], nf[0], nf[1], nf[2]);
#endif
            return 4;
          }
      return -1;
    };
    // Most refusals come from the front faces at the tet's own vertices: test those first, which
    // spares the octree query for them (the query below would find them again: their balls hold
    // a vertex of the tet).
    if (face_stamp_.size() < faces_.size()) face_stamp_.resize(faces_.size() + faces_.size() / 2 + 16, 0);
    ++stamp_;
    // (The faces are scattered in memory: ask for all of them before reading the first.)
    for (int k : t)
      if (k < static_cast<int>(node_faces_.size()))
        for (int g : node_faces_[k]) __builtin_prefetch(&faces_[g]);
    for (int k : t) {
      if (k >= static_cast<int>(node_faces_.size())) continue;  // a staged new point
      for (int g : node_faces_[k]) {
        if (g == fid || face_stamp_[g] == stamp_) continue;
        face_stamp_[g] = stamp_;
        if (const int why = conflict(g); why >= 0) return reject(why);
      }
    }
    near_.clear();
    face_tree_.query(lo - pad, hi + pad, near_);
    for (int g : near_)
      if (g != fid && face_stamp_[g] != stamp_)
        if (const int why = conflict(g); why >= 0) return reject(why);
    // The front nodes in the box are vertices of the front faces found above (a node's faces'
    // balls hold it), so no second query is needed: each vertex once, by a stamp.
    const Vec3 qlo = lo - pad, qhi = hi + pad;
    if (node_stamp_.size() < x_.size()) node_stamp_.resize(x_.size() + x_.size() / 2 + 16, 0);
    ++stamp_;
    for (int g : near_)
      for (int n : faces_[g].v) {
        if (node_stamp_[n] == stamp_) continue;
        node_stamp_[n] = stamp_;
        if (n == a || n == b || n == c || n == d) continue;
        const Vec3& p = x_[n];
        if (p.x() < qlo.x() || p.x() > qhi.x() || p.y() < qlo.y() || p.y() > qhi.y() || p.z() < qlo.z() || p.z() > qhi.z())
          continue;
        if (new_point && (p - x_[d]).squaredNorm() < clear2) return reject(5);
        if (in_closed_tet(x_[a], x_[b], x_[c], x_[d], p)) return reject(6);
      }
    return true;
  }

  bool try_face(int fid) {
    const Tri v = faces_[fid].v;
    const int level = faces_[fid].level;
    // Copies: staging a new point below may reallocate x_.
    const Vec3 A = x_[v[0]], B = x_[v[1]], C = x_[v[2]];
    const Vec3 m = (A + B + C) / 3.0;
    const Vec3 n = (B - A).cross(C - A).normalized();
    const double e = ((B - A).norm() + (C - B).norm() + (A - C).norm()) / 3.0;
    // Where a cavity was recovered, the same boundary would grow the same stuck layers again
    // (the method is deterministic): perturb the ideal point there, more at each new attempt.
    int perturb = 0;
    for (const auto& site : sites_)
      if ((site.centre - m).squaredNorm() < site.reach * site.reach) perturb = std::max(perturb, site.count + 1);
    if (faces_[fid].size < 0) faces_[fid].size = size_(m, faces_[fid].size_bound);
    const double h = std::clamp(faces_[fid].size, 0.6 * e, 1.4 * e);
    const double r2 = ((A - m).squaredNorm() + (B - m).squaredNorm() + (C - m).squaredNorm()) / 3.0;
    const double height = std::sqrt(std::max(h * h - r2, 0.15 * h * h));

    Vec3 ideal = m + height * n;
    if (perturb) ideal += 0.06 * std::min(perturb, 6) * h * jitter_direction(v, perturb + 7 * refronts_);
    const double R = kLevelRadius[level] * h;
    const double qmin = kLevelQuality[level];

    std::vector<Cand>& cand = cand_;
    cand.clear();
    near_.clear();
    node_tree_.query(ideal - Vec3::Constant(R), ideal + Vec3::Constant(R), near_);
    // The front faces on each edge of this one, as (edge, third vertex): an apex that is such
    // a third vertex closes that face. Read from the faces at the vertices (which the checks
    // read next anyway), not looked up in the face table per candidate (a cache miss each).
    std::vector<std::array<int, 2>>& closers = closers_;
    closers.clear();
    for (int e = 0; e < 3; ++e) {
      const int p = v[e], q = v[(e + 1) % 3];
      for (int g : node_faces_[p]) {
        if (g == fid) continue;
        int third = -1;
        bool has_q = false;
        for (int w : faces_[g].v) {
          if (w == q)
            has_q = true;
          else if (w != p)
            third = w;
        }
        if (has_q && third >= 0) closers.push_back({e, third});
      }
    }
    bool crowded = false;  // an existing node near the ideal point: do not add one beside it
    Vec3 visible = Vec3::Zero();  // centre of the candidate nodes
    int n_visible = 0;
    for (int k : near_) {
      if (k == v[0] || k == v[1] || k == v[2]) continue;
      const double d2 = (x_[k] - ideal).squaredNorm();
      if (d2 > R * R) continue;
      if (d2 < 0.25 * h * h) crowded = true;
      const double q = mean_ratio(A, B, C, x_[k]);
      if (q < qmin) continue;
      if (k < n_fixed_ && v[0] < n_fixed_ && v[1] < n_fixed_ && v[2] < n_fixed_ && q < kBoundaryTetFloor) continue;
      // Prefer apexes that close neighbouring front faces: it keeps the front from folding
      // over itself (the usual cause of cavities that cannot be closed).
      int closes = 0;
      for (int e = 0; e < 3; ++e)
        closes += std::any_of(closers.begin(), closers.end(), [&](const std::array<int, 2>& c) { return c[0] == e && c[1] == k; });
      cand.push_back({q + (q > 0.15 ? 0.15 * closes : 0.0), k, x_[k]});
      visible += x_[k];
      ++n_visible;
    }
    if ((!crowded || level > 0) && live_nodes_ < opt_.max_nodes) {
      // New points: the ideal one first, lower ones at later levels (a face squeezed by a
      // nearby front needs a flatter tet).
      const double scale[4] = {1.0, 0.65, 0.4, 0.25};
      for (int s = 0; s <= level; ++s) {
        const Vec3 p = m + scale[s] * (ideal - m);
        const double q = mean_ratio(A, B, C, p);
        if (q >= qmin) cand.push_back({0.9 * q - 0.01 * s, -1, p});
      }
      if (level >= 2 && n_visible > 0) {
        // Into a squeezed cavity: towards the middle of the nodes that can be seen.
        const Vec3 mid = visible / n_visible;
        for (double w : {0.5, 0.3}) {
          const Vec3 p = m + w * (mid - m);
          const double q = mean_ratio(A, B, C, p);
          if (q >= qmin) cand.push_back({0.5 * q, -1, p});
        }
      }
    }
    cand_count_ = static_cast<long>(cand.size());
    std::stable_sort(cand.begin(), cand.end(), [](const Cand& p, const Cand& q) {
      return p.score > q.score || (p.score == q.score && p.node > q.node);
    });
    for (const Cand& c : cand) {
      if (c.node >= 0) {
        const Tet t{v[0], v[1], v[2], c.node};
        if (valid(fid, t, false, h, level)) {
          add_tet(t, fid);
          return true;
        }
      } else {
        // Stage the point as node x_.size() without registering it anywhere yet.
        x_.push_back(c.p);
        const int d = static_cast<int>(x_.size()) - 1;
        const bool ok = valid(fid, {v[0], v[1], v[2], d}, true, h, level);
        x_.pop_back();
        if (ok) {
          const int id = add_node(c.p);
          add_tet({v[0], v[1], v[2], id}, fid);
          return true;
        }
      }
    }
    return false;
  }

  void recover(int fid) {
    const Tri v = faces_[fid].v;
    const unsigned gen = faces_[fid].gen;
    const Vec3 m = (x_[v[0]] + x_[v[1]] + x_[v[2]]) / 3.0;
    const double e = ((x_[v[1]] - x_[v[0]]).norm() + (x_[v[2]] - x_[v[1]]).norm() + (x_[v[0]] - x_[v[2]]).norm()) / 3.0;
    const double h = std::max(e, std::min(size_(m), 2 * e));
    int count = 0;
    RecoverySite* site = nullptr;
    for (auto& s : sites_)
      if ((s.centre - m).norm() < s.radius) {
        site = &s;
        break;
      }
    if (site) count = ++site->count;
    // (the site's reach is set below, once the removal radius is known)
    // Too many attempts here (or in all): the face stays on the front, out of the queue; the
    // pocket around it is filled at the end, when the rest of the front has closed around it.
    if (count > kMaxSiteAttempts || recoveries_ >= max_recoveries_) return;
    ++recoveries_;
    std::vector<int> removed;
    double R = 0;
    for (int grow = 0; removed.empty() && grow < 6; ++grow) {
      R = h * (1.2 + 0.8 * (count + grow));
      near_.clear();
      all_tree_.query(m - Vec3::Constant(R), m + Vec3::Constant(R), near_);
      for (int k : near_) {
        if ((x_[k] - m).norm() > R) continue;
        for (int t : node_tets_[k]) removed.push_back(t);
      }
      std::sort(removed.begin(), removed.end());
      removed.erase(std::unique(removed.begin(), removed.end()), removed.end());
    }
    if (removed.empty()) return;  // nothing to remove here: parked
    if (!site) {
      sites_.push_back({m, 2 * h, 0, R + 2 * h});
    } else {
      site->reach = std::max(site->reach, R + 2 * h);
    }
    std::vector<int> touched;
    for (int t : removed) {
      for (int k = 0; k < 4; ++k) touched.push_back(tets_[t][k]);
      remove_tet(t);
    }
    drop_orphans(touched);
    // Every front face of the cavity starts again at the first level.
    near_.clear();
    face_tree_.query(m - Vec3::Constant(R + 2 * h), m + Vec3::Constant(R + 2 * h), near_);
    for (int g : near_)
      if (faces_[g].alive && faces_[g].level > 0) {
        faces_[g].level = 0;
        push(g);
      }
    if (faces_[fid].alive && faces_[fid].gen == gen) {
      faces_[fid].level = 0;
      push(fid);
    }
  }

  // The faces left on the front once the queue is empty (parked ones) bound closed pockets.
  // Each pocket (faces joined by shared edges) gets a view point p (star_fill.hpp); the
  // tetrahedron behind every pocket face that does not see p strictly is removed (the pocket
  // grows just where it must), until p sees the whole pocket, which is then filled by the cones
  // (face, p). A pocket face that does not see p and is an input triangle cannot be removed: a
  // new p is chosen from the grown pocket. After kMaxPocketRounds such rounds the pocket goes
  // back to the front (refront; returns false); when that is no longer allowed, gives up
  // (exit 1, with the place).
  bool fill_pockets(bool may_refront) {
    long removals = 0;
    const long max_removals = 200 + 20 * static_cast<long>(n_fixed_);
    // Faces never come back to life and new ones are appended: the first live face is found
    // from where the last search stopped (a scan from 0 per pocket was quadratic).
    int cursor = 0;
    for (;;) {
      int seed = -1;
      for (int f = cursor; f < static_cast<int>(faces_.size()) && seed < 0; ++f)
        if (faces_[f].alive) seed = f;
      cursor = std::max(cursor, seed);
      if (seed < 0) break;
      std::vector<int> pocket = pocket_of(seed);
      std::vector<Tri> tris;
      bool done = false;
      for (int round = 0; round < kMaxPocketRounds && !done; ++round) {
        tris.clear();
        for (int f : pocket) tris.push_back(faces_[f].v);
        const Vec3 p = view_point(x_, tris);
        // The cones must be positive (exact) and, while the budget lasts, not flat: a flat
        // cone is a sliver no later pass can remove when its face is an input triangle.
        const double q_need = round < kMaxPocketRounds / 3 ? 0.15 : (round < 2 * kMaxPocketRounds / 3 ? 0.04 : 0.0);
        std::vector<int> bad, enclosed, crossing;
        bool bad_boundary = false, all_visible = true;
        for (int f : pocket) {
          const Tri& v = faces_[f].v;
          const bool sees = orient3d(x_[v[0]], x_[v[1]], x_[v[2]], p) > 0;
          all_visible = all_visible && sees;
          if (sees && mean_ratio(x_[v[0]], x_[v[1]], x_[v[2]], p) >= q_need) {
            const int inside = cone_holds_node(v, p);
            if (inside < 0) continue;
            enclosed.push_back(inside);
          }
          if (is_input_face(v)) bad_boundary = true;
          else bad.push_back(f);
        }
        // p sees the whole pocket and no node is in a cone, so the cones fill it, unless a
        // piece of front lies across it with all its nodes on the pocket (a tet touching it at
        // its corners): no node test sees that, only the faces' own crossing tests.
        bool cones_cross = false;  // then no fill, even past the removal budget
        if (all_visible && enclosed.empty() && ((bad.empty() && !bad_boundary) || removals > max_removals))
          for (int f : pocket)
            if (const int g = cone_crosses_front(f, p); g >= 0) {
              cones_cross = true;
              if (std::find(pocket.begin(), pocket.end(), g) == pocket.end() && !is_input_face(faces_[g].v)) {
                crossing.push_back(g);
              } else if (is_input_face(faces_[f].v)) {
                bad_boundary = true;
              } else {
                bad.push_back(f);
              }
            }
        if (all_visible && !cones_cross &&
            ((bad.empty() && !bad_boundary) || (removals > max_removals && enclosed.empty()))) {
          const int id = add_node(p);
          for (int f : pocket) {
            const Tri v = faces_[f].v;
            add_tet({v[0], v[1], v[2], id});
          }
          ++pockets_filled_;
          pocket_tets_ += static_cast<long>(pocket.size());
          done = true;
          break;
        }
        if (removals > max_removals) break;
        // An input face in the way cannot go: grow the pocket at all its other faces instead,
        // which moves the view point.
        if (bad.empty() && crossing.empty())
          for (int f : pocket)
            if (!is_input_face(faces_[f].v)) bad.push_back(f);
        std::vector<int> touched;
        int keep = -1;
        const int first_new = static_cast<int>(faces_.size());
        // Front pieces inside the pocket: their tetrahedra go, so they join it.
        for (int n : enclosed)
          while (!node_tets_[n].empty()) {
            const int c = node_tets_[n].back();
            for (int k : tets_[c]) touched.push_back(k);
            const std::size_t before = faces_.size();
            remove_tet(c);
            ++removals;
            if (faces_.size() > before) keep = static_cast<int>(before);
          }
        // A piece of front across the pocket: the tetrahedra behind its faces go, a few at each
        // round, until nothing crosses the cones (an input face in the way is handled above: the
        // pocket grows at the face whose cone meets it).
        for (int g : crossing) {
          if (!faces_[g].alive) continue;
          const int c = tet_behind(g);
          if (c < 0) continue;
          for (int k : tets_[c]) touched.push_back(k);
          remove_tet(c);
          ++removals;
        }
        for (int f : bad) {
          if (!faces_[f].alive) continue;
          const int c = tet_behind(f);
          if (c < 0) continue;
          for (int k : tets_[c]) touched.push_back(k);
          const std::size_t before = faces_.size();
          remove_tet(c);
          ++removals;
          if (faces_.size() > before) keep = static_cast<int>(before);
        }
        remove_islands(touched);
        drop_orphans(touched);
        // The seed of the grown pocket must be alive: a later removal or an island can close
        // the face it was, and a pocket grown from a dead face covers meshed space (its cone
        // opens a face instead of closing one; the front then crosses itself).
        if (keep >= 0 && !faces_[keep].alive) {
          keep = -1;
          for (int f = first_new; f < static_cast<int>(faces_.size()) && keep < 0; ++f)
            if (faces_[f].alive) keep = f;
        }
        if (keep < 0)
          for (int f : pocket)
            if (faces_[f].alive) keep = f;
        if (keep < 0) break;
        pocket = pocket_of(keep);
      }
      if (!done && may_refront) {
        refront(pocket);
        return false;
      }
      if (!done) {
        int nb = 0, seen = 0;
        const Vec3 p = view_point(x_, tris);
        for (const Tri& t : tris) {
          nb += static_cast<int>(is_input_face(t));
          seen += orient3d(x_[t[0]], x_[t[1]], x_[t[2]], p) > 0;
        }
        const Tri v0 = tris.front();
        const Vec3 m = (x_[v0[0]] + x_[v0[1]] + x_[v0[2]]) / 3.0;
        fail(pocket.front(), m, (x_[v0[1]] - x_[v0[0]]).norm(), kMaxPocketRounds,
             "a pocket of " + std::to_string(pocket.size()) + " front faces (" + std::to_string(nb) +
                 " of them input faces; " + std::to_string(seen) + " see the best point) could not be made star-shaped");
      }
    }
    while (!queue_.empty()) queue_.pop();  // the fill does not use the queue
    return true;
  }

  // A pocket the star fill could not handle (typically long, or folded around a front piece)
  // goes back to the front: the faces it has grown to are queued at the first level, with
  // another perturbation of the ideal points there and a fresh allowance of recoveries (the
  // sites in it may recover again). The rest of the parked faces wait for the next fill.
  void refront(const std::vector<int>& pocket) {
    ++refronts_;
    while (!queue_.empty()) queue_.pop();
    std::vector<int> live;
    for (int f : pocket)
      if (faces_[f].alive) live.push_back(f);
    if (live.empty()) return;
    const std::vector<int> faces = pocket_of(live.front());
    Vec3 lo = x_[faces_[faces.front()].v[0]], hi = lo;
    for (int f : faces)
      for (int k : faces_[f].v) {
        lo = lo.cwiseMin(x_[k]);
        hi = hi.cwiseMax(x_[k]);
      }
    const Vec3 centre = 0.5 * (lo + hi);
    const double reach = 0.5 * (hi - lo).norm();
    for (auto& site : sites_)
      if ((site.centre - centre).norm() < reach + site.radius) site.count = std::min(site.count, kMaxSiteAttempts / 2);
    // Radius 0: the site only perturbs; the recoveries use the sites they make.
    sites_.push_back({centre, 0.0, kMaxSiteAttempts / 2, reach});
    max_recoveries_ = recoveries_ + kRefrontRecoveries;
    for (int f : faces) {
      faces_[f].level = 0;
      push(f);
    }
  }

  // The live front faces joined to `seed` by shared edges (breadth first, deterministic).
  std::vector<int> pocket_of(int seed) const {
    DEL_CHECK(faces_[seed].alive, "pocket seeded from closed face " << seed);
    std::vector<int> out{seed};
    std::unordered_set<int> seen{seed};
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Tri& v = faces_[out[i]].v;
      for (int k = 0; k < 3; ++k) {
        const int a = v[k], b = v[(k + 1) % 3];
        for (int g : node_faces_[a]) {
          if (seen.count(g)) continue;
          const Tri& w = faces_[g].v;
          if (w[0] == b || w[1] == b || w[2] == b) {
            seen.insert(g);
            out.push_back(g);
          }
        }
      }
    }
    return out;
  }

  // The live tetrahedron on the meshed side of front face f, or -1 (an input face).
  int tet_behind(int f) const {
    const Tri& v = faces_[f].v;
    for (int c : node_tets_[v[0]]) {
      const Tet& t = tets_[c];
      int hits = 0;
      for (int k : t) hits += (k == v[1] || k == v[2]);
      if (hits == 2) return c;
    }
    return -1;
  }

  // A tetrahedron whose four faces are all on the front floats inside the pocket around it
  // (its neighbours were removed): the pocket's faces found by edges would miss it and the fill
  // would cover it. It goes too (repeated: a removal can free a neighbour).
  void remove_islands(std::vector<int>& touched) {
    for (std::size_t i = 0; i < touched.size(); ++i) {
      const int k = touched[i];
      for (std::size_t j = 0; j < node_tets_[k].size();) {
        const int c = node_tets_[k][j];
        const Tet t = tets_[c];
        int open = 0;
        for (const auto& lf : kOutFace) open += find_face(t[lf[0]], t[lf[1]], t[lf[2]]) >= 0;
        if (open < 4) {
          ++j;
          continue;
        }
        remove_tet(c);  // erases c from node_tets_[k]
        for (int v : t) touched.push_back(v);
      }
    }
  }

  // Does the cone (v, p) hold a front node other than its own (a piece of front not joined to
  // the pocket by edges, inside it)? Then the fill would overlap it.
  int cone_holds_node(const Tri& v, const Vec3& p) {
    const Vec3 lo = x_[v[0]].cwiseMin(x_[v[1]]).cwiseMin(x_[v[2]]).cwiseMin(p);
    const Vec3 hi = x_[v[0]].cwiseMax(x_[v[1]]).cwiseMax(x_[v[2]]).cwiseMax(p);
    near_.clear();
    node_tree_.query(lo, hi, near_);
    for (int n : near_)
      if (n != v[0] && n != v[1] && n != v[2] && in_closed_tet(x_[v[0]], x_[v[1]], x_[v[2]], p, x_[n])) return n;
    return -1;
  }

  // The first front face (other than f) that the cone (pocket face f, p) crosses, or -1.
  // Exact tests on its three side faces, with p staged as a node for them.
  int cone_crosses_front(int f, const Vec3& p) {
    const Tri v = faces_[f].v;
    const Vec3 lo = x_[v[0]].cwiseMin(x_[v[1]]).cwiseMin(x_[v[2]]).cwiseMin(p);
    const Vec3 hi = x_[v[0]].cwiseMax(x_[v[1]]).cwiseMax(x_[v[2]]).cwiseMax(p);
    near_.clear();
    face_tree_.query(lo, hi, near_);
    x_.push_back(p);
    const int P = static_cast<int>(x_.size()) - 1;
    const int sides[3][3] = {{v[0], v[1], P}, {v[1], v[2], P}, {v[2], v[0], P}};
    int hit = -1;
    for (std::size_t i = 0; i < near_.size() && hit < 0; ++i) {
      const int g = near_[i];
      if (g == f) continue;
      for (const auto& sd : sides)
        if (triangles_conflict(faces_[g].v.data(), sd, x_)) {
          hit = g;
          break;
        }
    }
    x_.pop_back();
    return hit;
  }

  // Is the triangle (either orientation) one of the input surface's?
  bool is_input_face(const Tri& v) const { return boundary_face_.count(face_key(v[0], v[1], v[2])) > 0; }

  bool on_boundary_face(int c) const {
    const Tet& t = tets_[c];
    for (const auto& lf : kOutFace)
      if (is_input_face({t[lf[0]], t[lf[1]], t[lf[2]]})) return true;
    return false;
  }

  // Interior nodes left with no tet are inside a cavity now: drop them.
  void drop_orphans(const std::vector<int>& touched) {
    for (int k : touched)
      if (k >= n_fixed_ && alive_node_[k] && node_tets_[k].empty()) {
        alive_node_[k] = 0;
        all_tree_.remove(k);
        node_tree_.remove(k);
        --live_nodes_;
      }
  }

  [[noreturn]] void fail(int fid, const Vec3& m, double h, int count, const std::string& what = "") {
    // Why the last face failed: try it once more at the last level, counting the refusals.
    rejects_.fill(0);
    cand_count_ = 0;
    faces_[fid].level = kLevels - 1;
#ifdef ADVFRONT_PARANOID
    explain_ = true;
    fprintf(stderr, "stuck face %d: %d %d %d\n", fid, faces_[fid].v[0], faces_[fid].v[1], faces_[fid].v[2]);
    for (int k : faces_[fid].v) fprintf(stderr, "  node %d at %.6f %.6f %.6f\n", k, x_[k].x(), x_[k].y(), x_[k].z());
#endif
    std::ostringstream why;
    if (!what.empty()) {
      why << "; " << what;
    } else {
      const bool closed = try_face(fid);
      why << (closed ? "; (it closes on a last try)" : "") << "; the last face had " << cand_count_
          << " candidates, refused as:";
      for (int k = 0; k < 7; ++k)
        if (rejects_[k]) why << " " << kRejectNames[k] << " " << rejects_[k];
    }
    // Nearest boundary tag: the input triangle with the nearest centroid (a report, not a test).
    int tag = 0;
    double best = std::numeric_limits<double>::infinity();
    for (Index t = 0; t < surface_.tris.rows(); ++t) {
      const Vec3 c = (x_[surface_.tris(t, 0)] + x_[surface_.tris(t, 1)] + x_[surface_.tris(t, 2)]) / 3.0;
      if ((c - m).squaredNorm() < best) {
        best = (c - m).squaredNorm();
        tag = surface_.tags[t];
      }
    }
    std::string written;
    if (!opt_.debug_path.empty()) {
      const double R = 4 * h * (1 + count);
      std::vector<std::array<int, 3>> tris;
      std::vector<std::array<int, 4>> tets;
      near_.clear();
      face_tree_.query(m - Vec3::Constant(R), m + Vec3::Constant(R), near_);
      for (int g : near_)
        if (faces_[g].alive) tris.push_back(faces_[g].v);
      for (int t = 0; t < static_cast<int>(tets_.size()); ++t)
        if (alive_tet_[t] && ((x_[tets_[t][0]] - m).norm() < R)) tets.push_back(tets_[t]);
      try {
        write_debug_vtk(opt_.debug_path, x_, tris, tets);
        written = "; the neighbourhood (front faces and tetrahedra) is in " + opt_.debug_path;
      } catch (const std::exception&) {
        written = "; could not write " + opt_.debug_path;
      }
    }
    DEL_FAIL(compute, "advancing front failed to close a cavity at (" << m.x() << ", " << m.y() << ", " << m.z()
                                                                      << "), nearest boundary tag " << tag << ", after "
                                                                      << recoveries_ << " recoveries (" << count
                                                                      << " at this place)" << why.str() << written);
  }

  const SizeField& size_;
  const FrontOptions& opt_;
  const Log& log_;
  const Surface& surface_;
  Box3 bbox_;
  int n_fixed_ = 0;
  long live_nodes_ = 0;
  std::vector<Vec3> x_;
  std::vector<char> alive_node_;
  std::vector<std::vector<int>> node_faces_, node_tets_;
  std::vector<Tet> tets_;
  std::vector<char> alive_tet_;
  std::vector<Face> faces_;
  std::vector<int> free_faces_;  // ids of closed faces, for new_face() while recycle_
  bool recycle_ = false;
  long faces_made_ = 0;
  std::unordered_set<std::uint64_t> boundary_face_;  // keys of the input triangles
  BallOctree face_tree_, node_tree_, all_tree_;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<>> queue_;
  std::vector<RecoverySite> sites_;
  std::vector<int> near_;
  std::vector<long> node_stamp_, face_stamp_;  // valid(): nodes / faces seen in this call have stamp_
  long stamp_ = 0;
  struct Cand {
    double score;
    int node;  // -1: the new point `p`
    Vec3 p;
  };
  std::vector<Cand> cand_;
  long max_recoveries_ = 0;  // opt_.max_recoveries, raised by each refront
  int refronts_ = 0;
  long attempts_ = 0, recoveries_ = 0, tets_removed_ = 0, pockets_filled_ = 0, pocket_tets_ = 0;
  std::array<long, 7> rejects_{};
  std::vector<std::array<int, 2>> closers_;  // try_face's scratch list
  long cand_count_ = 0;
  bool explain_ = false;
};

}  // namespace

TetMesh advance_front(const Surface& s, const SizeField& size, const FrontOptions& opt, const Log& log,
                      FrontStats* stats) {
  Mesher m(s, size, opt, log);
  return m.run(stats);
}

void write_debug_vtk(const std::string& path, const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& tris,
                     const std::vector<std::array<int, 4>>& tets) {
  // Only the nodes the cells use, renumbered.
  std::vector<int> map(x.size(), -1), used;
  auto use = [&](int k) {
    if (map[k] < 0) {
      map[k] = static_cast<int>(used.size());
      used.push_back(k);
    }
    return map[k];
  };
  for (const auto& t : tris)
    for (int k : t) use(k);
  for (const auto& t : tets)
    for (int k : t) use(k);
  std::ofstream out(path);
  DEL_REQUIRE(out, "cannot write debug file '" << path << "'");
  out << "# vtk DataFile Version 3.0\nadvfront failure neighbourhood (cell_data kind: 0 front face, 1 tet)\nASCII\n"
      << "DATASET UNSTRUCTURED_GRID\nPOINTS " << used.size() << " double\n"
      << std::setprecision(17);
  for (int k : used) out << x[k].x() << " " << x[k].y() << " " << x[k].z() << "\n";
  const std::size_t nc = tris.size() + tets.size();
  out << "CELLS " << nc << " " << 4 * tris.size() + 5 * tets.size() << "\n";
  for (const auto& t : tris) out << "3 " << map[t[0]] << " " << map[t[1]] << " " << map[t[2]] << "\n";
  for (const auto& t : tets) out << "4 " << map[t[0]] << " " << map[t[1]] << " " << map[t[2]] << " " << map[t[3]] << "\n";
  out << "CELL_TYPES " << nc << "\n";
  for (std::size_t i = 0; i < tris.size(); ++i) out << "5\n";
  for (std::size_t i = 0; i < tets.size(); ++i) out << "10\n";
  out << "CELL_DATA " << nc << "\nSCALARS kind int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < tris.size(); ++i) out << "0\n";
  for (std::size_t i = 0; i < tets.size(); ++i) out << "1\n";
}

}  // namespace del::advfront
