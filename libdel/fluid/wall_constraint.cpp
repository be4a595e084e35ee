// Wall-node normals from the angle-weighted normal tensor and the strong wall condition.
#include "libdel/fluid/wall_constraint.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace del::fluid {

namespace {

bool is_wall(BoundaryKind k) { return k == BoundaryKind::slip_wall || k == BoundaryKind::moving_wall; }

/// Angle of triangle (a, b, c) at a.
double corner_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/// m <- ref + P (m - ref) for the three momentum components of one node.
inline void project(double* m, const double* p, const double* ref) {
  const double r[3] = {m[0] - ref[0], m[1] - ref[1], m[2] - ref[2]};
  for (int i = 0; i < 3; ++i) m[i] = ref[i] + p[3 * i] * r[0] + p[3 * i + 1] * r[1] + p[3 * i + 2] * r[2];
}

}  // namespace

void WallConstraint::update(const EdgeTopology& topo, const EdgeGeometry& geom, const Points3& x, double ridge_ratio) {
  if (slot_.empty()) {  // node list once per topology
    std::vector<char> on(static_cast<std::size_t>(topo.n_nodes), 0), mv(on.size(), 0);
    for (const auto& g : topo.group) {
      if (!is_wall(g.kind)) continue;
      for (Index v : g.node) {
        on[static_cast<std::size_t>(v)] = 1;
        if (g.kind == BoundaryKind::moving_wall) mv[static_cast<std::size_t>(v)] = 1;
      }
    }
    slot_.assign(on.size(), -1);
    for (Index v = 0; v < topo.n_nodes; ++v)
      if (on[static_cast<std::size_t>(v)]) {
        slot_[static_cast<std::size_t>(v)] = static_cast<Index>(node.size());
        node.push_back(v);
        moving.push_back(mv[static_cast<std::size_t>(v)]);
      }
    projector.resize(9 * node.size());
    n_normals.resize(node.size());
    tensor_.resize(node.size());
  }
  // Only nodes with a wall face that moved since the last call are recomputed: on a coupled run
  // the tunnel walls never move, and their eigen-decompositions were a third of this function's
  // cost. A face moved when one of its nodes' coordinates changed (exact comparison, so the
  // result is bit for bit that of a full update).
  const bool first = x_last_.size() != 3 * node.size();
  if (first) x_last_.assign(3 * node.size(), 0.0);
  stale_.assign(node.size(), 0);
  moved_.assign(node.size(), 0);
  for (std::size_t a = 0; a < node.size(); ++a) {
    const Index v = node[a];
    for (int j = 0; j < 3; ++j)
      if (first || x(v, j) != x_last_[3 * a + static_cast<std::size_t>(j)]) moved_[a] = 1;
    for (int j = 0; j < 3; ++j) x_last_[3 * a + static_cast<std::size_t>(j)] = x(v, j);
  }
  auto slot = [&](Index v) { return static_cast<std::size_t>(slot_[static_cast<std::size_t>(v)]); };
  for (const auto& g : topo.group) {
    if (!is_wall(g.kind)) continue;
    for (Eigen::Index f = 0; f < g.face.rows(); ++f) {
      const std::size_t a = slot(g.face(f, 0)), b = slot(g.face(f, 1)), c = slot(g.face(f, 2));
      if (moved_[a] || moved_[b] || moved_[c]) stale_[a] = stale_[b] = stale_[c] = 1;
    }
  }
  for (std::size_t a = 0; a < node.size(); ++a)
    if (stale_[a]) tensor_[a].setZero();
  for (std::size_t gi = 0; gi < topo.group.size(); ++gi) {
    const auto& g = topo.group[gi];
    if (!is_wall(g.kind)) continue;
    for (Eigen::Index f = 0; f < g.face.rows(); ++f) {
      const std::size_t sl[3] = {slot(g.face(f, 0)), slot(g.face(f, 1)), slot(g.face(f, 2))};
      if (!stale_[sl[0]] && !stale_[sl[1]] && !stale_[sl[2]]) continue;
      const Eigen::Vector3d s = geom.group[gi].area_normal.row(f).transpose();
      const Eigen::Vector3d n = s / s.norm();
      const Eigen::Matrix3d nn = n * n.transpose();
      for (int j = 0; j < 3; ++j) {
        if (!stale_[sl[j]]) continue;
        const Eigen::Vector3d a = x.row(g.face(f, j)).transpose();
        const Eigen::Vector3d b = x.row(g.face(f, (j + 1) % 3)).transpose();
        const Eigen::Vector3d c = x.row(g.face(f, (j + 2) % 3)).transpose();
        tensor_[sl[j]] += corner_angle(a, b, c) * nn;
      }
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  for (std::size_t a = 0; a < node.size(); ++a) {
    if (!stale_[a]) continue;
    es.compute(tensor_[a]);
    const auto& ev = es.eigenvalues();  // ascending
    const int count = 1 + (ev(1) > ridge_ratio * ev(2) ? 1 : 0) + (ev(0) > ridge_ratio * ev(2) ? 1 : 0);
    Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
    for (int q = 0; q < count; ++q) p -= es.eigenvectors().col(2 - q) * es.eigenvectors().col(2 - q).transpose();
    n_normals[a] = count;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        projector[9 * a + 3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c)] = p(r, c);
  }
}

std::size_t WallConstraint::bytes() const {
  return node.size() * sizeof(Index) + projector.size() * sizeof(double) + n_normals.size() * sizeof(int) +
         moving.size() + slot_.size() * sizeof(Index) + tensor_.size() * sizeof(Eigen::Matrix3d) +
         x_last_.size() * sizeof(double) + moved_.size() + stale_.size();
}

void apply_wall_constraint(const WallConstraint& c, const double* mesh_velocity, State& w) {
  double* wp = w.data();
  for (std::size_t a = 0; a < c.node.size(); ++a) {
    double* wi = wp + 5 * c.node[a];
    double ref[3] = {0.0, 0.0, 0.0};  // rho U: the condition is on the momentum relative to the wall
    if (mesh_velocity && c.moving[a])
      for (int j = 0; j < 3; ++j) ref[j] = wi[0] * mesh_velocity[3 * c.node[a] + j];
    project(wi + 1, &c.projector[9 * a], ref);
  }
}

void constrain_increment(const WallConstraint& c, State& dw) {
  static constexpr double zero[3] = {0.0, 0.0, 0.0};
  double* wp = dw.data();
  for (std::size_t a = 0; a < c.node.size(); ++a) project(wp + 5 * c.node[a] + 1, &c.projector[9 * a], zero);
}

}  // namespace del::fluid
