#pragma once
// Plates for the structure tests: structured triangle meshes of rectangles and trapezoids (no
// dependence on wingmesh), the wing planforms of docs/wings.md, and small helpers.
#include <cmath>
#include <numbers>

#include "libdel/structure/plate.hpp"

namespace del::structure::testing {

/// A trapezoid with its root chord on y = 0 from x = 0 to root_chord and its tip chord on
/// y = span from x = le_tip to le_tip + tip_chord; n_chord x n_span cells, each split in two
/// triangles with alternating diagonals. Nodes (i along the chord, j along the span) are
/// numbered i + (n_chord + 1) j. `clamp_root` clamps the nodes on y = 0.
inline PlateMesh trapezoid(double root_chord, double tip_chord, double span, double le_tip, int n_chord, int n_span,
                           bool clamp_root = true) {
  const int nx = n_chord + 1, ny = n_span + 1;
  Points3 nodes(nx * ny, 3);
  std::vector<std::uint8_t> clamped(nx * ny, 0);
  for (int j = 0; j < ny; ++j) {
    const double eta = static_cast<double>(j) / n_span, le = eta * le_tip;
    const double c = root_chord + eta * (tip_chord - root_chord);
    for (int i = 0; i < nx; ++i) {
      nodes.row(i + nx * j) << le + c * i / n_chord, eta * span, 0.0;
      clamped[i + nx * j] = clamp_root && j == 0;
    }
  }
  Tris tris(2 * n_chord * n_span, 3);
  int t = 0;
  for (int j = 0; j < n_span; ++j)
    for (int i = 0; i < n_chord; ++i) {
      const Index a = i + nx * j, b = a + 1, c = a + 1 + nx, d = a + nx;
      if ((i + j) % 2 == 0) {
        tris.row(t++) << a, b, c;
        tris.row(t++) << a, c, d;
      } else {
        tris.row(t++) << a, b, d;
        tris.row(t++) << b, c, d;
      }
    }
  return PlateMesh::build(std::move(nodes), std::move(tris), std::move(clamped), "test trapezoid");
}

/// A rectangle chord x span (chord along x, span along y from the root y = 0).
inline PlateMesh rectangle(double chord, double span, int n_chord, int n_span, bool clamp_root = true) {
  return trapezoid(chord, chord, span, 0.0, n_chord, n_span, clamp_root);
}

/// A docs/wings.md planform in metres (c_r = 1 m): semispan and leading-edge sweep and taper.
struct Planform {
  const char* name;
  double semispan, le_sweep_deg, taper, tunnel_thickness;
};
inline constexpr Planform fx35{"FX-35", 0.832, 35.0, 0.245, 0.004};
inline constexpr Planform fwing{"F-Wing", 1.2, 27.0, 0.3866, 0.008};

inline PlateMesh wing(const Planform& p, int n_chord, int n_span) {
  const double le_tip = p.semispan * std::tan(p.le_sweep_deg * std::numbers::pi / 180);
  return trapezoid(1.0, p.taper, p.semispan, le_tip, n_chord, n_span);
}

inline PlateMaterial aluminium(double thickness) { return PlateMaterial{71e9, 0.30, 2700.0, thickness}; }

}  // namespace del::structure::testing
