#pragma once
// The cantilever square plate (docs/verification.md Structure 3): side a, one edge clamped, nu = 0.3,
// a/h = 1000 (thin). Frequency parameters lambda = omega a^2 sqrt(rho h / D).
#include <array>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "libdel/core/log.hpp"
#include "libdel/structure/modes.hpp"
#include "plate_cases.hpp"

namespace leissa {

/// Converged thin-plate values (docs/verification.md; Leissa's 1969 table sits about 0.6 % higher).
inline const std::array<double, 5> reference{3.471, 8.506, 21.28, 27.20, 30.95};
inline const std::array<std::string, 5> labels{"1B", "1T", "2B", "1C", "2T"};
/// Half a unit of the last digit given, relative: below this an error is not resolved.
inline const std::array<double, 5> resolution{0.0005 / 3.471, 0.0005 / 8.506, 0.005 / 21.28, 0.005 / 27.20,
                                              0.005 / 30.95};

/// The error falls from `coarse` to `fine`, or is already below the reference's resolution.
inline bool converging(double coarse, double fine, std::size_t mode) {
  return std::abs(fine) < std::abs(coarse) || std::abs(fine) < resolution[mode];
}

struct Row {
  int cells;  ///< cells per side
  std::array<double, 5> lambda, error;
  std::array<std::string, 5> label;
  double seconds;
};

/// Solves the plate on n x n cells for each n and prints the table.
inline std::vector<Row> run(const std::vector<int>& sizes) {
  using namespace del::structure;
  const double a = 1.0;
  const PlateMaterial mat{71e9, 0.3, 2700, a / 1000};
  const double scale = a * a * std::sqrt(mat.density * mat.thickness / mat.bending_stiffness());
  std::vector<Row> rows;
  for (const int n : sizes) {
    const del::Timer timer;
    const PlateModes modes = plate_modes(testing::rectangle(a, a, n, n), mat, 5);
    Row r{n, {}, {}, {}, timer.seconds()};
    std::string line;
    for (int i = 0; i < 5; ++i) {
      r.lambda[i] = modes.omega(i) * scale;
      r.error[i] = r.lambda[i] / reference[i] - 1;
      r.label[i] = modes.classes[i].label;
      char buf[80];
      std::snprintf(buf, sizeof buf, "  %s %.4f (%+.2f %%)", r.label[i].c_str(), r.lambda[i], 100 * r.error[i]);
      line += buf;
    }
    BOOST_TEST_MESSAGE("Leissa " << n << " x " << n << " cells (" << (n + 1) * (n + 1) << " nodes, " << r.seconds
                                 << " s):" << line);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace leissa
