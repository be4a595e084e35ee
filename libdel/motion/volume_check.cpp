#include "libdel/motion/volume_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "libdel/core/error.hpp"

namespace del::motion {

namespace {
Eigen::Vector3d point(const Points3& x, Index i) { return x.row(i).transpose(); }
}  // namespace

double VolumeCheck::signed_volume(const Points3& x, const Tets& tets, Index t) {
  const Eigen::Vector3d a = point(x, tets(t, 0));
  const Eigen::Vector3d u = point(x, tets(t, 1)) - a, v = point(x, tets(t, 2)) - a, w = point(x, tets(t, 3)) - a;
  // Triple product written out (no Eigen/Geometry dependency in the hot loop).
  return (u(0) * (v(1) * w(2) - v(2) * w(1)) - u(1) * (v(0) * w(2) - v(2) * w(0)) +
          u(2) * (v(0) * w(1) - v(1) * w(0))) /
         6.0;
}

double VolumeCheck::mean_ratio(const Points3& x, const Tets& tets, Index t) {
  const double v = signed_volume(x, tets, t);
  double l2 = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) l2 += (x.row(tets(t, a)) - x.row(tets(t, b))).squaredNorm();
  const double q = 12.0 * std::cbrt(9.0 * v * v) / l2;  // (3|V|)^(2/3) = cbrt(9 V^2)
  return v > 0.0 ? q : -q;
}

VolumeCheck::VolumeCheck(const Points3& x_ref, const Tets& tets) : tets_(tets) {
  const auto n = static_cast<Index>(x_ref.rows());
  const auto nt = static_cast<Index>(tets_.rows());
  v_ref_.resize(static_cast<std::size_t>(nt));
  inv_v_ref_.resize(static_cast<std::size_t>(nt));
  node_cell_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index t = 0; t < nt; ++t) {
    for (int c = 0; c < 4; ++c) {
      const Index i = tets_(t, c);
      DEL_REQUIRE(i >= 0 && i < n, "volume check: cell " << t << " names node " << i << " of 0.." << n - 1);
      ++node_cell_start_[static_cast<std::size_t>(i) + 1];
    }
    const double v = signed_volume(x_ref, tets_, t);
    DEL_REQUIRE(v > 0.0, "volume check: reference cell " << t << " has volume " << v << " m^3 (must be > 0)");
    v_ref_[static_cast<std::size_t>(t)] = v;
    inv_v_ref_[static_cast<std::size_t>(t)] = 1.0 / v;
  }
  std::partial_sum(node_cell_start_.begin(), node_cell_start_.end(), node_cell_start_.begin());
  node_cell_.resize(static_cast<std::size_t>(4 * nt));
  std::vector<Index> fill(node_cell_start_.begin(), node_cell_start_.end() - 1);
  for (Index t = 0; t < nt; ++t)
    for (int c = 0; c < 4; ++c) node_cell_[static_cast<std::size_t>(fill[static_cast<std::size_t>(tets_(t, c))]++)] = t;
}

