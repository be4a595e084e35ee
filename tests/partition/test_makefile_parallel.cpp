// Makefile.runs with NP ranks per run (make -n, nothing is run): NP = 1 starts delrun directly
// with no launcher and no partition; NP = 2 makes one partition per mesh and rank count and
// hands it to every flow and coupled delrun of the matrix under $(LAUNCH); GHOST and LAUNCH are
// honoured; the plate-only run stays serial.
#include <boost/test/unit_test.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

// The command lines `make -n` prints for `target` with `vars`, in a fresh OUT folder.
std::vector<std::string> dry_run(const std::string& target, const std::string& vars, const std::string& out) {
  const std::string cmd = "make --no-print-directory -s -n -C " + std::string(DEL_SOURCE_DIR) + " -f Makefile.runs " +
                          target + " OUT=" + out + " BUILD=" + DEL_BIN_DIR + "/.. " + vars;
  std::string stdout_text, err;
  const int status = del::test::run_program(cmd, &err, &stdout_text);
  BOOST_REQUIRE_MESSAGE(status == 0, cmd << ": exit " << status << "\n" << err);
  std::vector<std::string> lines;
  std::istringstream is(stdout_text);
  for (std::string l; std::getline(is, l);) lines.push_back(l);
  return lines;
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Lines that run a program of the build (`.../bin/<program> `), with or without a launcher.
std::vector<std::string> runs_of(const std::vector<std::string>& lines, const std::string& program) {
  std::vector<std::string> out;
  for (const auto& l : lines)
    if (has(l, "/bin/" + program + " ")) out.push_back(l);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(serial_by_default) {
  const del::test::TempDir d("mk-np1");
  const auto lines = dry_run("matrix", "", d.file("out"));
  const auto delruns = runs_of(lines, "delrun");
  BOOST_TEST(delruns.size() == 4u);  // the steady start and the 3 points of the default matrix
  for (const auto& l : delruns) {
    BOOST_TEST(!has(l, "mpirun"), l);
    BOOST_TEST(!has(l, "--partition"), l);
    BOOST_TEST(l.rfind(std::string(DEL_BIN_DIR) + "/../bin/delrun ", 0) == 0, l);
  }
  BOOST_TEST(runs_of(lines, "partition").empty());
}

BOOST_AUTO_TEST_CASE(two_ranks_one_partition_for_the_matrix) {
  const del::test::TempDir d("mk-np2");
  const std::string out = d.file("out");
  const auto lines = dry_run("matrix", "NP=2", out);
  const auto parts = runs_of(lines, "partition");
  BOOST_REQUIRE(parts.size() == 1u);  // once per mesh and rank count, reused by every point
  const std::string part = out + "/fx35-tdt-tiny/mesh-tiny-part-2x1.h5";
  BOOST_TEST(has(parts[0], "--parts 2 --ghost-layers 1 -o " + part), parts[0]);
  const auto delruns = runs_of(lines, "delrun");
  BOOST_TEST(delruns.size() == 4u);
  for (const auto& l : delruns) {
    BOOST_TEST(l.rfind("mpirun -n 2 ", 0) == 0, l);
    BOOST_TEST(has(l, "--partition " + part + " "), l);
  }
  // The partition is made before the first run that reads it.
  std::size_t at_part = lines.size(), at_first_run = lines.size();
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (has(lines[k], "/bin/partition ") && at_part == lines.size()) at_part = k;
    if (has(lines[k], "/bin/delrun ") && at_first_run == lines.size()) at_first_run = k;
  }
  BOOST_TEST(at_part < at_first_run);
}

BOOST_AUTO_TEST_CASE(launcher_and_ghost_layers) {
  const del::test::TempDir d("mk-launch");
  const std::string out = d.file("out");
  const auto lines = dry_run("flow", "NP=4 GHOST=4 'LAUNCH=srun -n 4'", out);
  const auto parts = runs_of(lines, "partition");
  BOOST_REQUIRE(parts.size() == 1u);
  BOOST_TEST(has(parts[0], "--parts 4 --ghost-layers 4 -o " + out + "/fx35-tdt-coarse/mesh-tiny-part-4x4.h5"),
             parts[0]);
  const auto delruns = runs_of(lines, "delrun");
  BOOST_REQUIRE(delruns.size() == 1u);
  BOOST_TEST(delruns[0].rfind("srun -n 4 ", 0) == 0, delruns[0]);
  BOOST_TEST(has(delruns[0], "--partition " + out + "/fx35-tdt-coarse/mesh-tiny-part-4x4.h5"), delruns[0]);
  // The plate alone has no mesh to partition: serial whatever NP says.
  const auto plate = runs_of(dry_run("response", "NP=4", out), "delrun");
  BOOST_REQUIRE(plate.size() == 1u);
  BOOST_TEST(plate[0].rfind(std::string(DEL_BIN_DIR) + "/../bin/delrun ", 0) == 0, plate[0]);
  BOOST_TEST(!has(plate[0], "--partition"), plate[0]);
}
