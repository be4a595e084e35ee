#include "libdel/mesh/advfront/front.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/candidate_check.hpp"
#include "libdel/mesh/advfront/front_state.hpp"
#include "libdel/mesh/advfront/pocket_fill.hpp"
#include "libdel/mesh/advfront/predicates.hpp"
#include "libdel/mesh/advfront/star_fill.hpp"

namespace del::advfront {
namespace {

// Attempt levels of a face: quality threshold (mean ratio) and candidate search radius (in
// local sizes). A face that fails a level is put back behind the others and retried at the
// next; past the last it triggers recovery.
constexpr int kLevels = 4;
// Levels tried at once after the first fails (a face a little squeezed is common); further
// ones wait until the rest of the front has moved.
constexpr int kImmediateLevels = 1;
// Recoveries at one place before its stuck faces are parked for the star fill at the end
// (each recovery with a larger cavity and a larger perturbation; more rarely helps,
// docs/notes/advfront.md).
constexpr int kMaxSiteAttempts = 6;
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

// try_face's choice of apex.
// The local size h follows the face's mean edge e within these factors: a face much smaller
// or larger than the background size asks (a skin triangle next to a coarse wall) gets a tet
// shaped by its own edges, not a needle or a flat one.
constexpr double kSizeToEdgeMin = 0.6, kSizeToEdgeMax = 1.4;
// The ideal apex stands at the height that puts it one size h from the face's vertices, but
// at least sqrt(0.15) h (about 0.39 h) above a face whose vertices are that far from its
// centroid already: a large face still gets a tet with volume.
constexpr double kMinApexHeight2 = 0.15;
// Where a cavity was recovered the ideal point moves by this many sizes per recovery there,
// at most kJitterMaxSteps times (a deterministic method grows the same stuck layers again
// otherwise); each refront draws the directions anew (salt step).
constexpr double kJitterStep = 0.06;
constexpr int kJitterMaxSteps = 6;
constexpr int kRefrontSalt = 7;
// An existing node within half a size of the ideal point: no new point is placed beside it
// at the first level (it would make a short edge).
constexpr double kCrowdedRadius2 = 0.25;
// A candidate node that closes neighbouring front faces gains this much score per face it
// closes, when its own quality is above the same figure: closing keeps the front from folding
// over itself (the usual cause of cavities that cannot be closed).
constexpr double kCloseBonus = 0.15;
// New points: the ideal one first, lower ones at later levels (a face squeezed by a nearby
// front needs a flatter tet), as fractions of the ideal height; index = level.
constexpr double kNewPointHeight[kLevels] = {1.0, 0.65, 0.4, 0.25};
// A new point's score is its quality times this (an existing node of the same quality wins:
// fewer nodes, fewer short edges), less this much per step lower.
constexpr double kNewPointWeight = 0.9, kLowerPointPenalty = 0.01;
// From this level on, a squeezed cavity also tries points towards the middle of the nodes
// that can be seen, at these fractions of the way, scored at this weight.
constexpr int kTowardsVisibleLevel = 2;
constexpr double kTowardsVisible[2] = {0.5, 0.3};
constexpr double kTowardsVisibleWeight = 0.5;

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

// The policy of the front: which face next, which apex, when to recover, park, fill and
// refront. The containers are FrontState's, the checks CandidateCheck's, the fill PocketFill's.
class Mesher {
 public:
  Mesher(const Surface& s, const SizeField& size, const FrontOptions& opt, const Log& log)
      : size_(size),
        opt_(opt),
        log_(log),
        front_(s, size.growth(), opt.paranoid, opt.debug_path),
        check_(front_),
        fill_(front_) {
    // The pipeline keeps max_nodes below the packing limit of face_key: more is a caller's bug.
    DEL_CHECK(opt.max_nodes < (1L << 21),
              "internal error: max_nodes " << opt.max_nodes << " is above the mesher's limit of 2^21");
  }

  TetMesh run(FrontStats* stats) {
    Timer timer;
    max_recoveries_ = opt_.max_recoveries;
    // A pocket that cannot be made star-shaped goes back to the front; the front and the
    // fill then run again, a bounded number of times.
    for (int round = 0;; ++round) {
      advance();
      const std::optional<StuckPocket> stuck = fill_.run();
      if (!stuck) break;
      if (round + 1 < kMaxRefronts) {
        refront(stuck->faces);
        continue;
      }
      fail_pocket(*stuck);
    }
    const auto& x = front_.x();
    TetMesh out;
    std::vector<int> map(x.size(), -1);
    for (int i = 0; i < static_cast<int>(x.size()); ++i)
      if (front_.node_alive(i)) {
        map[i] = static_cast<int>(out.nodes.size());
        out.nodes.push_back(x[i]);
      }
    for (int t = 0; t < front_.n_tet_ids(); ++t)
      if (front_.tet_alive(t)) {
        const Tet& c = front_.tet(t);
        out.tets.push_back({map[c[0]], map[c[1]], map[c[2]], map[c[3]]});
      }
    out.n_boundary_nodes = front_.n_fixed();
    if (stats) {
      stats->recoveries = recoveries_;
      stats->tets_removed = front_.tets_removed();
      stats->face_attempts = attempts_;
      stats->pockets_filled = fill_.stats().filled;
      stats->pocket_tets = fill_.stats().tets;
      stats->refronts = refronts_;
      stats->seconds = timer.seconds();
    }
    return out;
  }

