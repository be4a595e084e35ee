// (d) A time-accurate run restarted from its flow.h5 continues exactly as the uninterrupted run
// (bit for bit: the state, the clock and the history rows), and a flow that blows up stops
// naming the step after saving the last good state.
#include <boost/test/unit_test.hpp>

#include "channel_mesh.hpp"
#include "libdel/core/error.hpp"
#include "libdel/io/h5.hpp"
#include "run_fixture.hpp"

using namespace del;
using namespace del::flowrun;
using namespace del::flowrun::test;

namespace {

std::vector<double> series(const std::string& history) {
  const auto f = h5::File::open_read(history);
  return f.root().read<double>("series");
}

}  // namespace

BOOST_AUTO_TEST_CASE(restart_continues_bit_for_bit) {
  TempDir d("restart");
  // the flow is not uniform: every step changes the state
  const ChannelSpec spec{.nx = 16, .nz = 4, .bump_thickness = 0.08};
  write_mesh_file(d.file("mesh.h5"), make_channel(spec));
  const Log log("test", true);
  const io::InputFile mesh(d.file("mesh.h5"), del::io::schema::mesh);

  FlowRunOptions full = base_options(d.file("mesh.h5"), d.file("full"));
  full.mach = 0.7;
  full.max_steps = 24;
  const FlowRunSummary a = run_flow_case(full, test_provenance(), log);

  FlowRunOptions first = full;
  first.run_dir = d.file("split");
  first.max_steps = 11;
  (void)run_flow_case(first, test_provenance(), log);
  FlowRunOptions second = full;
  second.run_dir = d.file("split");
  second.restart = d.file("split/flow.h5");
  const FlowRunSummary b = run_flow_case(second, test_provenance(), log);
  BOOST_TEST(b.steps_this_run == 13);

  const RestartState ra = read_restart(a.flow_file, mesh, a.n_nodes), rb = read_restart(b.flow_file, mesh, b.n_nodes);
  const fluid::State w0 = fluid::uniform_state(a.n_nodes, resolve_conditions(full).free_stream(), 1.4);
  BOOST_TEST((ra.w - w0).abs().maxCoeff() > 1e-3);  // the flow did evolve
  BOOST_TEST((ra.w == rb.w).all());                 // bit for bit
  BOOST_TEST(ra.at.time == rb.at.time);
  BOOST_TEST(ra.at.step == 24);
  BOOST_TEST(rb.at.step == 24);
  // The history in the restarted folder is the uninterrupted one, row for row.
  const auto ha = series(d.file("full/history.h5")), hb = series(d.file("split/history.h5"));
  BOOST_TEST(ha.size() == 24u * 6u);
  BOOST_TEST((ha == hb));
}

BOOST_AUTO_TEST_CASE(a_blow_up_saves_the_last_good_state_and_names_the_step) {
  TempDir d("blowup");
  FlowRunOptions o = channel_run(d, 12, 4, 0.1);
  const Log log("test", true);
  o.mach = 0.8;
  o.max_steps = 200;
  o.dt =
      1e-3;  // about four times the stable step of this mesh (dx = 0.125 m in x, dz = 0.25 m; |u| + a = 612 m/s): must blow up
  try {
    (void)run_flow_case(o, test_provenance(), log);
    BOOST_ERROR("an unstable step did not blow up");
  } catch (const Error& e) {
    const std::string msg = e.what();
    BOOST_TEST_MESSAGE("blow-up: " << msg);
    BOOST_TEST(static_cast<int>(e.code()) == 1);
    BOOST_TEST(msg.find("at step") != std::string::npos);
    BOOST_TEST(msg.find("node") != std::string::npos);
    BOOST_TEST(msg.find("flow.h5") != std::string::npos);
    const io::InputFile flow(d.file("run/flow.h5"), del::io::schema::flow);
    BOOST_TEST(flow.root().attr_string("status") == "diverged");
    const long saved = flow.root().attr_int("step");
    BOOST_TEST(msg.find("at step " + std::to_string(saved + 1)) != std::string::npos);
    // The saved state is physical (it is the one before the failing step).
    const auto w = flow.root().read<double>("flow/density");
    const auto p = flow.root().read<double>("flow/pressure");
    for (std::size_t i = 0; i < w.size(); ++i) {
      BOOST_TEST(w[i] > 0);
      BOOST_TEST(p[i] > 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_duration_ends_exactly_on_time) {
  TempDir d("duration");
  FlowRunOptions o = channel_run(d, 8, 2, 0.05);
  const Log log("test", true);
  o.max_steps = 0;
  o.duration = 3.7e-3;  // s; the stable step here is ~4e-4 s, so ~10 steps with a shortened last one
  const FlowRunSummary s = run_flow_case(o, test_provenance(), log);
  BOOST_TEST(s.end.status == "end-time");
  BOOST_TEST(s.end.time == 3.7e-3);
  BOOST_TEST(s.end.step > 3);
}
