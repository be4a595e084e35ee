// The volume mesher on surfaces built from formulas: validity, volume, boundary preservation,
// topology, quality bounds, determinism, and refusal of bad surfaces.
#include <boost/test/unit_test.hpp>

#include "check_mesh.hpp"
#include "libdel/core/error.hpp"

namespace {

using namespace del::advfront;
const del::Log quiet_log("test", true);

constexpr double kDeg = M_PI / 180.0;

MeshResult run(Surface s, Surface* oriented = nullptr, MesherOptions mo = {}) {
  MeshResult r = mesh_domain(s, static_cast<int>(s.nodes.rows()), mo, quiet_log);
  if (oriented) *oriented = s;
  BOOST_TEST_MESSAGE(s.source << ": " << r.mesh.nodes.size() << " nodes, " << r.mesh.tets.size() << " tets, "
                              << r.seconds_total << " s, recoveries " << r.front.recoveries << "\n"
                              << format_report(r.quality));
  return r;
}

// The figures the quality bounds below are checked against, as measured by this run.
void print_measured(const std::string& name, const MeshResult& r) {
  BOOST_TEST_MESSAGE(name << " measured: worst dihedral " << r.quality.min_dihedral / kDeg << " deg, 1st percentile "
                          << r.quality.p1_min_dihedral / kDeg << " deg, mean radius ratio "
                          << r.quality.mean_radius_ratio << "; " << r.mesh.nodes.size() << " nodes, "
                          << r.mesh.tets.size() << " tets");
}

void expect_bad(Surface s, const std::string& words) {
  try {
    mesh_domain(s, static_cast<int>(s.nodes.rows()), {}, quiet_log);
    BOOST_FAIL("expected a bad-input error mentioning '" << words << "'");
  } catch (const del::Error& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_CHECK(e.code() == del::Exit::bad_input);
    BOOST_CHECK_MESSAGE(std::string(e.what()).find(words) != std::string::npos, e.what());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(cube_fills_its_volume) {
  Surface oriented;
  const MeshResult r = run(fixtures::cube(0.2), &oriented);
  const auto sum = checks::check_valid(r, oriented, 0);
  // Volume: unit cube; 1e-10 relative covers the rounding of summing ~1e3 cell volumes.
  BOOST_CHECK_CLOSE_FRACTION(sum.volume, 1.0, 1e-10);
  // Quality: a uniform size field inside a cube is the easy case; with edge removal and
  // smoothing no cell is under 20 degrees and the 1st percentile is above the 25 degrees of
  // the mesh quality goals of docs/verification.md.
  print_measured("cube", r);
  BOOST_CHECK_GT(r.quality.min_dihedral, 20 * kDeg);
  BOOST_CHECK_GT(r.quality.p1_min_dihedral, 25 * kDeg);
  // Mean radius ratio: most of these ~700 cells touch the structured wall grid (right
  // triangles), which caps them near 0.8; 0.77 is the bound.
  BOOST_CHECK_GT(r.quality.mean_radius_ratio, 0.77);
}

BOOST_AUTO_TEST_CASE(sphere_in_box) {
  Surface oriented;
  const Surface s = fixtures::sphere_in_box(0.4, 2);
  const MeshResult r = run(s, &oriented);
  const auto sum = checks::check_valid(r, oriented, 1);
  // Box volume 8 minus the volume of the input polyhedron (divergence theorem on the sphere
  // triangles alone: the box is 8 exactly).
  const double body = 8.0 - fixtures::signed_volume(oriented);
  BOOST_CHECK_CLOSE_FRACTION(sum.volume, 8.0 - body, 1e-10);
  BOOST_CHECK(body > 0.9 * 4.0 / 3.0 * M_PI * 0.064 && body < 4.0 / 3.0 * M_PI * 0.064);  // inscribed polyhedron
  // Graded from the sphere (size ~0.08) to the box (0.4): the gradation costs some quality at
  // the worst cell (bound 12 deg), not in the bulk: the mesh quality goals of docs/verification.md, p1 >= 25 deg and
  // mean radius ratio >= 0.80.
  print_measured("sphere in box", r);
  BOOST_CHECK_GT(r.quality.min_dihedral, 12 * kDeg);
  BOOST_CHECK_GT(r.quality.p1_min_dihedral, 25 * kDeg);
  BOOST_CHECK_GT(r.quality.mean_radius_ratio, 0.80);
}

BOOST_AUTO_TEST_CASE(thin_plate_with_sharp_edges) {
  Surface oriented;
  const Surface s = fixtures::plate_in_box(10, 5, 0.04, 0.5);
  const MeshResult r = run(s, &oriented);
  const auto sum = checks::check_valid(r, oriented, 1);
  BOOST_CHECK_CLOSE_FRACTION(sum.volume, fixtures::signed_volume(oriented), 1e-10);
  BOOST_CHECK_CLOSE_FRACTION(sum.volume, 3.0 * 1.5 * 2.0 - (3.0 * 1.5 * 2.0 - fixtures::signed_volume(oriented)),
                             1e-12);
  // The skins are 2 % thick and meet at sharp edges, and the caps are strips as thin as the
  // section (triangles 0.1 long and at most 0.04 high; next to the sharp edges 0.0144 high,
  // angles of 8 deg): cells there are squeezed by the input, so the bounds are looser than for
  // the cube.
  print_measured("thin plate", r);
  BOOST_CHECK_GT(r.quality.min_dihedral, 5 * kDeg);
  BOOST_CHECK_GT(r.quality.p1_min_dihedral, 20 * kDeg);
  BOOST_CHECK_GT(r.quality.mean_radius_ratio, 0.78);
}

BOOST_AUTO_TEST_CASE(same_input_same_mesh) {
  const MeshResult a = run(fixtures::sphere_in_box(0.5, 1));
  const MeshResult b = run(fixtures::sphere_in_box(0.5, 1));
  BOOST_REQUIRE_EQUAL(a.mesh.nodes.size(), b.mesh.nodes.size());
  BOOST_CHECK(a.mesh.nodes == b.mesh.nodes);
  BOOST_CHECK(a.mesh.tets == b.mesh.tets);
  BOOST_CHECK(a.topology.faces == b.topology.faces);
}

BOOST_AUTO_TEST_CASE(bad_surfaces_are_refused_with_place) {
  // Open: one triangle missing.
  Surface open = fixtures::cube(0.5);
  open.tris.conservativeResize(open.tris.rows() - 1, 3);
  open.tags.pop_back();
  expect_bad(open, "open");
  // One triangle flipped.
  Surface flipped = fixtures::cube(0.5);
  std::swap(flipped.tris(3, 1), flipped.tris(3, 2));
  expect_bad(flipped, "inconsistent orientation");
  // A body whose normals face the wrong way (same orientation as the box).
  Surface body = fixtures::sphere_in_box(0.5, 1);
  for (Eigen::Index t = 0; t < body.tris.rows(); ++t)
    if (body.tags[t] == 1) std::swap(body.tris(t, 1), body.tris(t, 2));
  expect_bad(body, "inconsistent orientation");
  // Self-intersecting: the sphere moved so that it pokes through the box wall.
  Surface poke = fixtures::sphere_in_box(0.5, 1);
  for (Eigen::Index i = 0; i < poke.nodes.rows(); ++i)
    if (std::abs(poke.nodes(i, 0)) < 0.5) poke.nodes(i, 0) += 0.75;
  expect_bad(poke, "intersects itself");
  // Too many nodes for the stated limit.
  try {
    Surface s = fixtures::cube(0.1);
    MesherOptions mo;
    mo.max_nodes = 200;
    mesh_domain(s, static_cast<int>(s.nodes.rows()), mo, quiet_log);
    BOOST_FAIL("expected the node limit to refuse");
  } catch (const del::Error& e) {
    BOOST_CHECK(e.code() == del::Exit::bad_input);
    BOOST_CHECK(std::string(e.what()).find("--max-nodes") != std::string::npos);
  }
}
