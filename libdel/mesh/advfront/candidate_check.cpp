#include "libdel/mesh/advfront/candidate_check.hpp"

#include <sstream>

#include "libdel/mesh/advfront/predicates.hpp"

namespace del::advfront {

const char* reject_name(Reject why) {
  switch (why) {
    case Reject::not_positive:
      return "not positive";
    case Reject::face_behind:
      return "face behind";
    case Reject::point_near_face:
      return "new point near a face";
    case Reject::edge_crosses_front:
      return "edge crosses front";
    case Reject::front_crosses_face:
      return "front crosses face";
    case Reject::point_near_node:
      return "new point near a node";
    case Reject::node_inside:
      return "node inside";
  }
  return "?";
}

CandidateCheck::TetPlanes CandidateCheck::planes_of(const Tet& t) const {
  const auto& x = front_.x();
  TetPlanes p;
  for (int f = 0; f < 4; ++f) {
    for (int k = 0; k < 3; ++k) p.v[f][k] = t[kOutFace[f][k]];
    p.a[f] = x[p.v[f][0]];
    p.n[f] = (x[p.v[f][1]] - p.a[f]).cross(x[p.v[f][2]] - p.a[f]);
  }
  return p;
}

// Cheap separating-plane filter: is triangle g strictly outside one face plane of the tet
// (vertices shared with that face count as on it)? Then the exact tests cannot find a conflict.
// The margin dwarfs the rounding error of the double determinants.
bool CandidateCheck::separated(const TetPlanes& p, const Tri& g, double eps) const {
  const auto& x = front_.x();
  for (int f = 0; f < 4; ++f) {
    bool all_out = true;
    for (int k = 0; k < 3 && all_out; ++k) {
      const int v = g[k];
      if (v == p.v[f][0] || v == p.v[f][1] || v == p.v[f][2]) continue;
      all_out = p.n[f].dot(x[v] - p.a[f]) > eps;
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
bool CandidateCheck::plane_separates(const Tet& t, const Tri& g) const {
  const auto& x = front_.x();
  const Vec3& a = x[g[0]];
  const Vec3 e1 = x[g[1]] - a, e2 = x[g[2]] - a;
  const Vec3 n = e1.cross(e2);
  const double scale = 1e-10 * e1.lpNorm<Eigen::Infinity>() * e2.lpNorm<Eigen::Infinity>();
  int side = 0;
  for (int k : t) {
    if (k == g[0] || k == g[1] || k == g[2]) continue;
    const Vec3 r = x[k] - a;
    const double s = n.dot(r), tol = scale * r.lpNorm<Eigen::Infinity>();
    const int sk = s > tol ? 1 : (s < -tol ? -1 : 0);
    if (sk == 0 || (side != 0 && sk != side)) return false;
    side = sk;
  }
  return side != 0;
}

std::optional<Reject> CandidateCheck::check(int fid, const Tet& t, bool new_point, double h, double clearance) {
  const auto& x = front_.x();
  const double clear2 = clearance * clearance * h * h;
  const int a = t[0], b = t[1], c = t[2], d = t[3];
  if (orient3d(x[a], x[b], x[c], x[d]) <= 0) return refuse(Reject::not_positive);
  Vec3 lo = x[a].cwiseMin(x[b]).cwiseMin(x[c]).cwiseMin(x[d]);
  Vec3 hi = x[a].cwiseMax(x[b]).cwiseMax(x[c]).cwiseMax(x[d]);
  const double L = (hi - lo).maxCoeff();
  const double eps = 1e-10 * L * L * L;
  // A new point also looks for faces and nodes within its clearance: the query box is the
  // tet's box joined with the cube of that clearance around the point (not the tet's box
  // widened by it all round, three times the volume for the same answers).
  const Vec3 pad = Vec3::Constant(1e-9 * L);
  if (new_point) {
    const Vec3 cl = Vec3::Constant(clearance * h);
    lo = lo.cwiseMin(x[d] - cl);
    hi = hi.cwiseMax(x[d] + cl);
  }
  const int new_face_v[3][3] = {{a, b, d}, {b, c, d}, {c, a, d}};
  const std::uint64_t new_key[3] = {face_key(a, b, d), face_key(b, c, d), face_key(c, a, d)};
  const TetPlanes planes = planes_of(t);
  // Conflict of the tet with front face g: the reason, or -1.
  auto conflict = [&](int g) -> int {
    const FrontFace& fg = front_.face(g);
    const Tri& gv = fg.v;
    // A front face that coincides with a side of the tet must face into it (it will close).
    bool coincide = false;
    const std::uint64_t key = face_key(gv[0], gv[1], gv[2]);
    for (int j = 0; j < 3; ++j) {
      const auto& nf = new_face_v[j];
      if (key != new_key[j]) continue;
      coincide = true;
      // nf is oriented outward of the tet; the front face must point into the tet, the
      // other way (else the tet would lie on the meshed side of it).
      if (same_orientation(gv, nf[0], nf[1], nf[2])) return static_cast<int>(Reject::face_behind);
    }
    if (coincide) return -1;
    // Keep a new point off the front faces nearby: a point too close makes slivers later. (A
    // face whose bounding ball is farther than the clearance cannot be that close.)
    if (new_point && (fg.centre - x[d]).norm() - fg.radius < clearance * h) {
      const Vec3 q = closest_point_on_triangle(x[d], x[gv[0]], x[gv[1]], x[gv[2]]);
      if ((q - x[d]).squaredNorm() < clear2) return static_cast<int>(Reject::point_near_face);
    }
    if (separated(planes, gv, eps) || plane_separates(t, gv)) return -1;
    for (int k = 0; k < 3; ++k)
      if (segment_triangle_conflict(t[k], d, gv[0], gv[1], gv[2], x))
        return static_cast<int>(Reject::edge_crosses_front);
    for (int k = 0; k < 3; ++k)
      for (const auto& nf : new_face_v)
        if (segment_triangle_conflict(gv[k], gv[(k + 1) % 3], nf[0], nf[1], nf[2], x)) {
          if (explain_) {
            std::ostringstream os;
            os << "tet " << a << " " << b << " " << c << " " << d << ": front edge " << gv[k] << "-" << gv[(k + 1) % 3]
               << " (face " << g << ": " << gv[0] << " " << gv[1] << " " << gv[2] << ") crosses new face " << nf[0]
               << " " << nf[1] << " " << nf[2];
            explanations_.push_back(os.str());
          }
          return static_cast<int>(Reject::front_crosses_face);
        }
    return -1;
  };
  // Most refusals come from the front faces at the tet's own vertices: test those first, which
  // spares the octree query for them (the query below would find them again: their balls hold
  // a vertex of the tet).
  const int n_faces = front_.n_face_ids();
  if (face_stamp_.size() < static_cast<std::size_t>(n_faces)) face_stamp_.resize(n_faces + n_faces / 2 + 16, 0);
  ++stamp_;
  const int registered = front_.n_registered_nodes();
  // (The faces are scattered in memory: ask for all of them before reading the first.)
  for (int k : t)
    if (k < registered)
      for (int g : front_.faces_at(k)) __builtin_prefetch(&front_.face(g));
  for (int k : t) {
    if (k >= registered) continue;  // a staged new point
    for (int g : front_.faces_at(k)) {
      if (g == fid || face_stamp_[g] == stamp_) continue;
      face_stamp_[g] = stamp_;
      if (const int why = conflict(g); why >= 0) return refuse(static_cast<Reject>(why));
    }
  }
  near_.clear();
  front_.face_tree().query(lo - pad, hi + pad, near_);
  for (int g : near_)
    if (g != fid && face_stamp_[g] != stamp_)
      if (const int why = conflict(g); why >= 0) return refuse(static_cast<Reject>(why));
  // The front nodes in the box are vertices of the front faces found above (a node's faces'
  // balls hold it), so no second query is needed: each vertex once, by a stamp.
  const Vec3 qlo = lo - pad, qhi = hi + pad;
  if (node_stamp_.size() < x.size()) node_stamp_.resize(x.size() + x.size() / 2 + 16, 0);
  ++stamp_;
  for (int g : near_)
    for (int n : front_.face(g).v) {
      if (node_stamp_[n] == stamp_) continue;
      node_stamp_[n] = stamp_;
      if (n == a || n == b || n == c || n == d) continue;
      const Vec3& p = x[n];
      if (p.x() < qlo.x() || p.x() > qhi.x() || p.y() < qlo.y() || p.y() > qhi.y() || p.z() < qlo.z() ||
          p.z() > qhi.z())
        continue;
      if (new_point && (p - x[d]).squaredNorm() < clear2) return refuse(Reject::point_near_node);
      if (in_closed_tet(x[a], x[b], x[c], x[d], p)) return refuse(Reject::node_inside);
    }
  return std::nullopt;
}

}  // namespace del::advfront
