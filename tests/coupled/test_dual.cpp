// The dual time-stepping coupled run (--time-scheme dual, docs/method.md section 9) on the FX-35
// tiny chain: the energy balance of the air and the wing over a cycle, the inner convergence in
// the history, resume after SIGTERM and after kill -9 bit for bit, and the rigid (flow-only)
// dual run.
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>

#include "libdel/solver/coupled/checkpoint.hpp"
#include "tests/coupled/coupled_fixture.hpp"
#include "tests/coupled/resume_checks.hpp"

using namespace del::coupled_test;

namespace {

// One first-bending cycle at 50 steps per cycle (~0.1 s CPU per step on this mesh).
const std::string run_args =
    "--time-scheme dual --steps-per-cycle 50 --cycles 1 --checkpoint-every 20 --snapshots-per-cycle 10 ";

del::test::ChildProcess spawn(const std::string& run_dir) {
  const Chain& c = chain();
  return del::test::ChildProcess(c.coupled() + run_args + "-o " + run_dir + " 2> " + run_dir + ".err");
}

const std::string& reference() {
  static const std::string ref = [] {
    const Chain& c = chain();
    const std::string r = c.run_dir("dual-uninterrupted");
    std::string err;
    if (run_program(c.coupled() + run_args + "-o " + r, &err) != 0)
      throw std::runtime_error("reference dual run failed: " + err);
    return r;
  }();
  return ref;
}

}  // namespace

BOOST_AUTO_TEST_CASE(energy_balance_and_inner_convergence_over_a_cycle) {
  // Over one cycle the work of the air (trapezoid rule on the displacement, the exact work
  // identity of the average-acceleration rule for the linear plate) equals the change of kinetic
  // plus strain energy to what is left: the non-quadratic strain energy (the rule's trapezoid on
  // the internal force), the Newton tolerance, and the load change after the step's last plate
  // update (inner tolerance). Bound: 1 % of the largest |work| (measured 3e-4 over 3 cycles at
  // 100 steps per cycle). The history records every step's inner iterations and drop; a step
  // either converged (drop <= 1e-3) or used all --inner-max iterations.
  const std::string ref = reference();
  const auto ke = series(ref, "kinetic_energy"), se = series(ref, "strain_energy"), w = series(ref, "external_work");
  const auto it = series(ref, "inner_iterations"), drop = series(ref, "inner_drop");
  BOOST_REQUIRE(ke.size() == 51u);
  double worst = 0, wmax = 0;
  for (std::size_t i = 0; i < ke.size(); ++i) {
    worst = std::max(worst, std::abs((ke[i] + se[i] - ke[0] - se[0]) - (w[i] - w[0])));
    wmax = std::max(wmax, std::abs(w[i] - w[0]));
  }
  BOOST_TEST_MESSAGE("energy balance over 1 cycle: max |dE - W_air| " << worst << " J of max |W_air| " << wmax << " J");
  BOOST_TEST(wmax > 0);
  BOOST_TEST(worst < 1e-2 * wmax);
  double mean = 0;
  for (std::size_t i = 1; i < it.size(); ++i) {
    BOOST_TEST(it[i] >= 2);
    BOOST_TEST((drop[i] <= 1e-3 || it[i] == 60), "step " << i << ": " << it[i] << " iterations, drop " << drop[i]);
    mean += it[i] / static_cast<double>(it.size() - 1);
  }
  BOOST_TEST_MESSAGE("inner iterations per step: " << mean);
  // The structural state (what modal-ke and classify's modal fits read) is sampled every step of
  // the dual scheme by default: at 50 steps a cycle, every 20th step would leave 2.5 a cycle.
  const auto state_t = read_doubles(ref + "/history.h5", "/state/time");
  BOOST_TEST(state_t.size() >= 50u);
  for (std::size_t i = 1; i < state_t.size(); ++i) BOOST_TEST(state_t[i] > state_t[i - 1]);
}

BOOST_AUTO_TEST_CASE(dual_sigterm_and_resume_continue_exactly) {
  const Chain& c = chain();
  const std::string ref = reference(), run = c.run_dir("dual-sigterm");
  del::test::ChildProcess delrun = spawn(run);
  BOOST_REQUIRE(wait_for_checkpoint(run, 120));
  delrun.send(SIGTERM);
  BOOST_TEST(delrun.wait().exit_code == 4);
  std::string err;
  BOOST_REQUIRE_MESSAGE(run_program(c.coupled() + run_args + "--resume -o " + run, &err) == 0, err);
  require_same_history(ref, run);
}

BOOST_AUTO_TEST_CASE(dual_kill_9_and_resume_continue_exactly) {
  const Chain& c = chain();
  const std::string ref = reference(), run = c.run_dir("dual-kill9");
  del::test::ChildProcess delrun = spawn(run);
  BOOST_REQUIRE(wait_for_checkpoint(run, 120));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // some rows beyond the checkpoint
  delrun.send(SIGKILL);
  BOOST_TEST(delrun.wait().signal == SIGKILL);
  std::string err;
  BOOST_REQUIRE_MESSAGE(run_program(c.coupled() + run_args + "--resume -o " + run, &err) == 0, err);
  require_same_history(ref, run);
}

BOOST_AUTO_TEST_CASE(resume_with_the_other_time_scheme_is_refused) {
  // The scheme is part of the run's fingerprint: an explicit --resume of a dual run folder fails
  // with exit 3 instead of continuing with the wrong levels.
  const Chain& c = chain();
  const std::string ref = reference();
  std::string err;
  const int rc = run_program(c.coupled() + "--cycles 1 --resume -o " + ref, &err);
  BOOST_TEST(rc == 3, err);
}

BOOST_AUTO_TEST_CASE(resume_with_another_plate_rule_is_refused) {
  // The plate's spectral radius is part of the fingerprint as well (a run folder of the
  // average-acceleration rule resumes only with --plate-rho-inf 1), and one outside [0, 1] is bad
  // input: exit 3 both.
  const Chain& c = chain();
  const std::string ref = reference();
  std::string err;
  int rc = run_program(c.coupled() + run_args + "--plate-rho-inf 1 --resume -o " + ref, &err);
  BOOST_TEST(rc == 3, err);
  BOOST_TEST(err.find("resume") != std::string::npos, err);
  rc = run_program(c.coupled() + run_args + "--plate-rho-inf 1.5 -o " + c.run_dir("dual-bad-rho"), &err);
  BOOST_TEST(rc == 3, err);
  BOOST_TEST(err.find("--plate-rho-inf 1.5 must be in [0, 1]") != std::string::npos, err);
}

BOOST_AUTO_TEST_CASE(rigid_dual_run_holds_the_steady_flow) {
  // --rigid with the dual scheme: the flow alone in dual time on the fixed mesh, from the steady
  // start flow (converged by 1e-4), 10 steps of 1/50 cycle: CL stays within 1e-3 of its start
  // value and every step records its inner iterations.
  const Chain& c = chain();
  const std::string run = c.run_dir("dual-rigid");
  std::string err;
  BOOST_REQUIRE_MESSAGE(
      run_program(c.coupled() + "--rigid --time-scheme dual --steps-per-cycle 50 --max-steps 10 -o " + run, &err) == 0,
      err);
  const auto cl = series(run, "CL"), it = series(run, "inner_iterations");
  BOOST_REQUIRE(cl.size() == 11u);
  for (std::size_t i = 1; i < cl.size(); ++i) {
    BOOST_TEST(std::abs(cl[i] - cl[0]) < 1e-3);
    BOOST_TEST(it[i] >= 2);
  }
}
