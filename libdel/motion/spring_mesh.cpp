#include "libdel/motion/spring_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "libdel/core/error.hpp"

namespace del::motion {

SpringMesh::SpringMesh(const Points3& x_ref, const Edges& edges, std::span<const NodeRole> roles,
                       const SpringOptions& options)
    : x_ref_(x_ref), edges_(edges), roles_(roles.begin(), roles.end()), opt_(options) {
  const auto n = static_cast<Index>(x_ref_.rows());
  DEL_REQUIRE(static_cast<Index>(roles_.size()) == n,
              "spring mesh: " << roles_.size() << " node roles for " << n << " nodes");
  DEL_REQUIRE(opt_.stiffness_exponent >= 0.0 && opt_.stiffness_exponent <= 4.0,
              "spring mesh: stiffness_exponent " << opt_.stiffness_exponent << " outside [0, 4]");
  DEL_REQUIRE(opt_.sweeps >= 1 && opt_.sweeps <= 100000,
              "spring mesh: sweeps " << opt_.sweeps << " outside [1, 100000]");
  DEL_REQUIRE(opt_.tolerance >= 0.0 && opt_.tolerance < 1.0,
              "spring mesh: tolerance " << opt_.tolerance << " outside [0, 1)");
  DEL_REQUIRE(opt_.max_sweeps >= 1, "spring mesh: max_sweeps " << opt_.max_sweeps << " must be >= 1");

  const auto ne = static_cast<Index>(edges_.rows());
  k_.resize(static_cast<std::size_t>(ne));
  std::vector<Index> degree(static_cast<std::size_t>(n) + 1, 0);
  for (Index e = 0; e < ne; ++e) {
    const Index a = edges_(e, 0), b = edges_(e, 1);
    DEL_REQUIRE(
        a >= 0 && a < n && b >= 0 && b < n && a != b,
        "spring mesh: edge " << e << " (" << a << ", " << b << ") is not a pair of distinct nodes of 0.." << n - 1);
    const double len = (x_ref_.row(b) - x_ref_.row(a)).norm();
    DEL_REQUIRE(len > 0.0, "spring mesh: edge " << e << " (" << a << ", " << b << ") has zero length");
    k_[static_cast<std::size_t>(e)] = std::pow(len, -opt_.stiffness_exponent);
    ++degree[static_cast<std::size_t>(a) + 1];
    ++degree[static_cast<std::size_t>(b) + 1];
  }
  adj_start_.assign(degree.begin(), degree.end());
  std::partial_sum(adj_start_.begin(), adj_start_.end(), adj_start_.begin());
  adj_node_.resize(static_cast<std::size_t>(2 * ne));
  adj_edge_.resize(static_cast<std::size_t>(2 * ne));
  std::vector<Index> fill(adj_start_.begin(), adj_start_.end() - 1);
  for (Index e = 0; e < ne; ++e) {
    for (int s = 0; s < 2; ++s) {
      const Index a = edges_(e, s), b = edges_(e, 1 - s);
      const auto slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++);
      adj_node_[slot] = b;
      adj_edge_[slot] = e;
    }
  }

  // Every free node must reach a prescribed or fixed node through edges (breadth-first search
  // from all constrained nodes at once); otherwise its position is not determined.
  std::vector<char> reached(static_cast<std::size_t>(n), 0);
  std::vector<Index> queue;
  queue.reserve(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const NodeRole r = roles_[static_cast<std::size_t>(i)];
    DEL_REQUIRE(r == NodeRole::free || r == NodeRole::prescribed || r == NodeRole::fixed,
                "spring mesh: node " << i << " has an unknown role " << static_cast<int>(r));
    if (r == NodeRole::prescribed) prescribed_.push_back(i);
    if (r != NodeRole::free) {
      reached[static_cast<std::size_t>(i)] = 1;
      queue.push_back(i);
    }
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const Index i = queue[q];
    for (Index s = adj_start_[static_cast<std::size_t>(i)]; s < adj_start_[static_cast<std::size_t>(i) + 1]; ++s) {
      const Index j = adj_node_[static_cast<std::size_t>(s)];
      if (!reached[static_cast<std::size_t>(j)]) {
        reached[static_cast<std::size_t>(j)] = 1;
        queue.push_back(j);
      }
    }
  }
  for (Index i = 0; i < n; ++i)
    DEL_REQUIRE(reached[static_cast<std::size_t>(i)],
                "spring mesh: free node " << i << " at (" << x_ref_(i, 0) << ", " << x_ref_(i, 1) << ", "
                                          << x_ref_(i, 2) << ") is connected to no prescribed or fixed node");

  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Index{0});
  build_rows(order);
}

void SpringMesh::set_sweep_order(std::span<const Index> order) {
  const auto n = static_cast<std::size_t>(x_ref_.rows());
  DEL_REQUIRE(order.size() == n, "spring mesh: sweep order has " << order.size() << " entries for " << n << " nodes");
  std::vector<char> seen(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const Index i = order[p];
    DEL_REQUIRE(i >= 0 && static_cast<std::size_t>(i) < n && !seen[static_cast<std::size_t>(i)],
                "spring mesh: sweep order is not a permutation (entry " << p << " = " << i << ")");
    seen[static_cast<std::size_t>(i)] = 1;
  }
  build_rows(order);
}