VolumeReport VolumeCheck::check(const Points3& x) const {
  VolumeReport rep;
  rep.min_ratio = std::numeric_limits<double>::infinity();
  // The quality is compared through sign(V) q^3 = sign(V) 1728 * 9 V^2 / (sum l^2)^3, a monotone
  // function of q, so the cube root is taken once, for the minimum (it dominated the loop).
  double min_q3 = std::numeric_limits<double>::infinity();
  const double* X = x.data();
  const Index* T = tets_.data();
  const double* iv = inv_v_ref_.data();
  const auto nt = static_cast<std::size_t>(tets_.rows());
  for (std::size_t t = 0; t < nt; ++t) {
    const double* p0 = X + 3 * static_cast<std::size_t>(T[4 * t]);
    const double* p1 = X + 3 * static_cast<std::size_t>(T[4 * t + 1]);
    const double* p2 = X + 3 * static_cast<std::size_t>(T[4 * t + 2]);
    const double* p3 = X + 3 * static_cast<std::size_t>(T[4 * t + 3]);
    const double ux = p1[0] - p0[0], uy = p1[1] - p0[1], uz = p1[2] - p0[2];
    const double vx = p2[0] - p0[0], vy = p2[1] - p0[1], vz = p2[2] - p0[2];
    const double wx = p3[0] - p0[0], wy = p3[1] - p0[1], wz = p3[2] - p0[2];
    const double vol = (ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx)) / 6.0;
    // The three other edges are differences of these: p2 - p1 = v - u, p3 - p1 = w - u, p3 - p2 = w - v.
    const double l2 = ux * ux + uy * uy + uz * uz + vx * vx + vy * vy + vz * vz + wx * wx + wy * wy + wz * wz +
                      (vx - ux) * (vx - ux) + (vy - uy) * (vy - uy) + (vz - uz) * (vz - uz) + (wx - ux) * (wx - ux) +
                      (wy - uy) * (wy - uy) + (wz - uz) * (wz - uz) + (wx - vx) * (wx - vx) + (wy - vy) * (wy - vy) +
                      (wz - vz) * (wz - vz);
    const double ratio = vol * iv[t];
    if (ratio < rep.min_ratio) {
      rep.min_ratio = ratio;
      rep.min_ratio_cell = static_cast<Index>(t);
    }
    if (ratio <= 0.0) ++rep.n_inverted;
    const double signed_q3 = 15552.0 * vol * std::abs(vol) / (l2 * l2 * l2);  // 1728 * 9 = 15552
    if (signed_q3 < min_q3) {
      min_q3 = signed_q3;
      rep.min_quality_cell = static_cast<Index>(t);
    }
  }
  rep.min_quality = std::cbrt(min_q3);
  if (tets_.rows() == 0) rep.min_ratio = rep.min_quality = 1.0;
  if (rep.n_inverted == 0) return rep;

  Inversion inv;
  inv.cell = rep.min_ratio_cell;
  inv.reference_volume = v_ref_[static_cast<std::size_t>(inv.cell)];
  inv.volume = rep.min_ratio * inv.reference_volume;
  for (int c = 0; c < 4; ++c) inv.centroid += 0.25 * point(x, tets_(inv.cell, c));
  for (int c = 0; c < 4; ++c) {
    const auto i = static_cast<std::size_t>(tets_(inv.cell, c));
    for (auto s = static_cast<std::size_t>(node_cell_start_[i]); s < static_cast<std::size_t>(node_cell_start_[i + 1]);
         ++s) {
      const Index t = node_cell_[s];
      if (t == inv.cell) continue;
      const bool seen =
          std::any_of(inv.nearby.begin(), inv.nearby.end(), [t](const NearbyCell& nc) { return nc.cell == t; });
      if (seen) continue;
      const double v = signed_volume(x, tets_, t);
      inv.nearby.push_back({t, v, v / v_ref_[static_cast<std::size_t>(t)]});
    }
  }
  std::sort(inv.nearby.begin(), inv.nearby.end(), [](const NearbyCell& a, const NearbyCell& b) {
    return a.ratio < b.ratio || (a.ratio == b.ratio && a.cell < b.cell);
  });
  if (inv.nearby.size() > 8) inv.nearby.resize(8);
  rep.inversion = std::move(inv);
  return rep;
}

std::string VolumeReport::describe() const {
  std::ostringstream os;
  os.precision(6);
  if (!inversion) {
    os << "all cells positive: smallest volume ratio " << min_ratio << " (cell " << min_ratio_cell
       << "), smallest quality " << min_quality << " (cell " << min_quality_cell << ")";
    return os.str();
  }
  const Inversion& inv = *inversion;
  os << n_inverted << " cell(s) inverted by the mesh motion; worst: cell " << inv.cell << " at (" << inv.centroid(0)
     << ", " << inv.centroid(1) << ", " << inv.centroid(2) << ") m, volume " << inv.volume << " m^3 (reference "
     << inv.reference_volume << " m^3, ratio " << min_ratio << "); smallest volumes nearby:";
  for (const auto& nc : inv.nearby) os << " cell " << nc.cell << " " << nc.volume << " m^3 (ratio " << nc.ratio << ");";
  return os.str();
}

}  // namespace del::motion
