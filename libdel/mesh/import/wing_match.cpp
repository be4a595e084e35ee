#include "libdel/mesh/import/wing_match.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <unordered_map>

#include "libdel/core/error.hpp"

namespace del::meshimport {
namespace {

constexpr int kWingTag = 1;  // docs/wings.md: face tag 1 is the wing

std::string xyz(const Vec3& p) {
  std::ostringstream os;
  os.precision(9);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

/// Uniform bucket grid over a point set, for nearest-point queries.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec3>& pts, const std::vector<int>& ids) : pts_(pts), ids_(ids) {
    lo_ = hi_ = pts[ids[0]];
    for (int i : ids) {
      lo_ = lo_.cwiseMin(pts[i]);
      hi_ = hi_.cwiseMax(pts[i]);
    }
    // n^(1/3) buckets along the longest side: a few points a bucket for points filling a
    // volume or lying on a surface (a wing, a flat wall) alike, and at most ~n^(1/3) rings to
    // search.
    const Vec3 ext = (hi_ - lo_).cwiseMax(1e-12 * ((hi_ - lo_).norm() + 1e-300));
    h_ = ext.maxCoeff() / std::max(1.0, std::cbrt(static_cast<double>(ids.size())));
    for (int i : ids) cells_[key(cell(pts[i]))].push_back(i);
    max_rings_ = static_cast<int>(std::ceil(ext.maxCoeff() / h_)) + 2;
    margin_ = 0.1 * ext.maxCoeff();
  }
  /// Nearest point id and its distance.
  [[nodiscard]] std::pair<int, double> nearest(const Vec3& p) const {
    int best = -1;
    double bd = 1e300;
    const bool inside = (p.array() >= lo_.array() - margin_).all() && (p.array() <= hi_.array() + margin_).all();
    if (!inside) return brute(p);  // far from every bucket (a wrong wing): a plain scan
    const auto c = cell(p);
    for (int r = 0; r <= max_rings_; ++r) {
      for (long i = c[0] - r; i <= c[0] + r; ++i)
        for (long j = c[1] - r; j <= c[1] + r; ++j)
          for (long k = c[2] - r; k <= c[2] + r; ++k) {
            if (std::max({std::labs(i - c[0]), std::labs(j - c[1]), std::labs(k - c[2])}) != r) continue;
            const auto it = cells_.find(key({i, j, k}));
            if (it == cells_.end()) continue;
            for (int q : it->second) {
              const double d = (pts_[q] - p).norm();
              if (d < bd) {
                bd = d;
                best = q;
              }
            }
          }
      // Every point outside ring r is farther than r * h from p.
      if (best >= 0 && bd <= r * h_) break;
    }
    return best >= 0 ? std::pair{best, bd} : brute(p);
  }