void SpringMesh::build_rows(std::span<const Index> order) {
  row_node_.clear();
  row_start_.assign(1, 0);
  row_nbr_.clear();
  row_w_.clear();
  row_c_.clear();
  for (const Index i : order) {
    if (roles_[static_cast<std::size_t>(i)] != NodeRole::free) continue;
    const auto b = static_cast<std::size_t>(adj_start_[static_cast<std::size_t>(i)]);
    const auto e = static_cast<std::size_t>(adj_start_[static_cast<std::size_t>(i) + 1]);
    double ksum = 0.0;
    for (std::size_t s = b; s < e; ++s) ksum += k_[static_cast<std::size_t>(adj_edge_[s])];
    Eigen::Vector3d c = x_ref_.row(i).transpose();
    for (std::size_t s = b; s < e; ++s) {
      const Index j = adj_node_[s];
      const double w = k_[static_cast<std::size_t>(adj_edge_[s])] / ksum;
      row_nbr_.push_back(j);
      row_w_.push_back(w);
      c -= w * x_ref_.row(j).transpose();
    }
    row_node_.push_back(i);
    row_start_.push_back(static_cast<Index>(row_nbr_.size()));
    row_c_.insert(row_c_.end(), {c(0), c(1), c(2)});
  }
}

SweepReport SpringMesh::move(Points3& x) const { return move(x, opt_.sweeps, opt_.tolerance); }

SweepReport SpringMesh::move(Points3& x, int sweeps, double tolerance) const {
  DEL_REQUIRE(x.rows() == x_ref_.rows(),
              "spring mesh: move of " << x.rows() << " positions, mesh has " << x_ref_.rows());
  SweepReport rep;
  double scale2 = 0.0;
  for (const Index i : prescribed_) scale2 = std::max(scale2, (x.row(i) - x_ref_.row(i)).squaredNorm());
  rep.scale = std::sqrt(scale2);
  const bool to_tolerance = tolerance > 0.0;
  const int limit = to_tolerance ? opt_.max_sweeps : sweeps;
  const double stop = tolerance * rep.scale;
  double* X = x.data();
  const Index* node = row_node_.data();
  const Index* start = row_start_.data();
  const Index* nbr = row_nbr_.data();
  const double* w = row_w_.data();
  const double* c = row_c_.data();
  const auto rows = static_cast<std::size_t>(row_node_.size());
  rep.converged = !to_tolerance;
  for (int sweep = 0; sweep < limit; ++sweep) {
    double corr2 = 0.0;
    for (std::size_t r = 0; r < rows; ++r) {
      double sx = c[3 * r], sy = c[3 * r + 1], sz = c[3 * r + 2];
      for (Index s = start[r]; s < start[r + 1]; ++s) {
        const double* xj = X + 3 * static_cast<std::size_t>(nbr[s]);
        const double ws = w[s];
        sx += ws * xj[0];
        sy += ws * xj[1];
        sz += ws * xj[2];
      }
      double* xi = X + 3 * static_cast<std::size_t>(node[r]);
      const double dx = sx - xi[0], dy = sy - xi[1], dz = sz - xi[2];
      corr2 = std::max(corr2, dx * dx + dy * dy + dz * dz);
      xi[0] = sx;  // forward substitution: the new position is used by the rest of the sweep
      xi[1] = sy;
      xi[2] = sz;
    }
    const double corr = std::sqrt(corr2);
    if (sweep == 0) rep.first_correction = corr;
    rep.last_correction = corr;
    rep.sweeps = sweep + 1;
    if (to_tolerance && corr <= stop) {
      rep.converged = true;
      break;
    }
  }
  if (rows == 0) rep.converged = true;
  return rep;
}

double SpringMesh::energy(const Points3& x) const {
  double e = 0.0;
  for (Index k = 0; k < edges_.rows(); ++k) {
    const Index a = edges_(k, 0), b = edges_(k, 1);
    const Eigen::RowVector3d dd = (x.row(b) - x_ref_.row(b)) - (x.row(a) - x_ref_.row(a));
    e += 0.5 * k_[static_cast<std::size_t>(k)] * dd.squaredNorm();
  }
  return e;
}

double SpringMesh::residual(const Points3& x) const {
  if (row_node_.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t r = 0; r < row_node_.size(); ++r) {
    Eigen::RowVector3d s(row_c_[3 * r], row_c_[3 * r + 1], row_c_[3 * r + 2]);
    for (auto q = static_cast<std::size_t>(row_start_[r]); q < static_cast<std::size_t>(row_start_[r + 1]); ++q)
      s += row_w_[q] * x.row(row_nbr_[q]);
    sum += (s - x.row(row_node_[r])).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(row_node_.size()));
}

std::size_t SpringMesh::bytes() const {
  return sizeof(double) * (static_cast<std::size_t>(x_ref_.size()) + k_.size() + row_w_.size() + row_c_.size()) +
         sizeof(Index) *
             (static_cast<std::size_t>(edges_.size()) + adj_start_.size() + adj_node_.size() + adj_edge_.size() +
              prescribed_.size() + row_node_.size() + row_start_.size() + row_nbr_.size()) +
         roles_.size();
}

}  // namespace del::motion
