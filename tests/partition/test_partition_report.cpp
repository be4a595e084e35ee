// The partition report: its counts are the partition's own (RankPart sizes, send lists, cells
// touching owned nodes counted by hand), the ghost share grows with the slab count, the halo
// schedule counts the exchanges of libdel/fluid/flow_solver.cpp, and bad slab lists are refused.
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>
#include <random>

#include "libdel/core/error.hpp"
#include "libdel/parallel/partition_report.hpp"
#include "tests/support/kuhn_tets.hpp"

using namespace del;

namespace {
// A box of nx x ny x nz cubes, longest along y (the slab direction), perturbed inside.
void box(int nx, int ny, int nz, Points3& x, Tets& t) {
  auto id = [&](int i, int j, int k) { return static_cast<Index>(i + (nx + 1) * (j + (ny + 1) * k)); };
  x.resize((nx + 1) * (ny + 1) * (nz + 1), 3);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool inner = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
        x.row(id(i, j, k)) << i + (inner ? u(gen) : 0), j + (inner ? u(gen) : 0), k + (inner ? u(gen) : 0);
      }
  t = test::kuhn_tets(nx, ny, nz, id);
}
}  // namespace

BOOST_AUTO_TEST_CASE(report_counts_are_the_partitions_own) {
  Points3 x;
  Tets t;
  box(4, 16, 4, x, t);
  for (auto [layers, mode] : {std::pair{1, par::HaloMode::per_use}, std::pair{4, par::HaloMode::per_use},
                              std::pair{4, par::HaloMode::per_stage}}) {
    const auto s = par::halo_schedule(layers, 3, true, mode);
    for (int parts : {2, 3, 4}) {
      const auto p = par::partition_slabs(x, t, parts, layers);
      const auto r = par::report_partition(p, static_cast<Index>(t.rows()), s);
      BOOST_REQUIRE(r.slabs.size() == static_cast<std::size_t>(parts));
      Index owned = 0, sent = 0, sent_max = 0;
      for (int k = 0; k < parts; ++k) {
        const auto& rp = p.ranks[static_cast<std::size_t>(k)];
        const auto& sl = r.slabs[static_cast<std::size_t>(k)];
        BOOST_TEST(sl.owned == rp.n_owned());
        BOOST_TEST(sl.ghosts == rp.n_local() - rp.n_owned());
        BOOST_TEST(sl.ghost_share == double(sl.ghosts) / double(sl.owned));
        BOOST_TEST(sl.sent_nodes == static_cast<Index>(rp.send.size()));
        BOOST_TEST(sl.neighbours == static_cast<int>(rp.neighbours.size()));
        // Cells computed: per use, the tets with an owned node, counted here from the global mesh;
        // per stage, every tet of the part.
        Index expect = 0;
        if (mode == par::HaloMode::per_use) {
          for (Eigen::Index e = 0; e < t.rows(); ++e) {
            bool touches = false;
            for (int a = 0; a < 4; ++a) touches = touches || p.owner[static_cast<std::size_t>(t(e, a))] == k;
            expect += touches;
          }
        } else {
          expect = static_cast<Index>(rp.tet_global.size());
        }
        BOOST_TEST(sl.tets_computed == expect);
        owned += sl.owned;
        sent += sl.sent_nodes;
        sent_max = std::max(sent_max, sl.sent_nodes);
      }
      BOOST_TEST(owned == static_cast<Index>(x.rows()));
      // What is sent is what the others receive: the ghosts of all ranks.
      Index ghosts = 0;
      for (const auto& sl : r.slabs) ghosts += sl.ghosts;
      BOOST_TEST(sent == ghosts);
      BOOST_TEST(r.sent_nodes_total == sent);
      BOOST_TEST(r.state_doubles_max() == 5 * sent_max);
      BOOST_TEST(r.step_bytes_total() == 8.0 * double(sent) * (5 * s.state_per_step() + s.scalar_per_step()));
      BOOST_TEST(r.owned.min <= r.owned.mean);
      BOOST_TEST(r.owned.mean <= r.owned.max);
      BOOST_TEST(r.owned.max - r.owned.min <= 1.0);  // equal node counts within one
      BOOST_TEST(r.work.max >= 1.0);                 // a rank computes at least its share of cells
    }
  }
}

BOOST_AUTO_TEST_CASE(ghost_share_grows_with_slab_count) {
  Points3 x;
  Tets t;
  box(4, 24, 4, x, t);
  const auto s = par::halo_schedule(1, 3, true);
  double last = 0, last_work = 0;
  for (int parts : {2, 3, 4, 6, 8}) {
    const auto r = par::report_partition(par::partition_slabs(x, t, parts, 1), static_cast<Index>(t.rows()), s);
    BOOST_TEST(r.ghost_share.mean > last, parts << " slabs: ghost share " << r.ghost_share.mean << " after " << last);
    BOOST_TEST(r.work.max > last_work);
    last = r.ghost_share.mean;
    last_work = r.work.max;
  }
  // 2 slabs of a 5 x 25 x 5 grid: each owns about 12.5 planes of 25 nodes and receives at least
  // one plane (the Kuhn edges reach one plane in y), 25 / 312 = 0.08; the perturbed interior
  // makes the cut ragged, so parts of a second plane too, at most 50 / 312 = 0.16.
  const auto r2 = par::report_partition(par::partition_slabs(x, t, 2, 1), static_cast<Index>(t.rows()), s);
  BOOST_TEST(r2.ghost_share.mean > 0.08);
  BOOST_TEST(r2.ghost_share.mean < 0.16);
}

