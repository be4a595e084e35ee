// The wing surface for the flow: watertight apart from the root loop, consistently oriented
// with normals out of the wing, no slivers, and the volume it encloses (with the root plane)
// equal to the integral of the thickness over the planform, computed here independently from
// the published table.
#include <boost/test/unit_test.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "libdel/mesh/quality.hpp"
#include "libdel/mesh/wing_surface.hpp"
#include "wing_cases.hpp"

using namespace del;

namespace {

// Area of the NACA 64A010 section / c^2, twice the integral of the half-thickness table
// (NACA Report 903 ordinates, percent chord), by composite Simpson on the evenly spaced parts
// (10-100 % at 5 %, Simpson 1/3; 2.5-10 % at 2.5 %, Simpson 3/8) and, at the nose where
// y ~ sqrt(x), the trapezoid rule in s = sqrt(x) on y(s) 2 s ds.
double naca64a010_area_ratio() {
  const double y5[] = {3.199, 3.813, 4.272, 4.606, 4.837, 4.968, 4.995, 4.894, 4.684, 4.388,
                       4.021, 3.597, 3.127, 2.623, 2.103, 1.582, 1.062, 0.541, 0.021};  // x = 10..100
  double s13 = y5[0] + y5[18];
  for (int i = 1; i < 18; ++i) s13 += (i % 2 ? 4 : 2) * y5[i];
  const double aft = s13 * 5.0 / 3.0;
  const double y25[] = {1.688, 2.327, 2.805, 3.199};  // x = 2.5, 5, 7.5, 10
  const double mid = 3.0 * 2.5 / 8.0 * (y25[0] + 3 * y25[1] + 3 * y25[2] + y25[3]);
  const double xn[] = {0, 0.5, 0.75, 1.25, 2.5}, yn[] = {0, 0.804, 0.969, 1.225, 1.688};
  double nose = 0;
  for (int i = 0; i < 4; ++i) {
    const double s0 = std::sqrt(xn[i]), s1 = std::sqrt(xn[i + 1]);
    nose += 0.5 * (yn[i] * 2 * s0 + yn[i + 1] * 2 * s1) * (s1 - s0);
  }
  const double half_area_pct2 = nose + mid + aft;  // percent^2
  // Sharp trailing edge: the closure ramp y_TE (x - 80)/20 over 80-100 % removes 10 y_TE.
  return 2 * (half_area_pct2 - 10 * 0.021) / 1e4;
}

// Thickness integral over the planform: A_section (t/c scaled) * int c(y)^2 f(y) dy, with the
// documented tip closure f = sqrt(1 - ((y - (b/2 - w))/w)^2) on the last w of span.
double thickness_integral(const geometry::WingDefinition& w, double area_ratio_64a003) {
  const double cr = w.root_chord_m, s = w.semispan * cr, lam = w.taper, band = w.tip_band * cr;
  auto c = [&](double y) { return cr * (1 - (1 - lam) * y / s); };
  double v = cr * cr * s * (1 + lam + lam * lam) / 3;  // int_0^s c^2 dy, exact
  const int n = 200000;                                // midpoint rule on the band, error ~1e-10
  for (int i = 0; i < n; ++i) {
    const double y = s - band + (i + 0.5) * band / n, u = (y - (s - band)) / band;
    v += c(y) * c(y) * (std::sqrt(1 - u * u) - 1) * band / n;
  }
  return area_ratio_64a003 * v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(section_area_from_the_table_is_plausible) {
  // Sanity of the independent quadrature: thickness-form area ratios of NACA 6-series sections
  // are about 0.68-0.69 t c (Abbott and von Doenhoff); the 64A010 gives about 0.0685 c^2.
  BOOST_TEST(naca64a010_area_ratio() > 0.066);
  BOOST_TEST(naca64a010_area_ratio() < 0.071);
}

BOOST_AUTO_TEST_CASE(surfaces_are_closed_oriented_and_hold_the_right_volume) {
  const double area_ratio = 0.3 * naca64a010_area_ratio();  // NACA 64A003
  for (const char* name : test::wing_names) {
    const auto w = test::wing(name);
    const auto shape = test::shape(w);
    for (const char* res : geometry::resolution_names) {
      const auto& r = w.resolution(res);
      const double cr = w.root_chord_m;
      const auto s = mesh::mesh_wing_surface(
          shape, mesh::SurfaceSizing{r.surface_edge_size * cr, r.surface_max_size * cr, r.surface_growth});
      const auto topo = mesh::edge_topology(s.tris);
      const auto angles = mesh::angle_range(s.nodes, s.tris);
      const double v = mesh::enclosed_volume(s.nodes, s.tris);
      const double v_exact = thickness_integral(w, area_ratio);
      BOOST_TEST_MESSAGE(name << " " << res << ": surface " << s.nodes.rows() << " nodes, " << s.tris.rows()
                              << " triangles, root loop " << s.root_loop.size() << ", angles " << angles.min_deg
                              << " to " << angles.max_deg << " deg, volume " << v << " vs " << v_exact << " ("
                              << 100 * (v / v_exact - 1) << " %)");
      // Watertight: the only edges used once are the root loop's; none used 3+ times.
      BOOST_TEST(topo.n_nonmanifold == 0);
      BOOST_TEST(topo.n_boundary == static_cast<Index>(s.root_loop.size()));
      BOOST_TEST(topo.n_inconsistent == 0);
      const auto loops = mesh::boundary_loops(s.tris);
      BOOST_REQUIRE(loops.size() == 1u);
      for (const Index i : s.root_loop) BOOST_TEST(s.nodes(i, 1) == 0.0);
      // Root loop starts at the root LE (x = 0), goes aft on the upper skin (z > 0).
      BOOST_TEST(s.nodes(s.root_loop[0], 0) == 0.0);
      BOOST_TEST(s.nodes(s.root_loop[1], 2) > 0.0);
      // Outward normals: positive enclosed volume; upper triangles face +z, lower -z.
      BOOST_TEST(v > 0);
      for (Eigen::Index t = 0; t < s.tris.rows(); ++t) {
        const Eigen::Vector3d a = s.nodes.row(s.tris(t, 0)), b = s.nodes.row(s.tris(t, 1)),
                              c = s.nodes.row(s.tris(t, 2));
        const double nz = (b - a).cross(c - a).z();
        BOOST_TEST((s.tri_side[static_cast<std::size_t>(t)] == 0 ? nz > 0 : nz < 0));
      }
      // Volume: piecewise-linear skins under-fill the convex section by O(h^2); 0.5 % (task
      // tolerance) covers the coarsest resolution used for the flow (tiny, for tests only, at 3 %).
      const double tol = std::string(res) == "tiny" ? 0.03 : 0.005;
      BOOST_TEST(std::abs(v / v_exact - 1) < tol);
      // No slivers: lifting a 20.7-deg planform triangulation onto a 3 %-thick skin keeps
      // angles above 15 deg.
      BOOST_TEST(angles.min_deg > 15.0);
      // Surface nodes sit at +-half-thickness of the shape.
      for (Eigen::Index i = 0; i < s.nodes.rows(); ++i) {
        const double t = shape.half_thickness(s.nodes(i, 0), s.nodes(i, 1));
        const auto side = s.node_side[static_cast<std::size_t>(i)];
        const double expect = side == 0 ? t : side == 1 ? -t : 0.0;
        BOOST_TEST(std::abs(s.nodes(i, 2) - expect) < 1e-15);
        if (side == 2) BOOST_TEST(t < 1e-6 * cr);  // shared outline nodes: thickness ~0 there
      }
    }
  }
}
