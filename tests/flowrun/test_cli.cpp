// The flow run through a program (flowrun_cli, wired as delrun wires it): exit statuses, the run
// folder's files, and the Cp plot.
#include <boost/test/unit_test.hpp>

#include <filesystem>

#include "channel_mesh.hpp"
#include "run_fixture.hpp"
#include "tests/support/run_program.hpp"

using namespace del::flowrun::test;

namespace {

int run(const std::string& args) { return ::del::test::run_program(std::string(FLOWRUN_CLI) + " " + args); }

}  // namespace

BOOST_AUTO_TEST_CASE(program_exit_statuses_and_run_folder) {
  TempDir d("cli");
  const ChannelSpec spec{.nx = 12, .nz = 3, .bump_thickness = 0.05};
  write_mesh_file(d.file("mesh.h5"), make_channel(spec));
  const std::string base = d.file("mesh.h5") + " --ref-area 0.25 --ref-chord 1 --density 1.2 -o " + d.file("run");
  BOOST_TEST(run(base + " --mach 0 --steady") == 3);
  BOOST_TEST(run(base + " --mach 0.5 --steady --cfl 3") == 3);
  BOOST_TEST(run(base + " --mach 0.5 --steady --gas helium") == 3);
  BOOST_TEST(run(base + " --mach 0.5 --steady --bc 12=slip_wall") == 3);
  BOOST_TEST(run(base + " --mach 0.5 --stedy") == 2);   // usage error
  BOOST_TEST(!std::filesystem::exists(d.file("run")));  // nothing created by refused runs
  const std::string plot = std::string(DEL_SOURCE_DIR) + "/pipelines/plot_cp.py";
  BOOST_TEST(run(base + " --mach 0.5 --steady --max-steps 200 --plot-script " + plot) == 0);
  for (const char* f : {"flow.h5", "flow.xdmf", "history.h5", "cp.png"})
    BOOST_TEST(std::filesystem::exists(d.path() / "run" / f), f << " missing from the run folder");
}
