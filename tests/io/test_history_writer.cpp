// The live history file: rows reach the disk at the flush cadence (so a killed run keeps them),
// a resumed run cuts the history back to its checkpoint and continues it.
#include <boost/test/unit_test.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "libdel/io/history_writer.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

using namespace del::io;

namespace {
const Provenance prov{"test", "test", ""};
const HistoryLayout layout{{"time", "x"}, 3, 3, 1.0, 5.0};
}  // namespace

BOOST_AUTO_TEST_CASE(a_killed_writer_keeps_what_it_flushed) {
  const del::test::TempDir dir("hist");
  const auto path = dir.file("history.h5");
  const pid_t pid = fork();
  if (pid == 0) {
    HistoryWriter w(path, layout, prov, {}, 10);
    for (int i = 0; i < 25; ++i) w.add_series(std::vector<double>{1.0 * i, 2.0 * i});
    _exit(0);  // as kill -9: no destructor, no final flush
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const auto ended = del::test::decode_wait_status(status);
  BOOST_REQUIRE_MESSAGE(ended.exited() && ended.exit_code == 0, "the writing child: " << ended.describe());
  {
    InputFile in(path, schema::history);
    del::h5::Dims d;
    const auto v = in.root().read<double>("series", {0, 2}, &d);
    BOOST_TEST(d[0] == 20u);  // two flushes of 10 rows; the last 5 were still buffered
    BOOST_TEST(v[2 * 19 + 1] == 38.0);
  }
}

BOOST_AUTO_TEST_CASE(resume_cuts_back_to_the_checkpoint) {
  const del::test::TempDir dir("hist");
  const auto path = dir.file("history.h5");
  {
    HistoryWriter w(path, layout, prov, {}, 4);
    for (int i = 0; i < 30; ++i) {
      w.add_series(std::vector<double>{1.0 * i, -1.0 * i});
      if (i % 5 == 0) w.add_state(i, std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
    }
  }
  {
    auto w = HistoryWriter::resume(path, 12, 3);  // checkpoint after 12 steps, 3 state samples
    BOOST_TEST(w.series_rows() == 12u);
    BOOST_TEST(w.state_rows() == 3u);
    w.add_series(std::vector<double>{99, 99});
  }
  InputFile in(path, schema::history);
  del::h5::Dims d;
  const auto v = in.root().read<double>("series", {0, 2}, &d);
  BOOST_TEST(d[0] == 13u);
  BOOST_TEST(v[2 * 11] == 11.0);
  BOOST_TEST(v[2 * 12] == 99.0);
  BOOST_TEST(in.root().open_group("state").dims("velocity")[0] == 3u);
  BOOST_TEST(in.root().attr_double("first_bending_hz") == 5.0);
}
