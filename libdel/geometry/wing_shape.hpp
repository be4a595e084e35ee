#pragma once
// The wing's thickness field over its planform: the airfoil section scaled with the local chord,
// the same percent thickness at every station (docs/wings.md), closed at the tip by a tip band.
//
// Tip closure (a documented choice of wingmesh): over the last `tip_band` of span the
// half-thickness is multiplied by sqrt(1 - ((y - y_b)/w)^2), y_b = b/2 - w, so every section
// of the band is the same airfoil made thinner and the tip edge itself has zero thickness: the
// wing tip seen from ahead is a half-ellipse of semi-axes w (span) and the tip half-thickness.
// Upper and lower surfaces then meet along the whole outline (leading edge, tip, trailing
// edge) and need no separate cap, whose triangles would be slivers at the sharp trailing edge.
#include "libdel/geometry/airfoil.hpp"
#include "libdel/geometry/planform.hpp"

namespace del::geometry {

class WingShape {
 public:
  /// `tip_band`: width w of the tip closure band, same unit as the planform, 0 < w < b/2.
  WingShape(Planform planform, Airfoil airfoil, double tip_band);

  [[nodiscard]] const Planform& planform() const { return planform_; }
  [[nodiscard]] const Airfoil& airfoil() const { return airfoil_; }
  [[nodiscard]] double tip_band() const { return tip_band_; }
  /// Tip closure factor: 1 inboard of the band, falling to 0 at y = b/2.
  [[nodiscard]] double tip_factor(double y) const;
  /// Half-thickness at planform point (x, y) (0 outside the planform and on its LE, TE and tip).
  [[nodiscard]] double half_thickness(double x, double y) const;

 private:
  Planform planform_;
  Airfoil airfoil_;
  double tip_band_;
};

}  // namespace del::geometry