 private:
  // The advancing front proper: faces from the queue, smallest first (by classes of area, see
  // FrontState::order_key), until it is empty.
  void advance() {
    // Face ids are used again only here: the pocket fill relies on new faces being appended.
    front_.set_recycle(true);
    advance_queue();
    front_.set_recycle(false);
  }
  void advance_queue() {
    while (!front_.queue_empty()) {
      const QueueEntry e = front_.pop();
      FrontFace& f = front_.face(e.id);
      if (!f.alive || f.level != e.level || f.gen != e.gen) continue;  // stale entry
      ++attempts_;
      DEL_CHECK(attempts_ < 40 * front_.faces_made() + 1000000,
                "advancing front made no progress after " << attempts_ << " face attempts");
      if (try_face(e.id)) continue;
      if (f.level < kImmediateLevels) {
        ++f.level;
        if (try_face(e.id)) continue;
      }
      if (f.level + 1 < kLevels) {
        ++f.level;
        front_.push(e.id);
      } else {
        recover(e.id);  // or parks the face for the pocket fill
      }
    }
  }

  bool try_face(int fid) {
    const auto& x = front_.x();
    const Tri v = front_.face(fid).v;
    const int level = front_.face(fid).level;
    // Copies: staging a new point below may reallocate x.
    const Vec3 A = x[v[0]], B = x[v[1]], C = x[v[2]];
    const Vec3 m = (A + B + C) / 3.0;
    const Vec3 n = (B - A).cross(C - A).normalized();
    const double e = ((B - A).norm() + (C - B).norm() + (A - C).norm()) / 3.0;
    // Where a cavity was recovered, the same boundary would grow the same stuck layers again
    // (the method is deterministic): perturb the ideal point there, more at each new attempt.
    int perturb = 0;
    for (const auto& site : sites_)
      if ((site.centre - m).squaredNorm() < site.reach * site.reach) perturb = std::max(perturb, site.count + 1);
    FrontFace& face = front_.face(fid);
    if (face.size < 0) face.size = size_(m, face.size_bound);
    const double h = std::clamp(face.size, kSizeToEdgeMin * e, kSizeToEdgeMax * e);
    const double r2 = ((A - m).squaredNorm() + (B - m).squaredNorm() + (C - m).squaredNorm()) / 3.0;
    const double height = std::sqrt(std::max(h * h - r2, kMinApexHeight2 * h * h));

    Vec3 ideal = m + height * n;
    if (perturb)
      ideal += kJitterStep * std::min(perturb, kJitterMaxSteps) * h *
               jitter_direction(v, perturb + kRefrontSalt * refronts_);
    const double R = kLevelRadius[level] * h;
    const double qmin = kLevelQuality[level];

    std::vector<Cand>& cand = cand_;
    cand.clear();
    near_.clear();
    front_.node_tree().query(ideal - Vec3::Constant(R), ideal + Vec3::Constant(R), near_);
    // The front faces on each edge of this one, as (edge, third vertex): an apex that is such
    // a third vertex closes that face. Read from the faces at the vertices (which the checks
    // read next anyway), not looked up in the face table per candidate (a cache miss each).
    std::vector<std::array<int, 2>>& closers = closers_;
    closers.clear();
    for (int e = 0; e < 3; ++e) {
      const int p = v[e], q = v[(e + 1) % 3];
      for (int g : front_.faces_at(p)) {
        if (g == fid) continue;
        int third = -1;
        bool has_q = false;
        for (int w : front_.face(g).v) {
          if (w == q)
            has_q = true;
          else if (w != p)
            third = w;
        }
        if (has_q && third >= 0) closers.push_back({e, third});
      }
    }
    const int n_fixed = front_.n_fixed();
    bool crowded = false;         // an existing node near the ideal point: do not add one beside it
    Vec3 visible = Vec3::Zero();  // centre of the candidate nodes
    int n_visible = 0;
    for (int k : near_) {
      if (k == v[0] || k == v[1] || k == v[2]) continue;
      const double d2 = (x[k] - ideal).squaredNorm();
      if (d2 > R * R) continue;
      if (d2 < kCrowdedRadius2 * h * h) crowded = true;
      const double q = mean_ratio(A, B, C, x[k]);
      if (q < qmin) continue;
      if (k < n_fixed && v[0] < n_fixed && v[1] < n_fixed && v[2] < n_fixed && q < kBoundaryTetFloor) continue;
      int closes = 0;
      for (int e = 0; e < 3; ++e)
        closes += std::any_of(closers.begin(), closers.end(),
                              [&](const std::array<int, 2>& c) { return c[0] == e && c[1] == k; });
      cand.push_back({q + (q > kCloseBonus ? kCloseBonus * closes : 0.0), k, x[k]});
      visible += x[k];
      ++n_visible;
    }
    if ((!crowded || level > 0) && front_.live_nodes() < opt_.max_nodes) {
      for (int s = 0; s <= level; ++s) {
        const Vec3 p = m + kNewPointHeight[s] * (ideal - m);
        const double q = mean_ratio(A, B, C, p);
        if (q >= qmin) cand.push_back({kNewPointWeight * q - kLowerPointPenalty * s, -1, p});
      }
      if (level >= kTowardsVisibleLevel && n_visible > 0) {
        const Vec3 mid = visible / n_visible;
        for (double w : kTowardsVisible) {
          const Vec3 p = m + w * (mid - m);
          const double q = mean_ratio(A, B, C, p);
          if (q >= qmin) cand.push_back({kTowardsVisibleWeight * q, -1, p});
        }
      }
    }
    cand_count_ = static_cast<long>(cand.size());
    std::stable_sort(cand.begin(), cand.end(), [](const Cand& p, const Cand& q) {
      return p.score > q.score || (p.score == q.score && p.node > q.node);
    });
    const double clearance = kLevelClearance[level];
    for (const Cand& c : cand) {
      if (c.node >= 0) {
        const Tet t{v[0], v[1], v[2], c.node};
        if (check_.accepts(fid, t, false, h, clearance)) {
          front_.add_tet(t, fid);
          return true;
        }
      } else {
        // Stage the point as node x.size() without registering it anywhere yet.
        const int d = front_.stage_point(c.p);
        const bool ok = check_.accepts(fid, {v[0], v[1], v[2], d}, true, h, clearance);
        front_.unstage_point();
        if (ok) {
          const int id = front_.add_node(c.p);
          front_.add_tet({v[0], v[1], v[2], id}, fid);
          return true;
        }
      }
    }
    return false;
  }

