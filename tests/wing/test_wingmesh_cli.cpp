// wingmesh end to end: a good run writes wing.h5 (+ XDMF, + MEDIT export) quickly; every kind
// of impossible wing file is refused with exit 3, a message naming the field, and no output.
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <numbers>
#include <regex>

#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using del::test::capture_program;
using del::test::TempDir;

namespace {
const std::string bin = DEL_BIN_DIR "/";
const std::string wing_dir = DEL_SOURCE_DIR "/data/wings";
const std::string airfoils = DEL_SOURCE_DIR "/data/airfoils";
}  // namespace

BOOST_AUTO_TEST_CASE(good_run_writes_the_product_quickly) {
  TempDir d;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = capture_program(bin + "wingmesh " + wing_dir + "/fx35-tdt.toml -o " + d.file("wing.h5") +
                                 " --export-surface " + d.file("surface.mesh"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE("wingmesh fx35-tdt coarse: " << seconds << " s\n" << r.out);
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  BOOST_TEST(seconds < 10.0);  // the task's budget ("well under 10 s"); it takes ~0.2 s
  BOOST_TEST(fs::exists(d.file("wing.xdmf")));
  BOOST_TEST(r.out.find("aspect ratio 2.67") != std::string::npos);
  BOOST_TEST(r.out.find("TE sweep -11.7") != std::string::npos);

  const del::io::InputFile in(d.file("wing.h5"), del::io::schema::wing);
  BOOST_TEST(in.root().attr_string("model") == "fx35-tdt");
  const auto p = in.root().open_group("planform");
  BOOST_TEST(p.attr_double("aspect_ratio") == 4 * 0.832 / 1.245, boost::test_tools::tolerance(1e-12));
  // Lengths in metres: c_r = 1 m here, so the tip LE is at 0.832 tan 35 deg m.
  const auto outline = p.read<double>("outline", {4, 2});
  BOOST_TEST(outline[2] == 0.832 * std::tan(35 * std::numbers::pi / 180), boost::test_tools::tolerance(1e-12));
  const auto s = in.root().open_group("structure");
  del::h5::Dims nd;
  (void)s.read<double>("nodes", {0, 3}, &nd);
  const auto clamped = s.read<std::uint8_t>("clamped", {nd[0]});
  BOOST_TEST(std::count(clamped.begin(), clamped.end(), 1) >= 3);
  const auto m = in.root().open_group("material");
  BOOST_TEST(m.attr_double("thickness") == 0.004);
  BOOST_TEST(m.attr_double("youngs_modulus") == 71e9);

  // MEDIT export: header, counts matching the HDF5 surface, every triangle tagged 1.
  const std::string mesh = del::test::read_text(d.file("surface.mesh"));
  BOOST_TEST(mesh.rfind("MeshVersionFormatted 2\nDimension 3\nVertices\n", 0) == 0);
  del::h5::Dims sd, td;
  (void)in.root().open_group("surface").read<double>("nodes", {0, 3}, &sd);
  (void)in.root().open_group("surface").read<std::int32_t>("tris", {0, 3}, &td);
  BOOST_TEST(mesh.find("Vertices\n" + std::to_string(sd[0]) + "\n") != std::string::npos);
  BOOST_TEST(mesh.find("Triangles\n" + std::to_string(td[0]) + "\n") != std::string::npos);
  BOOST_TEST(mesh.find("End") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(root_chord_in_metres_scales_every_length) {
  TempDir d;
  std::string text = del::test::read_text(wing_dir + "/fx35-tdt.toml");
  text = std::regex_replace(text, std::regex("root_chord_m = 1.0"), "root_chord_m = 2.5");
  { std::ofstream(d.file("big.toml")) << text; }
  const auto r = capture_program(bin + "wingmesh " + d.file("big.toml") + " --airfoils " + airfoils +
                                 " --resolution tiny -o " + d.file("wing.h5"));
  BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
  const del::io::InputFile in(d.file("wing.h5"), del::io::schema::wing);
  const auto p = in.root().open_group("planform");
  BOOST_TEST(p.attr_double("semispan") == 2.5 * 0.832, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(p.attr_double("area") == 2.5 * 2.5 * 0.832 * 1.245 / 2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(p.attr_double("aspect_ratio") == 4 * 0.832 / 1.245, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(impossible_input_is_refused_with_exit_3_naming_the_field) {
  struct Case {
    const char* what;
    const char* pattern;  // regex on the shipped fx35-tdt.toml
    const char* replacement;
    const char* needle;  // must appear in the one-line message
  };
  const Case cases[] = {
      {"zero root chord", "root_chord_m = 1.0", "root_chord_m = 0.0", "planform.root_chord_m"},
      {"negative semispan", "semispan = 0.832", "semispan = -0.832", "planform.semispan"},
      {"zero taper", "taper = 0.245", "taper = 0.0", "planform.taper"},
      {"negative taper", "taper = 0.245", "taper = -0.2", "planform.taper"},
      {"TE crossing the LE", "taper = 0.245 .*\n", "", "cross the leading edge"},
      {"inconsistent TE sweep", "te_sweep_deg = -11.7", "te_sweep_deg = 5.0", "planform.te_sweep_deg"},
      {"inconsistent aspect ratio", "aspect_ratio = 2.67", "aspect_ratio = 3.0", "planform.aspect_ratio"},
      {"zero plate thickness", "thickness_m = 0.004", "thickness_m = 0.0", "plate.thickness_m"},
      {"negative plate thickness", "thickness_m = 0.004", "thickness_m = -0.004", "plate.thickness_m"},
      {"unknown airfoil", "naca64a003", "naca0012", "airfoil.name"},
      {"unknown key", "le_sweep_deg = 35.0", "le_sweep_deg = 35.0\nspan = 1.6", "planform.span"},
      {"Poisson ratio above 0.5", "poisson_ratio = 0.30", "poisson_ratio = 0.6", "material.poisson_ratio"},
      {"zero Young's modulus", "youngs_modulus_pa = 71e9", "youngs_modulus_pa = 0.0", "material.youngs_modulus_pa"},
      {"text for a number", "semispan = 0.832", "semispan = \"long\"", "planform.semispan"},
      {"zero mesh size", "plate_size = 0.07", "plate_size = 0.0", "resolution.coarse.plate_size"},
      {"missing airfoil name", "name = \"naca64a003\"", "", "airfoil.name"},
  };
  for (const auto& c : cases) {
    TempDir d;
    std::string text = del::test::read_text(wing_dir + "/fx35-tdt.toml");
    const std::string changed = std::regex_replace(text, std::regex(c.pattern), c.replacement);
    BOOST_REQUIRE_MESSAGE(changed != text, c.what << ": pattern not found in the shipped file");
    std::string input = changed;
    if (std::string(c.what) == "TE crossing the LE")  // no taper, a TE sweep that closes the chord
      input = std::regex_replace(changed, std::regex("te_sweep_deg = -11.7"), "te_sweep_deg = -40.0");
    { std::ofstream(d.file("bad.toml")) << input; }
    const auto r = capture_program(bin + "wingmesh " + d.file("bad.toml") + " --airfoils " + airfoils + " -o " +
                                   d.file("wing.h5"));
    BOOST_TEST(r.status == 3, c.what << ": exit " << r.status << ", stderr: " << r.err);
    BOOST_TEST(r.err.find(c.needle) != std::string::npos, c.what << ": stderr: " << r.err);
    BOOST_TEST(r.err.rfind("wingmesh", 0) == 0, c.what << ": message must start with the program name");
    BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1, c.what << ": one line expected: " << r.err);
    BOOST_TEST(!fs::exists(d.file("wing.h5")), c.what << ": output left behind");
    BOOST_TEST(!fs::exists(d.file("wing.xdmf")), c.what << ": XDMF left behind");
  }
}

BOOST_AUTO_TEST_CASE(missing_file_is_bad_input_and_bad_options_are_usage_errors) {
  TempDir d;
  auto r = capture_program(bin + "wingmesh " + d.file("nowhere.toml") + " -o " + d.file("wing.h5"));
  BOOST_TEST(r.status == 3);
  BOOST_TEST(r.err.find("nowhere.toml") != std::string::npos, r.err);
  r = capture_program(bin + "wingmesh " + wing_dir + "/fx35-tdt.toml");  // no -o
  BOOST_TEST(r.status == 2);
  r = capture_program(bin + "wingmesh " + wing_dir + "/fx35-tdt.toml --resolution huge -o " + d.file("wing.h5"));
  BOOST_TEST(r.status == 2);
  BOOST_TEST(!fs::exists(d.file("wing.h5")));
  r = capture_program(bin + "wingmesh --help");
  BOOST_TEST(r.status == 0);
  BOOST_TEST(r.out.find("root chords") != std::string::npos);  // units in the help
  BOOST_TEST(r.out.find("wingmesh data/wings/fx35-tdt.toml -o wing.h5") != std::string::npos);
}
