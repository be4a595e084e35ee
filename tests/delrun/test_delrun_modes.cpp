// delrun as a user drives it, through both of its modes on the FX-35 chain: wingmesh, advfront
// (tunnel, tiny), delrun flow run (steady, converged) and the structure-only run; and the
// refusals that keep a user from mixing the modes' inputs.
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>

#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

using del::test::run_program;

BOOST_AUTO_TEST_CASE(flow_and_structure_modes) {
  const del::test::TempDir d("delrun");
  const std::string bin = DEL_BIN_DIR, w = d.file("wing.h5"), m = d.file("mesh.h5"), modes = d.file("modes.h5");
  BOOST_REQUIRE(
      run_program(bin + "/wingmesh " DEL_SOURCE_DIR "/data/wings/fx35-tdt.toml --resolution tiny -q -o " + w) == 0);
  BOOST_REQUIRE(run_program(bin + "/advfront " + w + " --resolution tiny -q -o " + m) == 0);
  BOOST_REQUIRE(run_program(bin + "/modes " + w + " -q -o " + modes) == 0);
  const std::string run = d.file("flow");
  std::string err;
  BOOST_REQUIRE(run_program(bin + "/delrun " + m + " " + w +
                                " --steady --mach 0.93 --density 0.08 --residual-drop 1e-5 --max-steps 3000 -q -o " +
                                run,
                            &err) == 0);
  const del::io::InputFile flow(run + "/flow.h5", del::io::schema::flow);
  const del::io::InputFile mesh(m, del::io::schema::mesh);
  BOOST_TEST(flow.input_uuid("mesh") == mesh.uuid());
  // A symmetric wing at zero incidence carries no lift in the continuum; on this tiny mesh, whose
  // upper and lower halves are not mirror images, the converged CL is a discretisation error.
  // Bound 0.005: with the wing's lift slope of ~3.2 /rad (DATCOM) that is an apparent incidence
  // of 0.09 deg (measured CL 9.5e-4 at a residual drop of 1e-5, 341 steps).
  BOOST_TEST(flow.root().attr_string("status") == "converged");
  const auto cl = flow.root().attr_double("CL");
  BOOST_TEST(std::abs(cl) < 0.005, "CL " << cl);
  // Mixed-up inputs and conditions are refused before any work.
  BOOST_TEST(run_program(bin + "/delrun " + m + " " + w + " --steady --mach -1 --density 0.08 -o " + d.file("bad"),
                         &err) == 3);
  BOOST_TEST(err.find("mach") != std::string::npos, err);
  BOOST_TEST(run_program(bin + "/delrun --structure-only " + w + " -o " + d.file("s"), &err) == 3);
  BOOST_TEST(err.find("needs wing.h5 and modes.h5") != std::string::npos, err);
  BOOST_TEST(run_program(bin + "/delrun --structure-only " + w + " " + modes + " --duration 0.001 -q -o " + d.file("s"),
                         &err) == 0);
  BOOST_TEST(fs::exists(d.path() / "s" / "history.h5"));
}
