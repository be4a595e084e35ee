// modal-ke and classify end to end on synthetic files: a two-mode wing whose first mode decays
// and whose second holds its amplitude. Checks the programs' outputs against the known modal
// amplitudes and classes, and their refusals of inconsistent inputs (exit status 3).
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "libdel/io/history_writer.hpp"
#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using del::io::OutputFile;

namespace {
const del::io::Provenance prov{"test", "test", ""};
constexpr double pi = std::numbers::pi;

using del::test::run_program;
using del::test::TempDir;

// Two "nodes" with 1 freedom each, diagonal mass diag(2, 1); modes phi1 = (1, 1)/sqrt(3) and
// phi2 = (1, -2)/sqrt(6) are M-orthonormal.
void write_case(const TempDir& c, const std::string& wing_of_history, int n_samples = 2000, int bad_sample = -1) {
  for (const auto& w : {std::string("wing.h5"), std::string("other-wing.h5")}) {
    OutputFile out(c.file(w), del::io::schema::wing, prov);
    out.commit();
  }
  del::io::InputFile wing(c.file("wing.h5"), del::io::schema::wing), hw(c.file(wing_of_history), del::io::schema::wing);
  {
    OutputFile out(c.file("modes.h5"), del::io::schema::modes, prov);
    out.add_input("wing", wing);
    const double a = 1 / std::sqrt(3.0), b = 1 / std::sqrt(6.0);
    out.root().write("shapes", std::vector<double>{a, a, b, -2 * b}, {2, 2, 1});
    out.root().write_strings("labels", {"1B", "1T"});
    out.root().write("frequency_hz", std::vector<double>{2.0, 7.0});
    const auto m = out.root().create_group("mass");
    m.write("row_ptr", std::vector<std::int64_t>{0, 1, 2});
    m.write("col", std::vector<std::int64_t>{0, 1});
    m.write("val", std::vector<double>{2.0, 1.0});
    out.commit();
  }
  // Through the project's own history writer, as delrun writes it.
  del::io::HistoryLayout layout{{"time", "tip_plunge", "tip_pitch"}, 2, 1, 1.0, 2.0};
  del::io::HistoryWriter out(c.file("history.h5"), layout, prov, {{"wing", &hw}}, 64);
  const double a = 1 / std::sqrt(3.0), b = 1 / std::sqrt(6.0), w1 = 2 * pi * 2.0, w2 = 2 * pi * 7.0;
  for (int i = 0; i < n_samples; ++i) {
    const double t = i * 0.01;                                             // 20 s, 40 cycles of mode 1
    const double e1 = 1e-2 * std::exp(-0.05 * t) * w1 * std::cos(w1 * t);  // eta_dot_1
    const double e2 = 1e-3 * w2 * std::cos(w2 * t);                        // eta_dot_2
    const double plunge = 1e-2 * std::exp(-0.05 * t) * std::sin(w1 * t);
    out.add_series(std::vector<double>{t, plunge, 0.1 * plunge});
    const double v0 = a * e1 + b * e2, v1 = a * e1 - 2 * b * e2;
    out.add_state(t, std::vector<double>{0.0, 0.0}, std::vector<double>{i == bad_sample ? NAN : v0, v1});
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(modal_ke_and_classify_end_to_end) {
  TempDir c("post");
  write_case(c, "wing.h5");
  const std::string bin = DEL_BIN_DIR;
  BOOST_REQUIRE(run_program(bin + "/modal-ke " + c.file("history.h5") + " " + c.file("modes.h5") + " -o " +
                            c.file("mke.h5") + " -q") == 0);
  del::io::InputFile mk(c.file("mke.h5"), del::io::schema::modal_ke);
  const auto v = mk.root().read<double>("modal_velocity", {2000, 2});
  const auto un = mk.root().read<double>("uncaptured_fraction", {2000, 1});
  const double w1 = 2 * pi * 2.0, w2 = 2 * pi * 7.0;
  for (int i : {0, 777, 1999}) {
    const double t = i * 0.01;
    BOOST_TEST(v[2 * i] == 1e-2 * std::exp(-0.05 * t) * w1 * std::cos(w1 * t), boost::test_tools::tolerance(1e-9));
    BOOST_TEST(v[2 * i + 1] == 1e-3 * w2 * std::cos(w2 * t), boost::test_tools::tolerance(1e-9));
    BOOST_TEST(std::abs(un[i]) < 1e-9);  // two freedoms, two modes: nothing missed
  }
  BOOST_REQUIRE(run_program(bin + "/classify " + c.file("history.h5") + " " + c.file("mke.h5") + " -o " +
                            c.file("v.json") + " -q > /dev/null") == 0);
  std::ifstream in(c.file("v.json"));
  const auto j = nlohmann::json::parse(in);
  // The first mode decays but the second keeps its amplitude: with the modal energies the run
  // is neutral, governed by 1T.
  BOOST_TEST(j["class"] == "neutral");
  BOOST_TEST(j["governing"] == "mode 1T");
  // The tip plunge (here only the first mode's motion) decays at s = -0.05 1/s exactly.
  BOOST_TEST(j["plunge_m"]["growth_rate_per_s"].get<double>() == -0.05, boost::test_tools::tolerance(1e-6));
  // The verdict's frequency is measured from what governs (1T's modal velocity, 7 Hz); the tip
  // plunge's own component is at 2 Hz; the first torsion frequency comes from modal-ke.h5.
  BOOST_TEST(j["frequency_hz"].get<double>() == 7.0, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(j["plunge_m"]["frequency_hz"].get<double>() == 2.0, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(j["first_torsion_hz"].get<double>() == 7.0);
  BOOST_TEST(j["frequency_ratio_to_first_torsion"].get<double>() == 1.0, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(j["schema"] == "del.verdict/1");
  // From the tip response alone the same run is stable.
  BOOST_REQUIRE(
      run_program(bin + "/classify " + c.file("history.h5") + " -o " + c.file("v2.json") + " -q > /dev/null") == 0);
  std::ifstream in2(c.file("v2.json"));
  BOOST_TEST(nlohmann::json::parse(in2)["class"] == "stable");
}

BOOST_AUTO_TEST_CASE(inconsistent_inputs_are_refused) {
  TempDir c("post");
  write_case(c, "other-wing.h5");
  const std::string bin = DEL_BIN_DIR;
  std::string err;
  BOOST_TEST(
      run_program(bin + "/modal-ke " + c.file("history.h5") + " " + c.file("modes.h5") + " -o " + c.file("mke.h5"),
                  &err) == 3);
  BOOST_TEST(err.find("use modes of the wing the run used") != std::string::npos, err);
  BOOST_TEST(!fs::exists(c.file("mke.h5")));
  BOOST_TEST(run_program(bin + "/classify " + c.file("modes.h5") + " -o " + c.file("v.json"), &err) == 3);
  BOOST_TEST(err.find("expected 'del.history") != std::string::npos, err);
  BOOST_TEST(!fs::exists(c.file("v.json")));
  BOOST_TEST(
      run_program(bin + "/classify " + c.file("history.h5") + " --window-cyles=3 -o " + c.file("v.json"), &err) == 2);
  BOOST_TEST(err.find("did you mean '--window-cycles'") != std::string::npos, err);
}

BOOST_AUTO_TEST_CASE(histories_that_cannot_be_analysed) {
  const std::string bin = DEL_BIN_DIR;
  std::string err;
  {
    TempDir c("post");
    write_case(c, "wing.h5", 2000, 1500);
    BOOST_TEST(
        run_program(bin + "/modal-ke " + c.file("history.h5") + " " + c.file("modes.h5") + " -o " + c.file("mke.h5"),
                    &err) == 3);
    BOOST_TEST(err.find("sample 1500 freedom 0 is not finite") != std::string::npos, err);
  }
  {
    // A history written without the structural state (a rigid-wing flow run): nothing to project.
    TempDir c("post");
    write_case(c, "wing.h5", 100);
    del::io::InputFile wing(c.file("wing.h5"), del::io::schema::wing);
    {
      del::io::HistoryWriter h(c.file("rigid.h5"),
                               del::io::HistoryLayout{{"time", "tip_plunge", "tip_pitch"}, 0, 0, 1.0, 2.0}, prov,
                               {{"wing", &wing}});
      h.add_series(std::vector<double>{0.0, 0.0, 0.0});
    }
    BOOST_TEST(
        run_program(bin + "/modal-ke " + c.file("rigid.h5") + " " + c.file("modes.h5") + " -o " + c.file("mke.h5"),
                    &err) == 3);
    BOOST_TEST(err.find("no structural state") != std::string::npos, err);
  }
  {
    TempDir c("post");
    write_case(c, "wing.h5", 30);  // 0.3 s: less than one 0.5 s cycle
    BOOST_TEST(run_program(bin + "/classify " + c.file("history.h5") + " -o " + c.file("v.json"), &err) == 3);
    BOOST_TEST(err.find("shorter than one cycle") != std::string::npos, err);
    BOOST_TEST(!fs::exists(c.file("v.json")));
  }
}
