// (a) A free stream in a box stays uniform through the whole run path (conditions, mesh file,
// steady and time-accurate marching, flow.h5), to round-off, and flow.h5 round-trips: a restart
// that has nothing left to do writes back exactly the state it read.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "channel_mesh.hpp"
#include "libdel/fluid/gas.hpp"
#include "run_fixture.hpp"

using namespace del;
using namespace del::flowrun;
using namespace del::flowrun::test;

namespace {

/// Largest |W_i - W_inf| / |W_inf| component-wise scale over all nodes.
double deviation_from(const fluid::State& w, const fluid::FreeStream& fs, double gamma) {
  const Eigen::Matrix<double, 5, 1> ref = fluid::conserved(fs, gamma);
  const double scale = ref.cwiseAbs().maxCoeff();
  return (w.colwise() - ref.array()).abs().maxCoeff() / scale;
}

}  // namespace

BOOST_AUTO_TEST_CASE(free_stream_stays_uniform_and_flow_file_round_trips) {
  TempDir d("free_stream");
  // flat floor, its middle third tagged as the wing (moving wall, at rest)
  const ChannelSpec spec{.nx = 12, .nz = 4, .bump_thickness = 0.0};
  const std::string uuid = write_mesh_file(d.file("mesh.h5"), make_channel(spec));
  const Log log("test", true);

  for (const bool steady : {false, true}) {
    FlowRunOptions o = base_options(d.file("mesh.h5"), d.file(steady ? "steady" : "unsteady"));
    o.steady = steady;
    o.max_steps = 30;
    o.alpha_deg = 0.0;  // along the slip walls: an inclined stream would be turned by them
    const FlowRunSummary s = run_flow_case(o, test_provenance(), log);
    BOOST_TEST(s.end.step == 30);
    const FlowConditions c = resolve_conditions(o);

    const io::InputFile mesh(d.file("mesh.h5"), del::io::schema::mesh);
    const RestartState r = read_restart(s.flow_file, mesh, s.n_nodes);
    // Round-off: each step adds a few ulps of the O(1e5) energy; 30 steps stay below 1e-13.
    const double dev = deviation_from(r.w, c.free_stream(), c.gamma);
    BOOST_TEST_MESSAGE((steady ? "steady" : "time-accurate") << ": free-stream deviation " << dev);
    BOOST_TEST(dev < 1e-13);
    // Force coefficients of a uniform pressure on the wing faces vanish (p - p_inf = 0 to round-off).
    BOOST_TEST(std::abs(s.coef.cl) < 1e-9);
    BOOST_TEST(std::abs(s.coef.cd) < 1e-9);

    // Schema, lineage and units-bearing attributes.
    const io::InputFile flow(s.flow_file, del::io::schema::flow);
    BOOST_TEST(flow.input_uuid("mesh") == uuid);
    BOOST_TEST(flow.root().attr_string("mode") == (steady ? "steady" : "time-accurate"));
    BOOST_TEST(flow.root().attr_double("pressure") == 1.225 * c.speed_of_sound * c.speed_of_sound / 1.4);
    // Air at 288.15 K: a = sqrt(1.4 * 287.05 * 288.15) = 340.29 m/s (ISA sea level).
    BOOST_TEST(std::abs(c.speed_of_sound - 340.29) < 0.01);
    const auto cp = flow.root().read<double>("surface/cp");
    BOOST_TEST(!cp.empty());
    for (const double v : cp) BOOST_TEST(std::abs(v) < 1e-9);
    BOOST_TEST(std::filesystem::exists(d.file(steady ? "steady/flow.xdmf" : "unsteady/flow.xdmf")));

    // Round trip: restarting with nothing left to do (same step limit, time-accurate) or a
    // met drop writes the state back bit for bit.
    if (!steady) {
      FlowRunOptions again = o;
      again.restart = s.flow_file;
      again.run_dir = d.file("again");
      const FlowRunSummary s2 = run_flow_case(again, test_provenance(), log);
      BOOST_TEST(s2.steps_this_run == 0);
      const RestartState r2 = read_restart(s2.flow_file, mesh, s.n_nodes);
      BOOST_TEST((r2.w == r.w).all());
      BOOST_TEST(r2.at.time == r.at.time);
      BOOST_TEST(r2.at.step == 30);
    }
  }
}
