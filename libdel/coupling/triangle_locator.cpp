#include "libdel/coupling/triangle_locator.hpp"

#include <algorithm>
#include <cmath>

#include "libdel/core/error.hpp"

namespace del::coupling {

TriangleLocator::TriangleLocator(const Points2& nodes, const Tris& tris) : nodes_(nodes), tris_(tris) {
  DEL_REQUIRE(tris.rows() > 0, "triangle locator: empty triangulation");
  const double xmin = nodes.col(0).minCoeff(), xmax = nodes.col(0).maxCoeff();
  const double ymin = nodes.col(1).minCoeff(), ymax = nodes.col(1).maxCoeff();
  // About one triangle per bucket.
  const double w = std::max(xmax - xmin, 1e-300), h = std::max(ymax - ymin, 1e-300);
  const double cells = std::max(1.0, static_cast<double>(tris.rows()));
  nx_ = std::clamp(static_cast<int>(std::sqrt(cells * w / h)), 1, 4096);
  ny_ = std::clamp(static_cast<int>(cells / nx_), 1, 4096);
  // Pad the box a little so points on the outline fall in a bucket.
  const double pad = 1e-9 * std::max(w, h);
  x0_ = xmin - pad;
  y0_ = ymin - pad;
  dx_ = (w + 2 * pad) / nx_;
  dy_ = (h + 2 * pad) / ny_;
  auto range = [&](Index t, int& i0, int& i1, int& j0, int& j1) {
    double bx0 = 1e300, bx1 = -1e300, by0 = 1e300, by1 = -1e300;
    for (int k = 0; k < 3; ++k) {
      bx0 = std::min(bx0, nodes(tris(t, k), 0));
      bx1 = std::max(bx1, nodes(tris(t, k), 0));
      by0 = std::min(by0, nodes(tris(t, k), 1));
      by1 = std::max(by1, nodes(tris(t, k), 1));
    }
    i0 = std::clamp(static_cast<int>((bx0 - x0_) / dx_), 0, nx_ - 1);
    i1 = std::clamp(static_cast<int>((bx1 - x0_) / dx_), 0, nx_ - 1);
    j0 = std::clamp(static_cast<int>((by0 - y0_) / dy_), 0, ny_ - 1);
    j1 = std::clamp(static_cast<int>((by1 - y0_) / dy_), 0, ny_ - 1);
  };
  std::vector<Index> count(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  for (Index t = 0; t < tris.rows(); ++t) {
    int i0, i1, j0, j1;
    range(t, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++count[static_cast<std::size_t>(j * nx_ + i) + 1];
  }
  for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  start_ = count;
  items_.resize(static_cast<std::size_t>(count.back()));
  for (Index t = 0; t < tris.rows(); ++t) {
    int i0, i1, j0, j1;
    range(t, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        items_[static_cast<std::size_t>(count[static_cast<std::size_t>(j * nx_ + i)]++)] = t;
  }
}

std::array<double, 3> TriangleLocator::area_coords(Index t, double x, double y) const {
  const double x1 = nodes_(tris_(t, 0), 0), y1 = nodes_(tris_(t, 0), 1);
  const double x2 = nodes_(tris_(t, 1), 0), y2 = nodes_(tris_(t, 1), 1);
  const double x3 = nodes_(tris_(t, 2), 0), y3 = nodes_(tris_(t, 2), 1);
  const double a2 = (x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1);
  // L_i = area of the sub-triangle opposite corner i / area (each from its own corners, so
  // the three are accurate even for points near an edge); L3 closes the sum exactly.
  const double l1 = ((x2 - x) * (y3 - y) - (x3 - x) * (y2 - y)) / a2;
  const double l2 = ((x3 - x) * (y1 - y) - (x1 - x) * (y3 - y)) / a2;
  return {l1, l2, 1 - l1 - l2};
}

Location TriangleLocator::locate(double x, double y, double tolerance) const {
  const int i = std::clamp(static_cast<int>((x - x0_) / dx_), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>((y - y0_) / dy_), 0, ny_ - 1);
  const std::size_t b = static_cast<std::size_t>(j * nx_ + i);
  Location best;
  double best_min = -1e300;
  for (Index k = start_[b]; k < start_[b + 1]; ++k) {
    const Index t = items_[static_cast<std::size_t>(k)];
    const auto l = area_coords(t, x, y);
    const double m = std::min({l[0], l[1], l[2]});
    if (m > best_min) {
      best_min = m;
      best = {t, l};
    }
  }
  DEL_CHECK(best.tri >= 0 && best_min >= -tolerance,
            "point (" << x << ", " << y << ") lies in no triangle of the mesh (closest miss " << best_min << ")");
  return best;
}

}  // namespace del::coupling