 private:
  [[nodiscard]] std::array<long, 3> cell(const Vec3& p) const {
    return {static_cast<long>(std::floor((p.x() - lo_.x()) / h_)),
            static_cast<long>(std::floor((p.y() - lo_.y()) / h_)),
            static_cast<long>(std::floor((p.z() - lo_.z()) / h_))};
  }
  static std::int64_t key(const std::array<long, 3>& c) {
    return ((c[0] + (1 << 20)) << 42) ^ ((c[1] + (1 << 20)) << 21) ^ (c[2] + (1 << 20));
  }
  [[nodiscard]] std::pair<int, double> brute(const Vec3& p) const {
    int best = ids_[0];
    double bd = (pts_[best] - p).norm();
    for (int q : ids_)
      if ((pts_[q] - p).norm() < bd) {
        bd = (pts_[q] - p).norm();
        best = q;
      }
    return {best, bd};
  }
  const std::vector<Vec3>& pts_;
  std::vector<int> ids_;
  int max_rings_ = 0;
  double margin_ = 0;
  Vec3 lo_, hi_;
  double h_ = 1;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace

double default_match_tolerance(const WingSurfaceRef& w) {
  Vec3 lo = w.nodes[0], hi = w.nodes[0];
  for (const auto& p : w.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 1e-9 * (hi - lo).norm();
}

WingMatch match_wing(const VolumeMesh& m, const std::vector<int>& tags, const WingSurfaceRef& w, double tol) {
  DEL_REQUIRE(!w.nodes.empty(), w.source << ": no wing-surface nodes");
  std::vector<int> wing_nodes;
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    if (tags[t] == kWingTag) wing_nodes.insert(wing_nodes.end(), m.tris[t].begin(), m.tris[t].end());
  std::sort(wing_nodes.begin(), wing_nodes.end());
  wing_nodes.erase(std::unique(wing_nodes.begin(), wing_nodes.end()), wing_nodes.end());
  DEL_REQUIRE(!wing_nodes.empty(), m.source << ": no boundary triangle has the wing tag 1, so it cannot be matched to "
                                            << w.source << " (map the wing's group with --tag NAME=1)");
  WingMatch res;
  res.tolerance = tol;
  res.mesh_node.assign(w.nodes.size(), -1);
  // Wing nodes -> nearest wing-tagged mesh node.
  const PointGrid mesh_grid(m.nodes, wing_nodes);
  int worst_w = 0;
  double worst = 0;
  for (std::size_t i = 0; i < w.nodes.size(); ++i) {
    const auto [q, d] = mesh_grid.nearest(w.nodes[i]);
    res.mesh_node[i] = q;
    if (d > worst) {
      worst = d;
      worst_w = static_cast<int>(i);
    }
  }
  // Wing-tagged mesh nodes -> nearest wing node (a mesh wing node that is none of wing.h5's).
  std::vector<int> all(w.nodes.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const PointGrid wing_grid(w.nodes, all);
  int worst_m = wing_nodes[0];
  double worst_back = 0;
  for (int q : wing_nodes) {
    const double d = wing_grid.nearest(m.nodes[q]).second;
    if (d > worst_back) {
      worst_back = d;
      worst_m = q;
    }
  }
  std::ostringstream head;
  head << m.source << ": the wing-tagged boundary nodes (" << wing_nodes.size()
       << ") are not the wing-surface nodes of " << w.source << " (" << w.nodes.size() << ")";
  DEL_REQUIRE(worst <= tol, head.str() << ": worst distance " << worst << " m (tolerance " << tol
                                       << " m) at wing-surface node " << worst_w << " " << xyz(w.nodes[worst_w])
                                       << ", nearest mesh wing node " << m.node_ids[res.mesh_node[worst_w]] << " "
                                       << xyz(m.nodes[res.mesh_node[worst_w]]));
  DEL_REQUIRE(worst_back <= tol, head.str() << ": worst distance " << worst_back << " m (tolerance " << tol
                                            << " m) at mesh wing node " << m.node_ids[worst_m] << " "
                                            << xyz(m.nodes[worst_m]) << ", which is no node of the wing surface");
  std::vector<int> owner(m.nodes.size(), -1);
  for (std::size_t i = 0; i < w.nodes.size(); ++i) {
    const int q = res.mesh_node[i];
    DEL_REQUIRE(owner[q] < 0, head.str() << ": wing-surface nodes " << owner[q] << " and " << i
                                         << " both match mesh node " << m.node_ids[q] << " " << xyz(m.nodes[q])
                                         << " (tolerance " << tol << " m too large?)");
    owner[q] = static_cast<int>(i);
  }
  DEL_REQUIRE(wing_nodes.size() == w.nodes.size(), head.str());
  res.worst_distance = worst;
  // Same triangles? Compare the sorted node triples (in wing numbering).
  std::set<std::array<int, 3>> mesh_tris, wing_tris;
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    if (tags[t] == kWingTag) {
      std::array<int, 3> f{owner[m.tris[t][0]], owner[m.tris[t][1]], owner[m.tris[t][2]]};
      std::sort(f.begin(), f.end());
      mesh_tris.insert(f);
    }
  for (auto f : w.tris) {
    std::sort(f.begin(), f.end());
    wing_tris.insert(f);
  }
  res.same_triangles = mesh_tris == wing_tris;
  return res;
}

}  // namespace del::meshimport
