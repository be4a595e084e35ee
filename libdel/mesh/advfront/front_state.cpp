#include "libdel/mesh/advfront/front_state.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/front.hpp"
#include "libdel/mesh/advfront/predicates.hpp"

namespace del::advfront {
namespace {

Box3 make_box(const Surface& s) {
  Box3 b{s.nodes.colwise().minCoeff().transpose(), s.nodes.colwise().maxCoeff().transpose()};
  const Vec3 pad = 0.01 * (b.hi - b.lo) + Vec3::Constant(1e-9);
  return {b.lo - pad, b.hi + pad};
}

}  // namespace

FrontState::FrontState(const Surface& s, double growth, bool paranoid, std::string debug_path)
    : surface_(s),
      growth_(growth),
      paranoid_(paranoid),
      debug_path_(std::move(debug_path)),
      bbox_(make_box(s)),
      face_tree_(bbox_),
      node_tree_(bbox_),
      all_tree_(bbox_) {
  n_fixed_ = static_cast<int>(s.nodes.rows());
  x_.reserve(n_fixed_ * 4);
  for (int i = 0; i < n_fixed_; ++i) add_node(s.nodes.row(i).transpose());
  // Front: every boundary face, reversed (the surface is outward, the front points inward).
  for (Index t = 0; t < s.tris.rows(); ++t) {
    new_face({s.tris(t, 0), s.tris(t, 2), s.tris(t, 1)});
    boundary_face_.insert(face_key(s.tris(t, 0), s.tris(t, 1), s.tris(t, 2)));
  }
}

int FrontState::add_node(const Vec3& p) {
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
// close (docs/notes/advfront.md: the front 27 % faster, the quality unchanged; coarser classes
// lost some of it).
std::uint64_t FrontState::order_key(double area, const Vec3& c) const {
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

void FrontState::push(int id) {
  const Tri& v = faces_[id].v;
  const double area = 0.5 * (x_[v[1]] - x_[v[0]]).cross(x_[v[2]] - x_[v[0]]).norm();
  queue_.push({faces_[id].level, order_key(area, (x_[v[0]] + x_[v[1]] + x_[v[2]]) / 3.0), id, faces_[id].gen});
}

int FrontState::new_face(const Tri& v) {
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
  // The front must never cross itself. A crossing needs a new face (nodes do not move here),
  // so testing each new face when it is made names the step that first breaks the front
  // (about twice the normal run time).
  if (paranoid_)
    if (const int g = crossing_face(id); g >= 0) fail_crossing(id, g);
  return id;
}

void FrontState::remove_face(int id) {
  FrontFace& f = faces_[id];
  f.alive = false;
  face_tree_.remove(id);
  for (int k = 0; k < 3; ++k) {
    auto& nf = node_faces_[f.v[k]];
    nf.erase(std::find(nf.begin(), nf.end(), id));
    if (nf.empty()) node_tree_.remove(f.v[k]);
  }
  free_faces_.push_back(id);
}

// From a's faces, a short list the checks have just read (a table of all front faces missed
// the cache at every lookup).
int FrontState::find_face(int a, int b, int c) const {
  for (int g : node_faces_[a]) {
    const Tri& v = faces_[g].v;
    if ((v[0] == b || v[1] == b || v[2] == b) && (v[0] == c || v[1] == c || v[2] == c)) return g;
  }
  return -1;
}

void FrontState::add_tet(const Tet& t, int from) {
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
        FrontFace& nf = faces_[g];
        nf.size_bound = (from_size + growth_ * (nf.centre - from_centre).norm()) * (1 + 1e-9);
      }
    }
  }
}

void FrontState::remove_tet(int id) {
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

std::vector<int> FrontState::pocket_of(int seed) const {
  DEL_CHECK(faces_[seed].alive, "internal error: pocket seeded from closed face " << seed);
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

int FrontState::tet_behind(int f) const {
  const Tri& v = faces_[f].v;
  for (int c : node_tets_[v[0]]) {
    const Tet& t = tets_[c];
    int hits = 0;
    for (int k : t) hits += (k == v[1] || k == v[2]);
    if (hits == 2) return c;
  }
  return -1;
}

// The pocket's faces found by edges would miss such a tetrahedron and the fill would cover it.
void FrontState::remove_islands(std::vector<int>& touched) {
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

void FrontState::drop_orphans(const std::vector<int>& touched) {
  for (int k : touched)
    if (k >= n_fixed_ && alive_node_[k] && node_tets_[k].empty()) {
      alive_node_[k] = 0;
      all_tree_.remove(k);
      node_tree_.remove(k);
      --live_nodes_;
    }
}

int FrontState::crossing_face(int id) const {
  const Tri& v = faces_[id].v;
  std::vector<int> nf;
  face_tree_.query(x_[v[0]].cwiseMin(x_[v[1]]).cwiseMin(x_[v[2]]), x_[v[0]].cwiseMax(x_[v[1]]).cwiseMax(x_[v[2]]), nf);
  for (int g : nf)
    if (g != id && triangles_conflict(faces_[g].v.data(), v.data(), x_)) return g;
  return -1;
}

int FrontState::nearest_tag(const Vec3& m) const {
  int tag = 0;
  double best = std::numeric_limits<double>::infinity();
  for (Index t = 0; t < surface_.tris.rows(); ++t) {
    const Vec3 c = (x_[surface_.tris(t, 0)] + x_[surface_.tris(t, 1)] + x_[surface_.tris(t, 2)]) / 3.0;
    if ((c - m).squaredNorm() < best) {
      best = (c - m).squaredNorm();
      tag = surface_.tags[t];
    }
  }
  return tag;
}

std::string FrontState::write_neighbourhood(const std::string& path, const Vec3& m, double R) const {
  if (path.empty()) return "";
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<int, 4>> tets;
  std::vector<int> near;
  face_tree_.query(m - Vec3::Constant(R), m + Vec3::Constant(R), near);
  for (int g : near)
    if (faces_[g].alive) tris.push_back(faces_[g].v);
  for (int t = 0; t < static_cast<int>(tets_.size()); ++t)
    if (alive_tet_[t] && ((x_[tets_[t][0]] - m).norm() < R)) tets.push_back(tets_[t]);
  try {
    write_debug_vtk(path, x_, tris, tets);
    return "; the neighbourhood (front faces and tetrahedra) is in " + path;
  } catch (const std::exception&) {
    return "; could not write " + path;
  }
}

void FrontState::fail_crossing(int id, int g) const {
  const Tri& v = faces_[id].v;
  const Tri& w = faces_[g].v;
  const Vec3 m = (x_[v[0]] + x_[v[1]] + x_[v[2]]) / 3.0;
  const double h = (x_[v[1]] - x_[v[0]]).norm();
  DEL_FAIL(compute, "internal error: the advancing front crosses itself (--paranoid): new front face "
                        << id << " (" << v[0] << " " << v[1] << " " << v[2] << ") crosses front face " << g << " ("
                        << w[0] << " " << w[1] << " " << w[2] << ") at (" << m.x() << ", " << m.y() << ", " << m.z()
                        << "), nearest boundary tag " << nearest_tag(m) << ", after " << tets_.size() << " tets"
                        << write_neighbourhood(debug_path_, m, 4 * h));
}

}  // namespace del::advfront
