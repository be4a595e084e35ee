#pragma once
// Trapezoidal wing planform (docs/wings.md): x chordwise from the root leading edge, y spanwise from
// the root (y = 0, the tunnel wall), in whatever length unit the inputs use (the wing file gives
// root chords; wingmesh builds the planform in metres). Inputs are the root chord, semispan,
// leading-edge sweep and taper; everything else is derived here.
#include <array>

namespace del::geometry {

struct Point2 {
  double x = 0, y = 0;
};

class Planform {
 public:
  /// Fails (Exit::bad_input) on a chord or semispan <= 0, taper <= 0 (the trailing edge would
  /// cross the leading edge at the tip) or |LE sweep| >= 80 deg.
  Planform(double root_chord, double semispan, double le_sweep_rad, double taper);

  [[nodiscard]] double root_chord() const { return root_chord_; }
  [[nodiscard]] double semispan() const { return semispan_; }
  [[nodiscard]] double le_sweep() const { return le_sweep_; }  ///< rad
  [[nodiscard]] double taper() const { return taper_; }        ///< c_tip / c_r
  [[nodiscard]] double tip_chord() const { return taper_ * root_chord_; }
  /// Trailing-edge sweep: tan = ((b/2) tan LE + c_tip - c_r) / (b/2); negative = swept forward.
  [[nodiscard]] double te_sweep() const;
  /// Area of the half wing, (b/2) (c_r + c_tip) / 2.
  [[nodiscard]] double area() const;
  /// Full-span aspect ratio span^2 / area = 4 (b/2) / (c_r (1 + taper)).
  [[nodiscard]] double aspect_ratio() const;

  [[nodiscard]] double leading_edge_x(double y) const;
  [[nodiscard]] double chord(double y) const;
  /// Chord fraction of (x, y): 0 on the leading edge, 1 on the trailing edge.
  [[nodiscard]] double chord_fraction(double x, double y) const;
  /// Corners counter-clockwise seen from +z: root LE, root TE, tip TE, tip LE.
  [[nodiscard]] std::array<Point2, 4> corners_ccw() const;
  /// Corners in the order of wing.h5 /planform/outline: root LE, tip LE, tip TE, root TE.
  [[nodiscard]] std::array<Point2, 4> outline() const;

 private:
  double root_chord_, semispan_, le_sweep_, taper_;
};

}  // namespace del::geometry