  void recover(int fid) {
    const auto& x = front_.x();
    const Tri v = front_.face(fid).v;
    const unsigned gen = front_.face(fid).gen;
    const Vec3 m = (x[v[0]] + x[v[1]] + x[v[2]]) / 3.0;
    const double e = ((x[v[1]] - x[v[0]]).norm() + (x[v[2]] - x[v[1]]).norm() + (x[v[0]] - x[v[2]]).norm()) / 3.0;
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
      front_.all_tree().query(m - Vec3::Constant(R), m + Vec3::Constant(R), near_);
      for (int k : near_) {
        if ((x[k] - m).norm() > R) continue;
        for (int t : front_.tets_at(k)) removed.push_back(t);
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
      for (int k = 0; k < 4; ++k) touched.push_back(front_.tet(t)[k]);
      front_.remove_tet(t);
    }
    front_.drop_orphans(touched);
    // Every front face of the cavity starts again at the first level.
    near_.clear();
    front_.face_tree().query(m - Vec3::Constant(R + 2 * h), m + Vec3::Constant(R + 2 * h), near_);
    for (int g : near_)
      if (front_.face(g).alive && front_.face(g).level > 0) {
        front_.face(g).level = 0;
        front_.push(g);
      }
    if (front_.face(fid).alive && front_.face(fid).gen == gen) {
      front_.face(fid).level = 0;
      front_.push(fid);
    }
  }

