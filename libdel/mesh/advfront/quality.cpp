#include "libdel/mesh/advfront/quality.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <iomanip>
#include <sstream>

namespace del::advfront {

QualityReport quality_report(const std::vector<Vec3>& x, const std::vector<std::array<int, 4>>& tets) {
  QualityReport q;
  const std::size_t n = tets.size();
  q.cell_min_dihedral.resize(n);
  q.cell_radius_ratio.resize(n);
  q.dihedral_hist.assign(QualityReport::kDihedralBins, 0);
  q.min_dihedral_hist.assign(QualityReport::kDihedralBins, 0);
  q.radius_ratio_hist.assign(QualityReport::kRatioBins, 0);
  if (n == 0) return q;
  const double bin = M_PI / QualityReport::kDihedralBins;
  auto dbin = [&](double a) { return std::clamp(static_cast<int>(a / bin), 0, QualityReport::kDihedralBins - 1); };
  q.min_dihedral = M_PI;
  q.max_dihedral = 0;
  q.min_radius_ratio = 1;
  double sum_rr = 0;
  long under10 = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const auto& c = tets[t];
    const auto ang = dihedral_angles(x[c[0]], x[c[1]], x[c[2]], x[c[3]]);
    double mn = M_PI;
    for (double a : ang) {
      ++q.dihedral_hist[dbin(a)];
      mn = std::min(mn, a);
      q.max_dihedral = std::max(q.max_dihedral, a);
    }
    q.cell_min_dihedral[t] = mn;
    ++q.min_dihedral_hist[dbin(mn)];
    q.min_dihedral = std::min(q.min_dihedral, mn);
    if (mn < 10.0 * M_PI / 180.0) ++under10;
    const double rr = radius_ratio(x[c[0]], x[c[1]], x[c[2]], x[c[3]]);
    q.cell_radius_ratio[t] = rr;
    sum_rr += rr;
    q.min_radius_ratio = std::min(q.min_radius_ratio, rr);
    ++q.radius_ratio_hist[std::clamp(static_cast<int>(rr * QualityReport::kRatioBins), 0,
                                     QualityReport::kRatioBins - 1)];
  }
  q.mean_radius_ratio = sum_rr / n;
  q.share_under_10deg = static_cast<double>(under10) / n;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return q.cell_min_dihedral[a] < q.cell_min_dihedral[b]; });
  q.p1_min_dihedral = q.cell_min_dihedral[order[std::min(n - 1, n / 100)]];
  for (std::size_t k = 0; k < std::min<std::size_t>(10, n); ++k) {
    const int t = order[k];
    q.worst.push_back(t);
    const auto& c = tets[t];
    q.worst_centroid.push_back((x[c[0]] + x[c[1]] + x[c[2]] + x[c[3]]) / 4.0);
  }
  return q;
}

std::string format_report(const QualityReport& q) {
  const double deg = 180.0 / M_PI;
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(2);
  os << "quality: " << q.cell_min_dihedral.size() << " cells; min dihedral " << q.min_dihedral * deg
     << " deg, 1st percentile of the per-cell minimum " << q.p1_min_dihedral * deg << " deg, max dihedral "
     << q.max_dihedral * deg << " deg, cells under 10 deg " << 100 * q.share_under_10deg << " %; radius ratio mean "
     << std::setprecision(3) << q.mean_radius_ratio << ", min " << q.min_radius_ratio << "\n";
  os << "per-cell minimum dihedral (5-degree bins from 0):";
  int last = 0;
  for (int b = 0; b < QualityReport::kDihedralBins; ++b)
    if (q.min_dihedral_hist[b]) last = b;
  for (int b = 0; b <= last; ++b) os << " " << q.min_dihedral_hist[b];
  os << "\nradius ratio (0.05 bins from 0):";
  for (int b = 0; b < QualityReport::kRatioBins; ++b) os << " " << q.radius_ratio_hist[b];
  os << "\nworst cells (id: min dihedral deg at x y z):";
  os.precision(4);
  for (std::size_t k = 0; k < q.worst.size(); ++k)
    os << "\n  " << q.worst[k] << ": " << std::setprecision(2) << q.cell_min_dihedral[q.worst[k]] * deg << " at "
       << std::setprecision(4) << q.worst_centroid[k].x() << " " << q.worst_centroid[k].y() << " "
       << q.worst_centroid[k].z();
  return os.str();
}

}  // namespace del::advfront
