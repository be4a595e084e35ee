#include "libdel/geometry/planform.hpp"

#include <cmath>
#include <numbers>

#include "libdel/core/error.hpp"

namespace del::geometry {

Planform::Planform(double root_chord, double semispan, double le_sweep_rad, double taper)
    : root_chord_(root_chord), semispan_(semispan), le_sweep_(le_sweep_rad), taper_(taper) {
  DEL_REQUIRE(std::isfinite(root_chord) && root_chord > 0, "planform: root chord " << root_chord << " must be > 0");
  DEL_REQUIRE(std::isfinite(semispan) && semispan > 0, "planform: semispan " << semispan << " must be > 0");
  DEL_REQUIRE(std::isfinite(taper) && taper > 0,
              "planform: taper " << taper << " must be > 0 (the trailing edge would cross the leading edge)");
  DEL_REQUIRE(
      std::isfinite(le_sweep_rad) && std::abs(le_sweep_rad) < 80 * std::numbers::pi / 180,
      "planform: leading-edge sweep " << le_sweep_rad * 180 / std::numbers::pi << " deg must lie within (-80, 80) deg");
}

double Planform::te_sweep() const {
  return std::atan((semispan_ * std::tan(le_sweep_) + tip_chord() - root_chord_) / semispan_);
}

double Planform::area() const { return semispan_ * (root_chord_ + tip_chord()) / 2; }

double Planform::aspect_ratio() const { return 4 * semispan_ / (root_chord_ * (1 + taper_)); }

double Planform::leading_edge_x(double y) const { return y * std::tan(le_sweep_); }

double Planform::chord(double y) const { return root_chord_ * (1 - (1 - taper_) * y / semispan_); }

double Planform::chord_fraction(double x, double y) const { return (x - leading_edge_x(y)) / chord(y); }

std::array<Point2, 4> Planform::corners_ccw() const {
  const double xt = leading_edge_x(semispan_);
  return {Point2{0, 0}, Point2{root_chord_, 0}, Point2{xt + tip_chord(), semispan_}, Point2{xt, semispan_}};
}

std::array<Point2, 4> Planform::outline() const {
  const auto c = corners_ccw();
  return {c[0], c[3], c[2], c[1]};
}

}  // namespace del::geometry