  // A pocket the star fill could not handle (typically long, or folded around a front piece)
  // goes back to the front: the faces it has grown to are queued at the first level, with
  // another perturbation of the ideal points there and a fresh allowance of recoveries (the
  // sites in it may recover again). The rest of the parked faces wait for the next fill.
  void refront(const std::vector<int>& pocket) {
    const auto& x = front_.x();
    ++refronts_;
    front_.clear_queue();
    std::vector<int> live;
    for (int f : pocket)
      if (front_.face(f).alive) live.push_back(f);
    if (live.empty()) return;
    const std::vector<int> faces = front_.pocket_of(live.front());
    Vec3 lo = x[front_.face(faces.front()).v[0]], hi = lo;
    for (int f : faces)
      for (int k : front_.face(f).v) {
        lo = lo.cwiseMin(x[k]);
        hi = hi.cwiseMax(x[k]);
      }
    const Vec3 centre = 0.5 * (lo + hi);
    const double reach = 0.5 * (hi - lo).norm();
    for (auto& site : sites_)
      if ((site.centre - centre).norm() < reach + site.radius) site.count = std::min(site.count, kMaxSiteAttempts / 2);
    // Radius 0: the site only perturbs; the recoveries use the sites they make.
    sites_.push_back({centre, 0.0, kMaxSiteAttempts / 2, reach});
    max_recoveries_ = recoveries_ + kRefrontRecoveries;
    for (int f : faces) {
      front_.face(f).level = 0;
      front_.push(f);
    }
  }

  // The last pocket could not be made star-shaped and may not go back to the front: exit 1.
  [[noreturn]] void fail_pocket(const StuckPocket& stuck) {
    const auto& x = front_.x();
    int nb = 0, seen = 0;
    const Vec3 p = view_point(x, stuck.tris);
    for (const Tri& t : stuck.tris) {
      nb += static_cast<int>(front_.is_input_face(t));
      seen += orient3d(x[t[0]], x[t[1]], x[t[2]], p) > 0;
    }
    const Tri v0 = stuck.tris.front();
    const Vec3 m = (x[v0[0]] + x[v0[1]] + x[v0[2]]) / 3.0;
    fail(stuck.faces.front(), m, (x[v0[1]] - x[v0[0]]).norm(), kMaxPocketRounds,
         "a pocket of " + std::to_string(stuck.faces.size()) + " front faces (" + std::to_string(nb) +
             " of them input faces; " + std::to_string(seen) + " see the best point) could not be made star-shaped");
  }

  [[noreturn]] void fail(int fid, const Vec3& m, double h, int count, const std::string& what = "") {
    const auto& x = front_.x();
    // Why the last face failed: try it once more at the last level, counting the refusals.
    check_.reset_tally();
    cand_count_ = 0;
    front_.face(fid).level = kLevels - 1;
    std::ostringstream why;
    if (opt_.paranoid) {
      const Tri& v = front_.face(fid).v;
      why << "; stuck face " << fid << " (" << v[0] << " " << v[1] << " " << v[2] << ") at";
      for (int k : v) why << " (" << x[k].x() << ", " << x[k].y() << ", " << x[k].z() << ")";
      check_.set_explain(true);
    }
    if (!what.empty()) {
      why << "; " << what;
    } else {
      const bool closed = try_face(fid);
      why << (closed ? "; (it closes on a last try)" : "") << "; the last face had " << cand_count_
          << " candidates, refused as:";
      for (int k = 0; k < kRejectReasons; ++k)
        if (const long n = check_.tally()[k]) why << " " << reject_name(static_cast<Reject>(k)) << " " << n;
      for (const std::string& line : check_.explanations()) log_.note("  " + line);
    }
    const std::string written = front_.write_neighbourhood(opt_.debug_path, m, 4 * h * (1 + count));
    DEL_FAIL(compute, "advancing front failed to close a cavity at ("
                          << m.x() << ", " << m.y() << ", " << m.z() << "), nearest boundary tag "
                          << front_.nearest_tag(m) << ", after " << recoveries_ << " recoveries (" << count
                          << " at this place)" << why.str() << written);
  }

  struct Cand {
    double score;
    int node;  // -1: the new point `p`
    Vec3 p;
  };

  const SizeField& size_;
  const FrontOptions& opt_;
  const Log& log_;
  FrontState front_;
  CandidateCheck check_;
  PocketFill fill_;
  std::vector<RecoverySite> sites_;
  std::vector<int> near_;
  std::vector<Cand> cand_;
  std::vector<std::array<int, 2>> closers_;  // try_face's scratch list
  long max_recoveries_ = 0;                  // opt_.max_recoveries, raised by each refront
  int refronts_ = 0;
  long attempts_ = 0, recoveries_ = 0;
  long cand_count_ = 0;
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
  for (const auto& t : tets)
    out << "4 " << map[t[0]] << " " << map[t[1]] << " " << map[t[2]] << " " << map[t[3]] << "\n";
  out << "CELL_TYPES " << nc << "\n";
  for (std::size_t i = 0; i < tris.size(); ++i) out << "5\n";
  for (std::size_t i = 0; i < tets.size(); ++i) out << "10\n";
  out << "CELL_DATA " << nc << "\nSCALARS kind int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < tris.size(); ++i) out << "0\n";
  for (std::size_t i = 0; i < tets.size(); ++i) out << "1\n";
}

}  // namespace del::advfront
