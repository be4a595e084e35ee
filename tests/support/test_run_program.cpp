// run_program and its relatives on a child whose ending is known (signal_child): exit codes and
// both outputs come back as they are, and a child killed by a signal is reported as killed, by
// the signal's name, never as an exit code.
#include <boost/test/unit_test.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

using namespace del::test;

namespace {
const std::string child = SIGNAL_CHILD;

/// True when `f` throws KilledBySignal for `signal` with the signal's name in its message.
template <class F>
bool killed_by(F&& f, int signal) {
  try {
    f();
  } catch (const KilledBySignal& e) {
    BOOST_TEST_MESSAGE("reported: " << e.what());
    return e.signal() == signal && std::string(e.what()).find(signal_name(signal)) != std::string::npos;
  }
  return false;
}
}  // namespace

BOOST_AUTO_TEST_CASE(exit_codes_and_outputs_come_back) {
  std::string out, err;
  BOOST_TEST(run_program(child + " exit 0", &err, &out) == 0);
  BOOST_TEST(out == "to stdout\n");
  BOOST_TEST(err == "to stderr\n");
  BOOST_TEST(run_program(child + " exit 3") == 3);
  const ProgramRun r = capture_program(child + " exit 4");
  BOOST_TEST(r.status == 4);
  BOOST_TEST(r.out == "to stdout\n");
  BOOST_TEST(r.err == "to stderr\n");
  // The command's own redirections apply.
  const TempDir d("support");
  BOOST_TEST(run_program(child + " exit 0 > " + d.file("o.txt") + " 2>&1", &err, &out) == 0);
  BOOST_TEST(out.empty());
  BOOST_TEST(read_text(d.file("o.txt")) == "to stdout\nto stderr\n");
  BOOST_TEST(run_program("no-such-program-here") == 127);
}

BOOST_AUTO_TEST_CASE(a_child_killed_by_a_signal_is_reported_by_name) {
  for (const auto& [how, signal] : {std::pair{"segv", SIGSEGV}, std::pair{"kill", SIGKILL}}) {
    const ProcessStatus s = run_process(child + " " + how);
    BOOST_TEST(!s.exited(), how);
    BOOST_TEST(s.signal == signal, how);
    BOOST_TEST(s.exit_code == -1, how);
    BOOST_TEST(s.describe().find(signal_name(signal)) != std::string::npos, s.describe());
    // run_program does not return an exit code for it: it throws, naming the signal.
    BOOST_TEST(killed_by([&] { (void)run_program(child + " " + how); }, signal), how);
  }
  // The killed child's stderr is part of the report.
  try {
    (void)run_program(child + " segv");
    BOOST_ERROR("no KilledBySignal");
  } catch (const KilledBySignal& e) {
    BOOST_TEST(std::string(e.what()).find("about to die") != std::string::npos, e.what());
  }
  BOOST_TEST(signal_name(SIGSEGV) == "SIGSEGV");
  BOOST_TEST(signal_name(SIGKILL) == "SIGKILL");
}

BOOST_AUTO_TEST_CASE(a_background_child_stopped_by_a_signal) {
  ChildProcess p(child + " sleep");
  p.send(SIGTERM);
  const ProcessStatus s = p.wait();
  BOOST_TEST(s.signal == SIGTERM);
  BOOST_TEST(p.wait().signal == SIGTERM);  // a second wait gives the same status
  ChildProcess q(child + " exit 5");
  BOOST_TEST(q.wait().exit_code == 5);
}

BOOST_AUTO_TEST_CASE(temp_dir_is_unique_and_removed) {
  std::filesystem::path kept;
  {
    const TempDir a("support"), b("support");
    BOOST_TEST(a.path() != b.path());
    BOOST_TEST(std::filesystem::is_directory(a.path()));
    std::ofstream(a.file("x.txt")) << "x";
    BOOST_TEST(read_text(a.file("x.txt")) == "x");
    kept = a.path();
  }
  BOOST_TEST(!std::filesystem::exists(kept));
}
