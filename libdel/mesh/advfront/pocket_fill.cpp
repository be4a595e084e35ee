#include "libdel/mesh/advfront/pocket_fill.hpp"

#include <algorithm>

#include "libdel/mesh/advfront/predicates.hpp"
#include "libdel/mesh/advfront/star_fill.hpp"

namespace del::advfront {

// Flat cones are refused while the rounds last: a flat cone is a sliver no later pass can
// remove when its face is an input triangle. The mean ratio a cone needs in the first, middle
// and last third of the rounds.
constexpr double kConeQualityEarly = 0.15, kConeQualityMiddle = 0.04, kConeQualityLate = 0.0;

std::optional<StuckPocket> PocketFill::run() {
  FrontState& fr = front_;
  const auto& x = fr.x();
  long removals = 0;
  // Past this many removals a pocket that p sees whole is filled even with flat cones or
  // removable faces left.
  const long max_removals = 200 + 20 * static_cast<long>(fr.n_fixed());
  // Faces never come back to life and new ones are appended: the first live face is found
  // from where the last search stopped (a scan from 0 per pocket was quadratic).
  int cursor = 0;
  for (;;) {
    int seed = -1;
    for (int f = cursor; f < fr.n_face_ids() && seed < 0; ++f)
      if (fr.face(f).alive) seed = f;
    cursor = std::max(cursor, seed);
    if (seed < 0) break;
    std::vector<int> pocket = fr.pocket_of(seed);
    std::vector<Tri> tris;
    bool done = false;
    for (int round = 0; round < kMaxPocketRounds && !done; ++round) {
      tris.clear();
      for (int f : pocket) tris.push_back(fr.face(f).v);
      const Vec3 p = view_point(x, tris);
      // The cones must be positive (exact) and, while the budget lasts, not flat.
      const double q_need = round < kMaxPocketRounds / 3
                                ? kConeQualityEarly
                                : (round < 2 * kMaxPocketRounds / 3 ? kConeQualityMiddle : kConeQualityLate);
      std::vector<int> bad, enclosed, crossing;
      bool bad_boundary = false, all_visible = true;
      for (int f : pocket) {
        const Tri& v = fr.face(f).v;
        const bool sees = orient3d(x[v[0]], x[v[1]], x[v[2]], p) > 0;
        all_visible = all_visible && sees;
        if (sees && mean_ratio(x[v[0]], x[v[1]], x[v[2]], p) >= q_need) {
          const int inside = cone_holds_node(v, p);
          if (inside < 0) continue;
          enclosed.push_back(inside);
        }
        if (fr.is_input_face(v))
          bad_boundary = true;
        else
          bad.push_back(f);
      }
      // p sees the whole pocket and no node is in a cone, so the cones fill it, unless a
      // piece of front lies across it with all its nodes on the pocket (a tet touching it at
      // its corners): no node test sees that, only the faces' own crossing tests.
      bool cones_cross = false;  // then no fill, even past the removal budget
      if (all_visible && enclosed.empty() && ((bad.empty() && !bad_boundary) || removals > max_removals))
        for (int f : pocket)
          if (const int g = cone_crosses_front(f, p); g >= 0) {
            cones_cross = true;
            if (std::find(pocket.begin(), pocket.end(), g) == pocket.end() && !fr.is_input_face(fr.face(g).v)) {
              crossing.push_back(g);
            } else if (fr.is_input_face(fr.face(f).v)) {
              bad_boundary = true;
            } else {
              bad.push_back(f);
            }
          }
      if (all_visible && !cones_cross &&
          ((bad.empty() && !bad_boundary) || (removals > max_removals && enclosed.empty()))) {
        const int id = fr.add_node(p);
        for (int f : pocket) {
          const Tri v = fr.face(f).v;
          fr.add_tet({v[0], v[1], v[2], id});
        }
        ++stats_.filled;
        stats_.tets += static_cast<long>(pocket.size());
        done = true;
        break;
      }
      if (removals > max_removals) break;
      // An input face in the way cannot go: grow the pocket at all its other faces instead,
      // which moves the view point.
      if (bad.empty() && crossing.empty())
        for (int f : pocket)
          if (!fr.is_input_face(fr.face(f).v)) bad.push_back(f);
      std::vector<int> touched;
      int keep = -1;
      const int first_new = fr.n_face_ids();
      // Front pieces inside the pocket: their tetrahedra go, so they join it.
      for (int n : enclosed)
        while (!fr.tets_at(n).empty()) {
          const int c = fr.tets_at(n).back();
          for (int k : fr.tet(c)) touched.push_back(k);
          const int before = fr.n_face_ids();
          fr.remove_tet(c);
          ++removals;
          if (fr.n_face_ids() > before) keep = before;
        }
      // A piece of front across the pocket: the tetrahedra behind its faces go, a few at each
      // round, until nothing crosses the cones (an input face in the way is handled above: the
      // pocket grows at the face whose cone meets it).
      for (int g : crossing) {
        if (!fr.face(g).alive) continue;
        const int c = fr.tet_behind(g);
        if (c < 0) continue;
        for (int k : fr.tet(c)) touched.push_back(k);
        fr.remove_tet(c);
        ++removals;
      }
      for (int f : bad) {
        if (!fr.face(f).alive) continue;
        const int c = fr.tet_behind(f);
        if (c < 0) continue;
        for (int k : fr.tet(c)) touched.push_back(k);
        const int before = fr.n_face_ids();
        fr.remove_tet(c);
        ++removals;
        if (fr.n_face_ids() > before) keep = before;
      }
      fr.remove_islands(touched);
      fr.drop_orphans(touched);
      // The seed of the grown pocket must be alive: a later removal or an island can close
      // the face it was, and a pocket grown from a dead face covers meshed space (its cone
      // opens a face instead of closing one; the front then crosses itself).
      if (keep >= 0 && !fr.face(keep).alive) {
        keep = -1;
        for (int f = first_new; f < fr.n_face_ids() && keep < 0; ++f)
          if (fr.face(f).alive) keep = f;
      }
      if (keep < 0)
        for (int f : pocket)
          if (fr.face(f).alive) keep = f;
      if (keep < 0) break;
      pocket = fr.pocket_of(keep);
    }
    if (!done) return StuckPocket{std::move(pocket), std::move(tris)};
  }
  fr.clear_queue();  // the fill does not use the queue
  return std::nullopt;
}

int PocketFill::cone_holds_node(const Tri& v, const Vec3& p) {
  const auto& x = front_.x();
  const Vec3 lo = x[v[0]].cwiseMin(x[v[1]]).cwiseMin(x[v[2]]).cwiseMin(p);
  const Vec3 hi = x[v[0]].cwiseMax(x[v[1]]).cwiseMax(x[v[2]]).cwiseMax(p);
  near_.clear();
  front_.node_tree().query(lo, hi, near_);
  for (int n : near_)
    if (n != v[0] && n != v[1] && n != v[2] && in_closed_tet(x[v[0]], x[v[1]], x[v[2]], p, x[n])) return n;
  return -1;
}

// Exact tests on the cone's three side faces, with p staged as a node for them.
int PocketFill::cone_crosses_front(int f, const Vec3& p) {
  const Tri v = front_.face(f).v;
  const auto& x = front_.x();
  const Vec3 lo = x[v[0]].cwiseMin(x[v[1]]).cwiseMin(x[v[2]]).cwiseMin(p);
  const Vec3 hi = x[v[0]].cwiseMax(x[v[1]]).cwiseMax(x[v[2]]).cwiseMax(p);
  near_.clear();
  front_.face_tree().query(lo, hi, near_);
  const int P = front_.stage_point(p);
  const int sides[3][3] = {{v[0], v[1], P}, {v[1], v[2], P}, {v[2], v[0], P}};
  int hit = -1;
  for (std::size_t i = 0; i < near_.size() && hit < 0; ++i) {
    const int g = near_[i];
    if (g == f) continue;
    for (const auto& sd : sides)
      if (triangles_conflict(front_.face(g).v.data(), sd, front_.x())) {
        hit = g;
        break;
      }
  }
  front_.unstage_point();
  return hit;
}

}  // namespace del::advfront
