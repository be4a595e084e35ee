// delrun under mpiexec as a user runs it, against the serial run: the FX-35 tiny chain's steady
// flow, time-accurate flow, rigid-wing run and coupled run (explicit on 2, 3 and 4 ranks, dual
// on 2) with one and four ghost layers (partitions made on the fly and by `partition`) must give
// the serial history.h5 series and final state bit for bit (compared with ==, no tolerance); a
// run written on 3 ranks (dual: 2 and 1) continues on 1 and 2 to the uninterrupted serial run's
// bits; a partition of another mesh or rank count is refused (exit 3, naming both); a rank that
// fails mid-run stops every rank at once (exit 1, no hang) and the newest checkpoint resumes.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "libdel/io/h5.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using del::test::run_program;

namespace {

const std::string bin = DEL_BIN_DIR;
// Open MPI refuses root without these (CI runs as root); --oversubscribe: 3-4 ranks on 2 cores.
const std::string mpi = std::string("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + DEL_MPIEXEC +
                        " --oversubscribe -n ";

struct Chain {
  del::test::TempDir dir{"parallel"};
  std::string wing = dir.file("wing.h5"), mesh = dir.file("mesh.h5"), other_mesh = dir.file("other.h5"),
              modes = dir.file("modes.h5"), start = dir.file("start/flow.h5");
  Chain() {
    require(bin + "/wingmesh " DEL_SOURCE_DIR "/data/wings/fx35-tdt.toml --resolution tiny -q -o " + wing);
    require(bin + "/advfront " + wing + " --resolution tiny -q -o " + mesh);
    require(bin + "/modes " + wing + " -q -o " + modes);
    // The coupled runs' start flow (a short steady start-up is enough for a test of the bits).
    require(bin + "/delrun " + mesh + " " + wing + " --steady --mach 0.93 --density 0.08 --max-steps 40 -q -o " +
            dir.file("start"));
    require(bin + "/advfront " + wing + " --resolution tiny -q -o " + other_mesh);
    for (const char* p : {"2x4", "3x1", "4x4", "4x1"}) {
      const std::string n(1, p[0]), l(1, p[2]);
      require(bin + "/partition " + mesh + " --parts " + n + " --ghost-layers " + l + " -q -o " + part(p));
    }
  }
  [[nodiscard]] std::string part(const std::string& nxl) const { return dir.file("part-" + nxl + ".h5"); }
  static void require(const std::string& cmd) {
    std::string err;
    if (run_program(cmd, &err) != 0) throw std::runtime_error(cmd + " failed: " + err);
  }
};

const Chain& chain() {
  static const Chain c;
  return c;
}

std::vector<double> dataset(const std::string& file, const std::string& name) {
  return del::h5::File::open_read(file).root().read<double>(name);
}

/// Both run folders' history series and final flow state are the same bits.
void require_identical(const std::string& serial, const std::string& parallel, const std::string& what) {
  const auto hs = dataset(serial + "/history.h5", "series"), hp = dataset(parallel + "/history.h5", "series");
  BOOST_TEST_REQUIRE(hs.size() > 6u);
  BOOST_TEST(hs == hp, what << ": history.h5 /series differs from the serial run's");
  const auto ws = dataset(serial + "/flow.h5", "flow/W"), wp = dataset(parallel + "/flow.h5", "flow/W");
  BOOST_TEST(ws == wp, what << ": flow.h5 /flow/W differs from the serial run's");
}

/// The coupled runs' plate states (history.h5 /state) and final checkpoints are the same bits too.
void require_identical_coupled(const std::string& serial, const std::string& parallel, const std::string& what) {
  require_identical(serial, parallel, what);
  for (const char* d : {"state/displacement", "state/velocity"})
    BOOST_TEST(dataset(serial + "/history.h5", d) == dataset(parallel + "/history.h5", d), what << ": " << d);
}

const std::string steady = " --steady --mach 0.93 --density 0.08 --max-steps 40 -q ";

}  // namespace

BOOST_AUTO_TEST_CASE(steady_and_time_accurate_flow_equal_serial_bit_for_bit) {
  const Chain& c = chain();
  const std::string flow = bin + "/delrun " + c.mesh + " " + c.wing;
  const std::string s = c.dir.file("steady-1");
  BOOST_REQUIRE(run_program(flow + steady + "-o " + s) == 0);
  struct Case {
    int ranks;
    std::string partition;  // empty: made on the fly (1 ghost layer)
  };
  for (const Case& k : {Case{2, ""}, Case{2, "2x4"}, Case{3, "3x1"}, Case{4, "4x4"}}) {
    const std::string name = "steady-" + std::to_string(k.ranks) + "-" + (k.partition.empty() ? "fly" : k.partition);
    const std::string opt = k.partition.empty() ? "" : " --partition " + c.part(k.partition);
    BOOST_REQUIRE(run_program(mpi + std::to_string(k.ranks) + " " + flow + steady + opt + " -o " + c.dir.file(name)) ==
                  0);
    require_identical(s, c.dir.file(name), name);
  }
  // Time-accurate (global step) from the steady state, 20 steps.
  const std::string ta = " --restart " + s + "/flow.h5 --mach 0.93 --density 0.08 --max-steps 20 -q ";
  const std::string t = c.dir.file("ta-1");
  BOOST_REQUIRE(run_program(flow + ta + "-o " + t) == 0);
  for (const Case& k : {Case{2, "2x4"}, Case{3, "3x1"}, Case{4, "4x1"}}) {
    const std::string name = "ta-" + std::to_string(k.ranks) + "-" + k.partition;
    BOOST_REQUIRE(run_program(mpi + std::to_string(k.ranks) + " " + flow + ta + " --partition " + c.part(k.partition) +
                              " -o " + c.dir.file(name)) == 0);
    require_identical(t, c.dir.file(name), name);
  }
  // Written on 3 ranks (10 steps), continued on 1 and on 2 ranks to step 20: the serial run's bits.
  const std::string half = " --mach 0.93 --density 0.08 -q --max-steps ";
  const std::string first = c.dir.file("ta-3-half");
  BOOST_REQUIRE(run_program(mpi + "3 " + flow + " --restart " + s + "/flow.h5" + half + "10 --partition " +
                            c.part("3x1") + " -o " + first) == 0);
  for (int m : {1, 2}) {
    const std::string cont = c.dir.file("ta-3-then-" + std::to_string(m));
    fs::copy(first, cont, fs::copy_options::recursive);
    const std::string launcher = m == 1 ? "" : mpi + std::to_string(m) + " ";
    BOOST_REQUIRE(run_program(launcher + flow + " --restart " + cont + "/flow.h5" + half + "20 -o " + cont) == 0);
    require_identical(t, cont, "3 ranks then " + std::to_string(m));
  }
}

BOOST_AUTO_TEST_CASE(coupled_and_rigid_runs_equal_serial_bit_for_bit) {
  const Chain& c = chain();
  const std::string run = bin + "/delrun " + c.mesh + " " + c.wing + " " + c.modes +
                          " --mach 0.93 --density 0.08 --start-flow " + c.start + " --state-every 2 -q --no-plot ";
  const std::string s = c.dir.file("coupled-1");
  BOOST_REQUIRE(run_program(run + "--max-steps 24 -o " + s) == 0);
  struct Case {
    int ranks;
    std::string partition;
  };
  for (const Case& k : {Case{2, ""}, Case{3, "3x1"}, Case{4, "4x4"}}) {
    const std::string name = "coupled-" + std::to_string(k.ranks) + "-" + (k.partition.empty() ? "fly" : k.partition);
    const std::string opt = k.partition.empty() ? "" : "--partition " + c.part(k.partition) + " ";
    BOOST_REQUIRE(
        run_program(mpi + std::to_string(k.ranks) + " " + run + opt + "--max-steps 24 -o " + c.dir.file(name)) == 0);
    require_identical_coupled(s, c.dir.file(name), name);
  }
  const std::string r1 = c.dir.file("rigid-1"), r2 = c.dir.file("rigid-2");
  BOOST_REQUIRE(run_program(run + "--rigid --max-steps 15 -o " + r1) == 0);
  BOOST_REQUIRE(run_program(mpi + "2 " + run + "--rigid --max-steps 15 --partition " + c.part("2x4") + " -o " + r2) ==
                0);
  require_identical(r1, r2, "rigid, 2 ranks, 4 ghost layers");

  // Checkpoint on 3 ranks (step 12), resumed on 1 and on 2: the uninterrupted serial run's bits.
  const std::string half = c.dir.file("coupled-3-half");
  BOOST_REQUIRE(run_program(mpi + "3 " + run + "--max-steps 12 -o " + half) == 0);
  for (int m : {1, 2}) {
    const std::string cont = c.dir.file("coupled-3-then-" + std::to_string(m));
    fs::copy(half, cont, fs::copy_options::recursive);
    const std::string launcher = m == 1 ? "" : mpi + std::to_string(m) + " ";
    BOOST_REQUIRE(run_program(launcher + run + "--max-steps 24 --resume -o " + cont) == 0);
    require_identical_coupled(s, cont, "coupled on 3 ranks, resumed on " + std::to_string(m));
  }

  // Rank 1 fails at step 10 (checkpoints every 4 steps): every rank stops at once with exit 1,
  // and the newest checkpoint (step 8) resumes to the serial run's bits.
  const std::string failed = c.dir.file("coupled-fail");
  std::string err;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = run_program("env DEL_TEST_FAIL_AT=1:10 " + mpi + "2 -x DEL_TEST_FAIL_AT " + run +
                                 "--max-steps 24 --checkpoint-every 4 -o " + failed,
                             &err);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST(rc == 1, err);
  BOOST_TEST(err.find("rank 1 of 2: failure injected") != std::string::npos, err);
  BOOST_TEST(seconds < 60.0);
  BOOST_TEST(fs::exists(fs::path(failed) / "checkpoints" / "ckpt-0000000008.h5"));
  BOOST_REQUIRE(run_program(mpi + "2 " + run + "--max-steps 24 --resume -o " + failed) == 0);
  require_identical_coupled(s, failed, "coupled after a failed rank, resumed");
}

// The blend mesh motion (--mesh-motion blend) runs whole on every rank in index order: the same bits.
BOOST_AUTO_TEST_CASE(coupled_run_with_the_blend_equals_serial_bit_for_bit) {
  const Chain& c = chain();
  const std::string run = bin + "/delrun " + c.mesh + " " + c.wing + " " + c.modes +
                          " --mach 0.93 --density 0.08 --start-flow " + c.start +
                          " --state-every 2 -q --no-plot --mesh-motion blend --max-steps 24 ";
  const std::string s = c.dir.file("blend-1"), p = c.dir.file("blend-2");
  BOOST_REQUIRE(run_program(run + "-o " + s) == 0);
  BOOST_REQUIRE(run_program(mpi + "2 " + run + "-o " + p) == 0);
  require_identical_coupled(s, p, "coupled with the blend on 2 ranks");
}

BOOST_AUTO_TEST_CASE(partition_of_another_mesh_or_rank_count_is_refused) {
  const Chain& c = chain();
  std::string err;
  const std::string flow = bin + "/delrun " + c.mesh + " " + c.wing;
  BOOST_TEST(run_program(mpi + "2 " + flow + steady + "--partition " + c.part("3x1") + " -o " + c.dir.file("bad1"),
                         &err) == 3);
  BOOST_TEST(err.find(c.part("3x1")) != std::string::npos, err);
  BOOST_TEST(err.find("3 parts but the run has 2 ranks") != std::string::npos, err);
  BOOST_TEST(err.find(c.mesh) != std::string::npos, err);  // the command to rerun names the mesh
  // A partition of another mesh (the same wing meshed again: another uuid) on the right count.
  const std::string other_part = c.dir.file("other-2x1.h5");
  BOOST_REQUIRE(run_program(bin + "/partition " + c.other_mesh + " --parts 2 -q -o " + other_part) == 0);
  BOOST_TEST(
      run_program(mpi + "2 " + flow + steady + "--partition " + other_part + " -o " + c.dir.file("bad2"), &err) == 3);
  BOOST_TEST(err.find(other_part) != std::string::npos, err);
  BOOST_TEST(err.find(c.mesh) != std::string::npos, err);
  BOOST_TEST(!fs::exists(c.dir.path() / "bad1" / "history.h5"));
}

// The dual time-stepping scheme on 2 ranks: only the flow is partitioned and the inner residual
// is summed in global node order, so the inner iterations and every output equal the serial run's
// bits; a checkpoint written on 2 ranks (with the BDF2 level before and the plate's acceleration
// in global numbering) continues on 1 to the uninterrupted run's bits, and one written on 1 on 2.
// An inverted cell stops both ranks with exit 1 after saving the last good state. The LU-SGS
// pseudo solver (Gauss-Seidel in the whole mesh's node order) is refused on 2 (exit 3).
BOOST_AUTO_TEST_CASE(dual_scheme_on_two_ranks_equals_serial_bit_for_bit) {
  const Chain& c = chain();
  const std::string run =
      bin + "/delrun " + c.mesh + " " + c.wing + " " + c.modes + " --mach 0.93 --density 0.08 --start-flow " + c.start +
      " --time-scheme dual --steps-per-cycle 50 --inner-drop 0.1 --inner-max 20 --state-every 2 -q --no-plot ";
  const std::string s = c.dir.file("dual-1"), p = c.dir.file("dual-2");
  BOOST_REQUIRE(run_program(run + "--max-steps 16 -o " + s) == 0);
  BOOST_REQUIRE(run_program(mpi + "2 " + run + "--max-steps 16 -o " + p) == 0);
  require_identical_coupled(s, p, "dual on 2 ranks");
  // The series holds every step's inner iterations, inner drop and residual: the same bits are the
  // same inner iterations (a residual summed per rank and then over the ranks fails here). The
  // steps stop on the drop after different counts, so the stopping test decides.
  const auto cols = del::h5::File::open_read(s + "/history.h5").root().read_strings("series_columns");
  const auto col = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "inner_iterations") - cols.begin());
  BOOST_REQUIRE(col < cols.size());
  const auto series = dataset(s + "/history.h5", "series");
  std::set<double> counts;
  for (std::size_t r = 1; r * cols.size() < series.size(); ++r) counts.insert(series[r * cols.size() + col]);
  BOOST_TEST(counts.size() > 1u, "inner iterations per step take " << counts.size() << " value(s)");
  // The final checkpoints (global numbering, the BDF2 level before and the plate acceleration).
  const std::string ck = "/checkpoints/ckpt-0000000016.h5";
  for (const char* d : {"w", "x", "q", "v", "a", "level_before/w", "level_before/x", "motion/x_prev"})
    BOOST_TEST(dataset(s + ck, d) == dataset(p + ck, d), "dual on 2 ranks: checkpoint " << d);
  const std::string half2 = c.dir.file("dual-2-half"), half1 = c.dir.file("dual-1-half");
  BOOST_REQUIRE(run_program(mpi + "2 " + run + "--max-steps 8 -o " + half2) == 0);
  BOOST_REQUIRE(run_program(run + "--max-steps 8 -o " + half1) == 0);
  for (const auto& [from, launcher, what] :
       {std::tuple{half2, std::string(), std::string("dual on 2 ranks, resumed on 1")},
        std::tuple{half1, mpi + "2 ", std::string("dual on 1 rank, resumed on 2")}}) {
    BOOST_REQUIRE(run_program(launcher + run + "--max-steps 16 --resume -o " + from) == 0);
    require_identical_coupled(s, from, what);
  }
  std::string err;
  // A cell inverted by a 100 m/s kick nearly without air (the springs: the default blend carries the
  // mesh further): every rank finds it alike (the motion is replicated), so they save the last good
  // state together and stop with exit 1. The average-acceleration plate: the kick moves the tip
  // 0.29 m in the first step, where the default generalized-alpha's Newton (rho_inf 0.9) gives way
  // before the mesh does (measured on the coarse tunnel: 0.9 a plate failure; 0.95 and 1 the
  // inversion), and this case is about the inversion.
  const std::string inv = c.dir.file("dual-2-inverted");
  BOOST_TEST(run_program(mpi + "2 " + bin + "/delrun " + c.mesh + " " + c.wing + " " + c.modes +
                             " --mach 0.93 --density 1e-6 --start-flow " + c.start +
                             " --time-scheme dual --steps-per-cycle 50 --kick-velocity 100 --cycles 0.5 -q --no-plot "
                             "--mesh-motion springs --plate-rho-inf 1 -o " +
                             inv,
                         &err) == 1);
  BOOST_TEST(err.find("a fluid cell inverted") != std::string::npos, err);
  BOOST_TEST(fs::exists(fs::path(inv) / "checkpoints" / "ckpt-0000000000.h5"), err);
  BOOST_TEST(
      run_program(mpi + "2 " + run + "--pseudo-solver lusgs --max-steps 2 -o " + c.dir.file("dual-lusgs"), &err) == 3);
  BOOST_TEST(err.find("--pseudo-solver lusgs runs on one rank") != std::string::npos, err);
  BOOST_TEST(!fs::exists(c.dir.path() / "dual-lusgs" / "history.h5"));
  BOOST_TEST(run_program(mpi + "2 " + run + "--pseudo-solver newton-krylov --pseudo-cfl 1e3 --max-steps 2 -o " +
                             c.dir.file("dual-nk"),
                         &err) == 3);
  BOOST_TEST(err.find("--pseudo-solver newton-krylov runs on one rank") != std::string::npos, err);
  BOOST_TEST(!fs::exists(c.dir.path() / "dual-nk" / "history.h5"));
}

BOOST_AUTO_TEST_CASE(a_failing_rank_stops_every_rank) {
  const Chain& c = chain();
  std::string err;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = run_program("env DEL_TEST_FAIL_AT=1:5 " + mpi + "2 -x DEL_TEST_FAIL_AT " + bin + "/delrun " + c.mesh +
                                 " " + c.wing + steady + "-o " + c.dir.file("fail"),
                             &err);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST(rc == 1, err);
  BOOST_TEST(err.find("rank 1 of 2: failure injected") != std::string::npos, err);
  BOOST_TEST(seconds < 30.0);
}
