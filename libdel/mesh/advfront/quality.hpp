#pragma once
// Quality report of a tetrahedral mesh: dihedral angles and radius ratios, histograms, the
// worst cells with their place.
#include <array>
#include <string>
#include <vector>

#include "libdel/mesh/advfront/geometry.hpp"

namespace del::advfront {

struct QualityReport {
  static constexpr int kDihedralBins = 36;      ///< 5-degree bins over [0, 180] degrees
  static constexpr int kRatioBins = 20;         ///< bins of 0.05 over [0, 1]
  std::vector<double> cell_min_dihedral;        ///< per cell, radians
  std::vector<double> cell_radius_ratio;        ///< per cell, 3 r_in / R_circ
  std::vector<std::int64_t> dihedral_hist;      ///< every dihedral angle (6 per cell)
  std::vector<std::int64_t> min_dihedral_hist;  ///< per-cell minimum
  std::vector<std::int64_t> radius_ratio_hist;
  double min_dihedral = 0, max_dihedral = 0, p1_min_dihedral = 0;  ///< radians
  double share_under_10deg = 0;                                    ///< of cells, by min dihedral
  double mean_radius_ratio = 0, min_radius_ratio = 0;
  std::vector<int> worst;            ///< up to 10 cells, smallest min dihedral first
  std::vector<Vec3> worst_centroid;  ///< their centroids, m
};

QualityReport quality_report(const std::vector<Vec3>& x, const std::vector<std::array<int, 4>>& tets);

/// Human-readable summary (degrees), several lines.
std::string format_report(const QualityReport& q);

}  // namespace del::advfront
