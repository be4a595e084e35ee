// wing.h5 round trip through write_wing_file / read_wing_coupling (bit-exact), and the stored
// quadrature data used the way the loads will use it: integrating the skin gap z_u - z_l over
// the plate with the 13 points (values interpolated in the host surface triangles) gives the
// volume the surface encloses, computed independently by the divergence theorem.
#include <boost/test/unit_test.hpp>
#include <filesystem>

#include "libdel/coupling/wing_file.hpp"
#include "libdel/coupling/wing_reader.hpp"
#include "wing_cases.hpp"

using namespace del;

BOOST_AUTO_TEST_CASE(round_trip_and_quadrature_volume) {
  const auto def = test::wing("fx35-tdt");
  coupling::WingMeshOptions opt;
  opt.resolution = "coarse";
  const auto model = coupling::build_wing_model(def, opt);
  const auto path = (std::filesystem::temp_directory_path() / ("del-wing-" + io::new_uuid() + ".h5")).string();
  {
    io::OutputFile out(path, del::io::schema::wing, {"test", "test", ""});
    coupling::write_wing_file(model, "name = \"x\"\n", out);
    out.commit();
  }
  const io::InputFile in(path, del::io::schema::wing);
  const auto w = coupling::read_wing_coupling(in);
  std::filesystem::remove(path);

  BOOST_TEST((w.surface.nodes == model.surface.nodes));
  BOOST_TEST((w.surface.tris == model.surface.tris));
  BOOST_TEST(w.surface.root_loop == model.surface.root_loop);
  BOOST_TEST(w.node_hosts.host == model.node_hosts.host);
  BOOST_TEST((w.node_hosts.area_coords == model.node_hosts.area_coords));
  BOOST_TEST(w.node_hosts.z0 == model.node_hosts.z0);
  BOOST_TEST(w.quadrature.upper_tri == model.quadrature.upper_tri);
  BOOST_TEST((w.quadrature.lower_coords == model.quadrature.lower_coords));
  BOOST_TEST(w.rule.weights == coupling::dunavant13().weights);
  BOOST_TEST(w.n_plate_tris == model.plate.tris.rows());

  // Volume by the loads' quadrature path.
  const auto& q = w.quadrature;
  const auto& s = w.surface;
  double v = 0;
  for (Eigen::Index t = 0; t < model.plate.tris.rows(); ++t) {
    const auto a = model.plate.nodes.row(model.plate.tris(t, 0)), b = model.plate.nodes.row(model.plate.tris(t, 1)),
               c = model.plate.nodes.row(model.plate.tris(t, 2));
    const double area = 0.5 * ((b(0) - a(0)) * (c(1) - a(1)) - (b(1) - a(1)) * (c(0) - a(0)));
    for (int k = 0; k < 13; ++k) {
      const Eigen::Index p = 13 * t + k;
      double zu = 0, zl = 0;
      for (int i = 0; i < 3; ++i) {
        zu += q.upper_coords(p, i) * s.nodes(s.tris(q.upper_tri[static_cast<std::size_t>(p)], i), 2);
        zl += q.lower_coords(p, i) * s.nodes(s.tris(q.lower_tri[static_cast<std::size_t>(p)], i), 2);
      }
      v += area * w.rule.weights[static_cast<std::size_t>(k)] * (zu - zl);
    }
  }
  BOOST_TEST_MESSAGE("gap integral " << v << " m^3, enclosed volume " << model.surface_volume << " m^3");
  // The gap is piecewise linear on the surface triangles, which the plate triangles cut, so
  // the 13-point rule is not exact on it; with ~7 surface triangles per plate triangle the
  // kinks average out to well below 0.1 %.
  BOOST_TEST(v == model.surface_volume, boost::test_tools::tolerance(1e-3));
}
