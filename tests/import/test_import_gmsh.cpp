// The Gmsh route of docs/mesh-import.md on the FX-35 tiny case: advfront exports the closed
// tagged tunnel surface around wingmesh's wing, `gmsh -3` fills it keeping that surface, and
// advfront --import takes the volume with its wing.h5: the wing nodes match (first, in wing.h5
// order, coordinates exact) and a short steady rigid-wing run on the imported mesh converges.
// Gmsh's own converter then writes the same mesh as 2.2 / 4.1, ASCII / binary, and every one
// imports to the same mesh.h5 (files from a writer other than ours). Reported skipped (a
// Boost.Test precondition), not passed, when gmsh is not installed.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "tests/import/cli_fixture.hpp"

using namespace importtest;

namespace {

/// The precondition of the test: gmsh on the PATH. Without it the test is reported skipped, with
/// this message, not passed.
boost::test_tools::assertion_result have_gmsh(boost::unit_test::test_unit_id) {
  boost::test_tools::assertion_result found(run_program("which gmsh > /dev/null 2>&1") == 0);
  found.message() << "gmsh is not installed (pipelines/install-deps.sh installs it)";
  return found;
}

/// Gmsh script: the MEDIT references (face tags) are the discrete surfaces' numbers.
void write_geo(const std::string& path, const std::string& surface) {
  std::ofstream g(path);
  g << "Merge \"" << surface << "\";\n"
    << "Surface Loop(1) = Surface{:};\nVolume(1) = {1};\n"
    << "Physical Surface(\"wing\") = {1};\nPhysical Surface(\"inflow\") = {2};\nPhysical Surface(\"outflow\") = {3};\n"
    << "Physical Surface(\"root_wall\") = {4};\nPhysical Surface(\"far_wall\") = {5};\n"
    << "Physical Surface(\"floor\") = {6};\nPhysical Surface(\"ceiling\") = {7};\nPhysical Volume(\"fluid\") = {1};\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(gmsh_volume_of_the_fx35_tiny_surface, *boost::unit_test::precondition(have_gmsh)) {
  TempDir d("gmsh");
  make_fx35_tiny(d, "--export-surface " + d.file("tunnel.mesh"));
  write_geo(d.file("tunnel.geo"), d.file("tunnel.mesh"));
  BOOST_REQUIRE_EQUAL(run_program("gmsh -3 -v 2 " + d.file("tunnel.geo") + " -format msh41 -o " + d.file("vol.msh") +
                                  " > " + d.file("gmsh.log") + " 2>&1"),
                      0);
  const std::string w = d.file("wing.h5"), imp = d.file("imported.h5");
  BOOST_REQUIRE_EQUAL(run_program(bin + "/advfront --import " + d.file("vol.msh") + " " + w + " -o " + imp), 0);
  const del::io::InputFile mesh(imp, del::io::schema::mesh), wing(w, del::io::schema::wing);
  mesh.require_made_from("wing", wing);
  const auto wn = wing.root().read<double>("surface/nodes", {0, 3});
  const auto x = mesh.root().read<double>("nodes", {0, 3});
  const auto tags = mesh.root().read<std::int32_t>("boundary/tags");
  BOOST_TEST(mesh.root().attr_int("n_fixed_nodes") == static_cast<std::int64_t>(wn.size() / 3));
  BOOST_TEST(mesh.root().attr_string("fixed_block") == "wing");
  for (std::size_t i = 0; i < wn.size(); ++i) BOOST_REQUIRE_EQUAL(x[i], wn[i]);
  // Gmsh keeps the surface's coordinates to its 16 written digits: the match is within 1e-14 m
  // of the 1 m root chord (the stated tolerance is 1e-9 of the wing's size).
  BOOST_TEST(mesh.root().attr_double("import.wing_match_distance") < 1e-14);
  // All seven tags arrive by their names.
  for (int t = 1; t <= 7; ++t) BOOST_TEST(std::count(tags.begin(), tags.end(), t) > 0, "tag " << t);
  BOOST_TEST_MESSAGE("gmsh tiny volume: " << x.size() / 3 << " nodes, " << mesh.root().attr_int("n_tets") << " tets, "
                                          << mesh.root().attr_int("import.reoriented_cells") << " cells re-oriented");
  // Without physical groups (gmsh -save_all) the triangles carry their entity numbers, the
  // MEDIT references 1..7, which are the tags themselves.
  {
    std::ofstream g(d.file("plain.geo"));
    g << "Merge \"" << d.file("tunnel.mesh") << "\";\nSurface Loop(1) = Surface{:};\nVolume(1) = {1};\n";
  }
  BOOST_REQUIRE_EQUAL(
      run_program("gmsh -3 -v 0 -save_all " + d.file("plain.geo") + " -format msh22 -o " + d.file("plain.msh")), 0);
  BOOST_REQUIRE_EQUAL(
      run_program(bin + "/advfront -q --import " + d.file("plain.msh") + " " + w + " -o " + d.file("plain.h5")), 0);
  {
    const del::io::InputFile p(d.file("plain.h5"), del::io::schema::mesh);
    const auto pt = p.root().read<std::int32_t>("boundary/tags");
    for (int t = 1; t <= 7; ++t)
      BOOST_TEST(std::count(pt.begin(), pt.end(), t) == std::count(tags.begin(), tags.end(), t), "tag " << t);
  }
  // Gmsh's converter writes the four Gmsh variants; each imports to the same mesh.h5 arrays.
  const auto t0 = mesh.root().read<std::int32_t>("tets");
  for (const auto& [fmt, bin_flag] : std::vector<std::pair<std::string, std::string>>{
           {"msh22", ""}, {"msh22", " -bin"}, {"msh41", ""}, {"msh41", " -bin"}}) {
    const std::string f = d.file(fmt + (bin_flag.empty() ? "a" : "b") + ".msh");
    BOOST_REQUIRE_EQUAL(run_program("gmsh -v 0 " + d.file("vol.msh") + " -save -format " + fmt + bin_flag + " -o " + f),
                        0);
    const std::string h = f + ".h5";
    BOOST_REQUIRE_EQUAL(run_program(bin + "/advfront -q --import " + f + " " + w + " -o " + h), 0);
    const del::io::InputFile g(h, del::io::schema::mesh);
    BOOST_TEST(g.root().read<double>("nodes") == mesh.root().read<double>("nodes"), f);
    BOOST_TEST(g.root().read<std::int32_t>("tets") == t0, f);
    BOOST_TEST(g.root().read<std::int32_t>("boundary/tags") == tags, f);
  }
  // A short steady rigid-wing run converges: the density residual drops by 1e-4 within 1000
  // steps (measured: 183 steps on this 574-node Gmsh mesh with Gmsh 4.8.4; a run that does not
  // converge stalls above 1e-3, as the tiny advfront mesh does at 5e-3, docs/run-folder.md).
  const std::string run = d.file("run");
  BOOST_REQUIRE_EQUAL(run_program(bin + "/delrun " + imp + " " + w +
                                  " --steady --mach 0.93 --density 0.08 --residual-drop 1e-4 "
                                  "--max-steps 1000 -q -o " +
                                  run),
                      0);
  const del::io::InputFile flow(run + "/flow.h5", del::io::schema::flow);
  BOOST_TEST(flow.root().attr_string("status") == "converged");
  BOOST_TEST_MESSAGE("steady run: " << flow.root().attr_int("step") << " steps, residual "
                                    << flow.root().attr_double("residual") / flow.root().attr_double("residual_first")
                                    << " of the first, CL " << flow.root().attr_double("CL") << ", CD "
                                    << flow.root().attr_double("CD"));
}
