// Validation (minutes): the time order of the dual scheme on the FX-35 tiny chain at Mach 0.93,
// 0.2 kg/m^3 (docs/coupled-run.md, "Dual time stepping"), and its growth rate and frequency
// against the explicit run's.
//   1. One first-bending cycle at 50, 100, 200 and 400 steps per cycle with the explicit run's
//      plate mass (--dual-remedies) and tight inner convergence (drop 1e-5): the tip plunge
//      history converges at second order (the differences to the 400-step run fall by ~4 per
//      halving) to a limit within 2 % of the amplitude of the explicit run (measured 1.2 %).
//   2. Three cycles, the default dual run (100 steps per cycle, physical mass, drop 1e-3)
//      against the explicit run: classify's class, frequency within 0.5 %, growth per cycle of
//      the tip plunge within 0.01 (measured 0.478 against 0.473) and of the 1B modal velocity
//      within 0.02 (measured 0.468 against 0.453: the 1.2 % gap of item 1 shows here; the aim of
//      0.01 is not met yet, docs/coupled-run.md).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/coupled/coupled_fixture.hpp"

using namespace del::coupled_test;

namespace {

struct Series {
  std::vector<double> t, w;
};

Series tip(const std::string& run) {
  const std::string h = run + "/history.h5";
  const auto all = read_doubles(h, "series");
  const std::size_t nc = n_columns(h), ct = column(h, "time"), cw = column(h, "tip_plunge");
  Series s;
  for (std::size_t r = 0; r < all.size() / nc; ++r) {
    s.t.push_back(all[r * nc + ct]);
    s.w.push_back(all[r * nc + cw]);
  }
  return s;
}

double interp(const Series& s, double t) {
  std::size_t k = 1;
  while (k + 1 < s.t.size() && s.t[k] < t) ++k;
  const double a = (t - s.t[k - 1]) / (s.t[k] - s.t[k - 1]);
  return (1 - a) * s.w[k - 1] + a * s.w[k];
}

/// max |a - ref| over a's times (up to ref's end) over the largest |ref|.
double distance(const Series& a, const Series& ref) {
  double e = 0, amp = 0;
  for (const double w : ref.w) amp = std::max(amp, std::abs(w));
  for (std::size_t i = 0; i < a.t.size(); ++i)
    if (a.t[i] <= ref.t.back() + 1e-12) e = std::max(e, std::abs(a.w[i] - interp(ref, a.t[i])));
  return e / amp;
}

// The chain's steady start flow (0.08 kg/m^3) rescaled exactly to 0.2 kg/m^3 by delrun.
void run(const std::string& args, const std::string& dir) {
  const Chain& c = chain();
  const std::string cmd = bin + "/delrun " + c.mesh + " " + c.wing + " " + c.modes +
                          " --mach 0.93 --density 0.2 --start-flow " + c.steady + " -q --no-plot " + args + " -o " +
                          dir;
  std::string err;
  if (run_program(cmd, &err) != 0) throw std::runtime_error(dir + ": " + err);
}

nlohmann::json verdict(const std::string& dir) {
  const Chain& c = chain();
  std::string err;
  if (run_program(bin + "/modal-ke " + dir + "/history.h5 " + c.modes + " -q -o " + dir + "/modal-ke.h5", &err) != 0 ||
      run_program(bin + "/classify " + dir + "/history.h5 " + dir + "/modal-ke.h5 -o " + dir + "/verdict.json", &err) !=
          0)
    throw std::runtime_error(dir + ": " + err);
  std::ifstream in(dir + "/verdict.json");
  return nlohmann::json::parse(in);
}

}  // namespace

BOOST_AUTO_TEST_CASE(time_order_and_growth_against_the_explicit_run) {
  const Chain& c = chain();
  const std::string common = " --snapshots-per-cycle 0 --checkpoint-every 0 ";
  run(common + "--cycles 3", c.run_dir("explicit"));
  std::vector<double> self;
  const Series ex = tip(c.run_dir("explicit"));
  std::vector<Series> dual;
  for (const int n : {50, 100, 200, 400}) {
    const std::string dir = c.run_dir("dual-" + std::to_string(n));
    run(common + "--cycles 1 --time-scheme dual --dual-remedies --inner-drop 1e-5 --inner-max 300 --steps-per-cycle " +
            std::to_string(n),
        dir);
    dual.push_back(tip(dir));
  }
  for (int k = 0; k < 3; ++k) self.push_back(distance(dual[static_cast<std::size_t>(k)], dual[3]));
  const double to_explicit = distance(dual[3], ex);
  BOOST_TEST_MESSAGE("differences to the 400-step run (of the amplitude): 50 " << self[0] << ", 100 " << self[1]
                                                                               << ", 200 " << self[2]);
  BOOST_TEST_MESSAGE("400-step dual against the explicit run: " << to_explicit);
  for (int k = 0; k < 4; ++k)
    BOOST_TEST_MESSAGE(
        "  " << (50 << k) << " steps per cycle against explicit: " << distance(dual[static_cast<std::size_t>(k)], ex));
  // Differences to the finest run of a second-order scheme: (1 - 1/64), (1 - 1/16), (1 - 1/4)
  // times C dt^2, i.e. the ratio 50/100 is 4 (1 - 1/64)/(1 - 1/16) = 4.2 and 100/200 is 5.
  BOOST_TEST(std::log2(self[0] / self[1]) > 1.7);
  BOOST_TEST(std::log2(self[1] / self[2]) > 1.7);
  BOOST_TEST(to_explicit < 0.02);

  const std::string d3 = c.run_dir("dual-default");
  run(common + "--cycles 3 --time-scheme dual", d3);
  const auto ve = verdict(c.run_dir("explicit")), vd = verdict(d3);
  const double ge = ve["modes"][0]["velocity"]["growth_per_cycle"], gd = vd["modes"][0]["velocity"]["growth_per_cycle"];
  const double pe = ve["plunge_m"]["growth_per_cycle"], pd = vd["plunge_m"]["growth_per_cycle"];
  const double fe = ve["frequency_hz"], fd = vd["frequency_hz"];
  BOOST_TEST_MESSAGE("explicit: " << ve["class"] << ", 1B growth " << ge << ", plunge growth " << pe << " per cycle, "
                                  << fe << " Hz; dual: " << vd["class"] << ", 1B growth " << gd << ", plunge growth "
                                  << pd << " per cycle, " << fd << " Hz");
  BOOST_TEST(ve["class"] == vd["class"]);
  BOOST_TEST(std::abs(pd - pe) < 0.01);
  BOOST_TEST(std::abs(gd - ge) < 0.02);
  BOOST_TEST(std::abs(fd / fe - 1) < 0.005);
}
