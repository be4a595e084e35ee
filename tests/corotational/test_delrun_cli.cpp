// `delrun --structure-only` end to end: a tiny case runs, its history has the documented columns,
// modal-ke + classify call an undamped small kick neutral, bad input exits 3, SIGTERM exits 4
// with the history flushed.
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "libdel/io/h5.hpp"
#include "tests/corotational/wing_fixture.hpp"
#include "tests/structure/plate_cases.hpp"
#include "tests/support/run_program.hpp"

using namespace del;
namespace fs = std::filesystem;

namespace {

const corotational::testing::WingFiles& files() {
  static const corotational::testing::WingFiles f("delrun_cli", 3, 3, 4);
  return f;
}

// Runs a program of the build, its stderr appended to stderr.txt (last_error reads it).
int run(const std::string& args) {
  return test::run_program(std::string(DEL_BIN_DIR) + "/" + args + " 2>> " + (files().dir / "stderr.txt").string());
}

std::string last_error() {
  std::ifstream in(files().dir / "stderr.txt");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

BOOST_AUTO_TEST_CASE(tiny_run_history_and_neutral_verdict) {
  const auto& f = files();
  const std::string out = (f.dir / "run").string();
  BOOST_TEST(run("delrun -q --structure-only " + f.wing + " " + f.modes + " -o " + out +
                 " --kick-mode 1B --kick-velocity 0.01 --cycles 12 --state-every 20") == 0);
  const std::string hist = out + "/history.h5";
  const auto h = h5::File::open_read(hist);
  const auto cols = h.root().read_strings("series_columns");
  const std::vector<std::string> documented = {
      "time",     "step",     "dt",         "tip_le_u",  "tip_le_v",       "tip_le_w",      "tip_te_u",
      "tip_te_v", "tip_te_w", "tip_plunge", "tip_pitch", "kinetic_energy", "strain_energy", "external_work"};
  BOOST_TEST(cols == documented, boost::test_tools::per_element());
  BOOST_TEST(h.root().attr_double("first_bending_hz") > 0);
  BOOST_TEST(h.root().attr_string("schema").rfind("del.history/", 0) == 0);
  BOOST_TEST(run("modal-ke -q " + hist + " " + f.modes + " -o " + (f.dir / "mke.h5").string() + " --modes 4") == 0);
  BOOST_TEST(
      run("classify -q " + hist + " " + (f.dir / "mke.h5").string() + " -o " + (f.dir / "verdict.json").string()) == 0);
  std::ifstream v(f.dir / "verdict.json");
  const std::string text((std::istreambuf_iterator<char>(v)), std::istreambuf_iterator<char>());
  BOOST_TEST_MESSAGE("verdict: " << text.substr(0, 200));
  BOOST_TEST(text.find("\"neutral\"") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_input_exits_3) {
  const auto& f = files();
  const std::string base = " -o " + (f.dir / "bad").string() + " --cycles 0.1";
  BOOST_TEST(run("delrun -q --structure-only " + f.other + " " + f.modes + base) == 3);
  BOOST_TEST(last_error().find("made from") != std::string::npos, last_error());
  BOOST_TEST(run("delrun -q --structure-only " + f.wing + " " + f.modes + base + " --kick-mode 5Z") == 3);
  BOOST_TEST(last_error().find("5Z") != std::string::npos, last_error());
  BOOST_TEST(run("delrun -q --structure-only " + f.wing + " " + f.modes + base + " --safety 2") == 3);
  BOOST_TEST(run("delrun -q --structure-only " + f.wing + " " + f.modes + base + " --kick-velocity -1") == 3);
  BOOST_TEST(run("delrun -q " + f.wing + " " + f.modes + base) == 3);                   // no mode chosen
  BOOST_TEST(run("delrun -q --structure-only " + f.modes + " " + f.wing + base) == 3);  // swapped schemas
}

BOOST_AUTO_TEST_CASE(sigterm_stops_with_exit_4_and_a_readable_history) {
  const auto& f = files();
  const std::string out = (f.dir / "stopped").string();
  test::ChildProcess delrun(std::string(DEL_BIN_DIR) + "/delrun -q --structure-only " + f.wing + " " + f.modes +
                            " -o " + out + " --cycles 100000");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  delrun.send(SIGTERM);
  const test::ProcessStatus status = delrun.wait();
  BOOST_TEST(status.exited());
  BOOST_TEST(status.exit_code == 4);
  const auto h = h5::File::open_read(out + "/history.h5");
  BOOST_TEST(h.root().dims("series").at(0) > 1u);
}
