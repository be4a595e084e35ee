// (c) Bad conditions and inputs are refused with exit 3 naming the field, before the run folder
// is touched: a folder holding a finished run keeps every byte of its files.
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <functional>
#include <iterator>
#include <map>

#include "channel_mesh.hpp"
#include "libdel/core/error.hpp"
#include "run_fixture.hpp"

using namespace del;
using namespace del::flowrun;
using namespace del::flowrun::test;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::map<std::string, std::string> folder_bytes(const std::filesystem::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : std::filesystem::directory_iterator(dir)) m[e.path().filename().string()] = slurp(e.path());
  return m;
}

/// Runs and expects Exit::bad_input with `needle` in the message.
void expect_bad(const FlowRunOptions& o, const std::string& needle) {
  const Log log("test", true);
  try {
    (void)run_flow_case(o, test_provenance(), log);
    BOOST_ERROR("accepted, expected a refusal naming '" << needle << "'");
  } catch (const Error& e) {
    BOOST_TEST_MESSAGE("refused: " << e.what());
    BOOST_TEST(static_cast<int>(e.code()) == 3);
    BOOST_TEST(std::string(e.what()).find(needle) != std::string::npos,
               "'" << e.what() << "' should name '" << needle << "'");
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(bad_conditions_exit_3_and_leave_the_run_folder_alone) {
  TempDir d("bad_input");
  const ChannelSpec spec{.nx = 6, .nz = 2, .bump_thickness = 0.02};
  const auto mesh = make_channel(spec);
  write_mesh_file(d.file("mesh.h5"), mesh);
  write_mesh_file(d.file("not_a_mesh.h5"), mesh, "del.wing");
  auto m8 = mesh;
  m8.tag[0] = 8;  // a tag nobody gave a kind to
  write_mesh_file(d.file("tag8.h5"), m8);

  const Log log("test", true);
  const std::string run = d.file("run");
  (void)run_flow_case(base_options(d.file("mesh.h5"), run), test_provenance(), log);
  const auto before = folder_bytes(run);
  BOOST_TEST(before.count("flow.h5") == 1);
  BOOST_TEST(before.count("history.h5") == 1);

  const FlowRunOptions ok = base_options(d.file("mesh.h5"), run);
  using Edit = std::function<void(FlowRunOptions&)>;
  const std::vector<std::pair<Edit, std::string>> cases = {
      {[](FlowRunOptions& o) { o.mach = 0.0; }, "--mach"},
      {[](FlowRunOptions& o) { o.mach = -0.5; }, "--mach"},
      {[](FlowRunOptions& o) { o.density = 0.0; }, "--density"},
      {[](FlowRunOptions& o) { o.density = -1.0; }, "--density"},
      {[](FlowRunOptions& o) { o.cfl = 1.5; }, "--cfl"},  // consistent mass: stable to 1.3 only
      {[](FlowRunOptions& o) {
         o.steady = true;
         o.cfl = 2.5;
       },
       "--cfl"},
      {[](FlowRunOptions& o) { o.cfl = 0.0; }, "--cfl"},
      {[](FlowRunOptions& o) { o.gas = "xenon"; }, "unknown gas 'xenon'"},
      {[](FlowRunOptions& o) { o.gamma = 0.9; }, "--gamma"},
      {[](FlowRunOptions& o) {
         o.speed_of_sound = 300.0;
         o.temperature = 280.0;
       },
       "--temperature"},
      {[](FlowRunOptions& o) { o.bc = {"9=slip_wall"}; }, "tag 9"},
      {[](FlowRunOptions& o) { o.bc = {"2=farfield"}; }, "did you mean 'far_field'"},
      {[](FlowRunOptions& o) { o.bc = {"x=far_field"}; }, "--bc"},
      {[](FlowRunOptions& o) { o.max_steps = 0; }, "--max-steps or --duration"},
      {[](FlowRunOptions& o) { o.mesh = o.mesh.substr(0, o.mesh.size() - 7) + "not_a_mesh.h5"; }, "del.mesh"},
      {[](FlowRunOptions& o) { o.mesh = o.mesh.substr(0, o.mesh.size() - 7) + "tag8.h5"; }, "tag 8"},
      {[](FlowRunOptions& o) { o.mesh = o.mesh + ".missing"; }, ".missing"},
      {[](FlowRunOptions& o) { o.ref_area.reset(); }, "--ref-area"},
      {[](FlowRunOptions& o) { o.restart = o.run_dir + "/history.h5"; }, "del.flow"},
  };
  for (const auto& [edit, needle] : cases) {
    FlowRunOptions o = ok;
    edit(o);
    expect_bad(o, needle);
  }

  // A conditions file: out-of-range value, unknown key (with suggestion), unknown kind in [bc].
  auto file_case = [&](const std::string& text, const std::string& needle) {
    const std::string path = d.file("cond.toml");
    std::ofstream(path) << text;
    FlowRunOptions o = ok;
    o.mach.reset();
    o.density.reset();
    o.conditions = path;
    expect_bad(o, needle);
  };
  file_case("mach = -1\ndensity = 1.2\n", "mach");
  file_case("mach = 0.9\ndensity = 1.2\nmahc = 0.9\n", "mahc");
  file_case("mach = 0.9\ndensity = 1.2\n[bc]\n7 = \"wall\"\n", "bc.7");
  file_case("density = 1.2\n", "--mach");  // required, named
  file_case("mach = 0.9\ndensity = 1.2\ngas = \"neon\"\n", "gas");

  BOOST_TEST((folder_bytes(run) == before), "the finished run's files changed");
}

BOOST_AUTO_TEST_CASE(a_conditions_file_is_read_and_the_command_line_overrides_it) {
  TempDir d("conditions");
  const std::string path = d.file("cond.toml");
  std::ofstream(path)
      << "mach = 0.93\ndensity = 0.08\ngas = \"r134a\"\ntemperature = 300\ncfl = 0.5\n[bc]\n7 = \"far_field\"\n";
  FlowRunOptions o;
  o.conditions = path;
  o.max_steps = 5;
  o.density = 0.1;
  const FlowConditions c = resolve_conditions(o);
  BOOST_TEST(c.mach == 0.93);
  BOOST_TEST(c.density == 0.1);  // command line wins
  BOOST_TEST(c.gamma == 1.13);
  // a = sqrt(gamma R T) with R = 8.31446 / 0.102032 = 81.49 J/(kg K): 166.70 m/s at 300 K.
  BOOST_TEST(std::abs(c.speed_of_sound - std::sqrt(1.13 * 81.49 * 300.0)) < 1e-9);
  BOOST_TEST(c.numerics.cfl == 0.5);
  BOOST_TEST((c.bc.at(7) == fluid::BoundaryKind::far_field));
  BOOST_TEST((c.bc.at(1) == fluid::BoundaryKind::moving_wall));
  BOOST_TEST((c.bc.at(2) == fluid::BoundaryKind::far_field));
  BOOST_TEST((c.bc.at(5) == fluid::BoundaryKind::slip_wall));
}
