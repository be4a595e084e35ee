// Coupling invariants on the shipped wings: each surface node is rebuilt from its host plate
// triangle (sum L_i x_i + z0 e_z) to 1e-12 m; every quadrature point lies inside its plate,
// upper and lower surface triangles and is rebuilt from each of them; the host really is the
// triangle containing the point (all L_i >= 0 up to round-off).
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "libdel/coupling/wing_coupling.hpp"
#include "libdel/mesh/plate_mesh.hpp"
#include "libdel/mesh/wing_surface.hpp"
#include "wing_cases.hpp"

using namespace del;

BOOST_AUTO_TEST_CASE(surface_nodes_and_quadrature_points_are_hosted_exactly) {
  for (const char* name : {"fx35-tdt", "fwing-atm"}) {
    const auto w = test::wing(name);
    const auto shape = test::shape(w);
    for (const char* res : {"tiny", "coarse"}) {
      const auto& r = w.resolution(res);
      const double cr = w.root_chord_m;
      const auto plate = mesh::mesh_plate(w.planform_m(), r.plate_size * cr);
      const auto surf = mesh::mesh_wing_surface(
          shape, mesh::SurfaceSizing{r.surface_edge_size * cr, r.surface_max_size * cr, r.surface_growth});
      const auto hosts = coupling::host_surface_nodes(plate, surf);
      double worst = 0, min_l = 1;
      for (Eigen::Index i = 0; i < surf.nodes.rows(); ++i) {
        const Index t = hosts.host[static_cast<std::size_t>(i)];
        Eigen::Vector3d rebuilt = Eigen::Vector3d::Zero();
        double lsum = 0;
        for (int k = 0; k < 3; ++k) {
          rebuilt += hosts.area_coords(i, k) * plate.nodes.row(plate.tris(t, k)).transpose();
          lsum += hosts.area_coords(i, k);
          min_l = std::min(min_l, hosts.area_coords(i, k));
        }
        rebuilt.z() += hosts.z0[static_cast<std::size_t>(i)];  // undeformed plate: n_d = e_z
        worst = std::max(worst, (rebuilt - surf.nodes.row(i).transpose()).norm());
        BOOST_TEST(std::abs(lsum - 1) < 1e-14);
      }
      BOOST_TEST_MESSAGE(name << " " << res << ": surface nodes rebuilt to " << worst << " m, min L " << min_l);
      BOOST_TEST(worst < 1e-12);
      BOOST_TEST(min_l > -1e-12);  // nodes on the outline: on an edge, up to round-off

      const auto q = coupling::host_quadrature_points(plate, surf);
      BOOST_REQUIRE(q.points.rows() == 13 * plate.tris.rows());
      double worst_q = 0, min_q = 1;
      for (Eigen::Index p = 0; p < q.points.rows(); ++p) {
        for (const bool upper : {true, false}) {
          const Index st = upper ? q.upper_tri[static_cast<std::size_t>(p)] : q.lower_tri[static_cast<std::size_t>(p)];
          const auto& l = upper ? q.upper_coords : q.lower_coords;
          BOOST_TEST(surf.tri_side[static_cast<std::size_t>(st)] == (upper ? 0 : 1));
          Eigen::Vector2d xy = Eigen::Vector2d::Zero();
          for (int k = 0; k < 3; ++k) {
            xy += l(p, k) * surf.nodes.row(surf.tris(st, k)).head<2>().transpose();
            min_q = std::min(min_q, l(p, k));
          }
          worst_q = std::max(worst_q, (xy - q.points.row(p).transpose()).norm());
        }
        // The point itself is the rule's point of its plate triangle.
        const Eigen::Index t = p / 13;
        const auto& lr = coupling::dunavant13().area_coords[static_cast<std::size_t>(p % 13)];
        Eigen::Vector2d xp = Eigen::Vector2d::Zero();
        for (int k = 0; k < 3; ++k)
          xp += lr[static_cast<std::size_t>(k)] * plate.nodes.row(plate.tris(t, k)).head<2>().transpose();
        worst_q = std::max(worst_q, (xp - q.points.row(p).transpose()).norm());
      }
      BOOST_TEST_MESSAGE(name << " " << res << ": quadrature points rebuilt to " << worst_q << " m, min L " << min_q);
      BOOST_TEST(worst_q < 1e-12);
      BOOST_TEST(min_q > -1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(rule_on_plate_integrates_the_planform_area_and_moments) {
  // Sum over plate triangles of A_t sum_k w_k f(x_k) must give the trapezoid's area and its
  // first moment exactly (independent formula: area (b/2)(c_r + c_t)/2, centroid of a
  // trapezoid with parallel sides c_r at y = 0 and c_t at y = b/2: y_c = (b/2)(c_r + 2 c_t)/(3 (c_r + c_t))).
  const auto w = test::wing("fx35-tdt");
  const auto pf = w.planform_m();
  const auto plate = mesh::mesh_plate(pf, w.resolution("coarse").plate_size);
  const auto& rule = coupling::dunavant13();
  double area = 0, ymom = 0;
  for (Eigen::Index t = 0; t < plate.tris.rows(); ++t) {
    const auto a = plate.nodes.row(plate.tris(t, 0)), b = plate.nodes.row(plate.tris(t, 1)),
               c = plate.nodes.row(plate.tris(t, 2));
    const double at = 0.5 * ((b(0) - a(0)) * (c(1) - a(1)) - (b(1) - a(1)) * (c(0) - a(0)));
    for (int k = 0; k < 13; ++k) {
      const auto& l = rule.area_coords[static_cast<std::size_t>(k)];
      const double y = l[0] * a(1) + l[1] * b(1) + l[2] * c(1);
      area += at * rule.weights[static_cast<std::size_t>(k)];
      ymom += at * rule.weights[static_cast<std::size_t>(k)] * y;
    }
  }
  const double s = pf.semispan(), cr = pf.root_chord(), ct = pf.tip_chord();
  BOOST_TEST(area == pf.area(), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(ymom / area == s * (cr + 2 * ct) / (3 * (cr + ct)), boost::test_tools::tolerance(1e-12));
}