BOOST_AUTO_TEST_CASE(halo_schedule_counts_the_solvers_exchanges) {
  // L = 1, 3 sweeps, moving mesh: stages 1-2 state + Laplacian + 3 corrections, stages 3-5 state
  // + 3 corrections, 2 at the step start (time step, start mass product): 10 + 12 + 2 = 24; the
  // sensor twice.
  const auto a = par::halo_schedule(1, 3, true);
  BOOST_TEST(a.state_stage12 == 5);
  BOOST_TEST(a.state_stage345 == 4);
  BOOST_TEST(a.state_per_step() == 24);
  BOOST_TEST(a.scalar_per_step() == 2);
  BOOST_TEST(par::halo_schedule(1, 3, false).state_per_step() == 23);
  BOOST_TEST(par::halo_schedule(1, 0, true).state_per_step() == 2 * 2 + 3 + 2);
  // Per use, more layers change the messages, not their count.
  BOOST_TEST(par::halo_schedule(4, 3, true).state_per_step() == 24);
  BOOST_TEST(par::halo_schedule(4, 3, true).scalar_per_step() == 2);
  // Per stage, L = 4: the residual is right on layers 0..2, sweeps 1 and 2 use layers 1 and 0,
  // sweep 3 needs the correction again: 2 per stage. Two sweeps or the lumped mass: once.
  const auto per_stage = par::HaloMode::per_stage;
  BOOST_TEST(par::halo_schedule(4, 3, true, per_stage).state_per_step() == 10);
  BOOST_TEST(par::halo_schedule(4, 2, true, per_stage).state_per_step() == 5);
  BOOST_TEST(par::halo_schedule(4, 0, true, per_stage).state_per_step() == 5);
  BOOST_TEST(par::halo_schedule(4, 3, true, per_stage).scalar_per_step() == 0);
  // L = 2: the residual is right on the owned nodes only; sweep 1 needs the correction, which is
  // then right on layers 0..1, so sweep 2 does not and sweep 3 does: 3 per stage.
  BOOST_TEST(par::halo_schedule(2, 3, true, per_stage).state_per_step() == 5 * 3);
  BOOST_CHECK_THROW(par::halo_schedule(5, 3, true), Error);
  BOOST_CHECK_THROW(par::halo_schedule(1, 3, true, per_stage), Error);  // the dissipation reaches two edges
}

BOOST_AUTO_TEST_CASE(slab_count_lists) {
  BOOST_TEST(par::parse_slab_counts("4,8,16") == (std::vector<int>{4, 8, 16}));
  BOOST_TEST(par::parse_slab_counts("2:5") == (std::vector<int>{2, 3, 4, 5}));
  BOOST_TEST(par::parse_slab_counts("4:64:x2") == (std::vector<int>{4, 8, 16, 32, 64}));
  BOOST_TEST(par::parse_slab_counts("16,2:4,4") == (std::vector<int>{2, 3, 4, 16}));
  for (const char* bad : {"", "0", "64:2", "a", "4,", "2:", ":8", "2:8:3", "2:8:x1", "1:2:3:4", "4.5", "5000", "-2"}) {
    try {
      (void)par::parse_slab_counts(bad);
      BOOST_ERROR("'" << bad << "' was accepted");
    } catch (const Error& e) {
      BOOST_TEST((e.code() == Exit::usage), bad);
      BOOST_TEST(std::string(e.what()).find("--report") != std::string::npos, e.what());
    }
  }
}

BOOST_AUTO_TEST_CASE(json_form) {
  Points3 x;
  Tets t;
  box(3, 8, 3, x, t);
  const auto s = par::halo_schedule(1, 3, true);
  std::vector<par::PartitionReport> rs;
  for (int parts : {2, 4}) rs.push_back(par::report_partition(par::partition_slabs(x, t, parts, 1), t.rows(), s));
  const auto j = nlohmann::json::parse(par::report_json(rs, "m.h5"));
  BOOST_TEST(j["n_nodes"].get<Index>() == static_cast<Index>(x.rows()));
  BOOST_TEST(j["reports"].size() == 2u);
  BOOST_TEST(j["reports"][1]["n_parts"].get<int>() == 4);
  BOOST_TEST(j["reports"][1]["slabs"].size() == 4u);
  BOOST_TEST(j["reports"][1]["slabs"][2]["ghosts"].get<Index>() == rs[1].slabs[2].ghosts);
  BOOST_TEST(j["reports"][0]["schedule"]["state_per_step"].get<int>() == 24);
  BOOST_TEST(j["reports"][0]["state_exchange"]["bytes_max_rank"].get<Index>() == 40 * rs[0].sent_nodes_max);
}
