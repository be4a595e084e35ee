// Planform quantities derived from the docs/wings.md inputs (semispan, LE sweep, taper) against the
// values docs/wings.md tabulates independently (aspect ratio and TE sweep).
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "libdel/core/error.hpp"
#include "libdel/geometry/planform.hpp"
#include "libdel/geometry/wing_definition.hpp"

using namespace del::geometry;
namespace tt = boost::test_tools;

namespace {
constexpr double deg = std::numbers::pi / 180;
}

BOOST_AUTO_TEST_CASE(fx35_aspect_ratio_and_forward_swept_trailing_edge) {
  const Planform p(1.0, 0.832, 35 * deg, 0.245);
  // docs/wings.md: A = 2.67 (3 digits), TE sweep -11.7 deg (0.1 deg).
  BOOST_TEST(p.aspect_ratio() == 2.67, tt::tolerance(0.005 / 2.67));
  BOOST_TEST(p.te_sweep() / deg == -11.7, tt::tolerance(0.05 / 11.7));
  BOOST_TEST(p.tip_chord() == 0.245);
  BOOST_TEST(p.area() == 0.832 * 1.245 / 2, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(fwing_aspect_ratio_and_unswept_trailing_edge) {
  const Planform p(1.0, 1.2, 27 * deg, 0.3866);
  // docs/wings.md quotes A = 3.457; its inputs give 4*1.2/1.3866 = 3.4617: agreement to 0.2 %,
  // the rounding of the published taper.
  BOOST_TEST(p.aspect_ratio() == 3.457, tt::tolerance(0.002));
  BOOST_TEST(std::abs(p.te_sweep() / deg) < 0.15);  // "0 deg"
}

BOOST_AUTO_TEST_CASE(outline_and_chords_are_consistent) {
  const Planform p(2.0, 1.664, 35 * deg, 0.245);  // FX-35 with c_r = 2 m: scales linearly
  const auto o = p.outline();                     // root LE, tip LE, tip TE, root TE
  BOOST_TEST(o[1].x == 1.664 * std::tan(35 * deg), tt::tolerance(1e-14));
  BOOST_TEST(o[2].x - o[1].x == 0.49, tt::tolerance(1e-14));
  BOOST_TEST(o[3].x == 2.0);
  BOOST_TEST(p.chord(0.832) == (2.0 + 0.49) / 2, tt::tolerance(1e-14));
  BOOST_TEST(p.chord_fraction(o[2].x, o[2].y) == 1.0, tt::tolerance(1e-14));
  // Shoelace area of the outline equals (b/2)(c_r + c_t)/2.
  double a2 = 0;
  for (int i = 0; i < 4; ++i) a2 += o[i].x * o[(i + 1) % 4].y - o[(i + 1) % 4].x * o[i].y;
  BOOST_TEST(std::abs(a2) / 2 == p.area(), tt::tolerance(1e-13));
  BOOST_TEST(a2 < 0);  // outline runs clockwise (LE first); corners_ccw() runs the other way
}

BOOST_AUTO_TEST_CASE(impossible_planforms_are_refused) {
  BOOST_CHECK_THROW(Planform(0.0, 1, 0, 0.5), del::Error);
  BOOST_CHECK_THROW(Planform(1.0, -1, 0, 0.5), del::Error);
  BOOST_CHECK_THROW(Planform(1.0, 1, 0, 0.0), del::Error);
  BOOST_CHECK_THROW(Planform(1.0, 1, 85 * deg, 0.5), del::Error);
}

BOOST_AUTO_TEST_CASE(shipped_wing_files_read_and_match_wings_md) {
  struct Case {
    const char* file;
    double semispan, sweep, taper, t;
  };
  // docs/wings.md tables: planform, and plate thickness of the atmospheric / tunnel variants.
  const Case cases[] = {{"fx35-tdt", 0.832, 35, 0.245, 0.004},
                        {"fx35-atm", 0.832, 35, 0.245, 0.007},
                        {"fwing-tdt", 1.2, 27, 0.3866, 0.008},
                        {"fwing-atm", 1.2, 27, 0.3866, 0.012}};
  for (const auto& c : cases) {
    const WingDefinition w = read_wing_definition(std::string(DEL_SOURCE_DIR "/data/wings/") + c.file + ".toml");
    BOOST_TEST(w.name == c.file);
    BOOST_TEST(w.semispan == c.semispan);
    BOOST_TEST(w.le_sweep_deg == c.sweep);
    BOOST_TEST(w.taper == c.taper);
    BOOST_TEST(w.plate_thickness_m == c.t);
    BOOST_TEST(w.root_chord_m == 1.0);
    BOOST_TEST(w.airfoil == "naca64a003");
    BOOST_TEST(w.material.youngs_modulus == 71e9);
    BOOST_TEST(w.material.poisson_ratio == 0.30);
    BOOST_TEST(w.material.density == 2700.0);
    for (const char* r : resolution_names) BOOST_TEST(w.resolutions.count(r) == 1u);
  }
}
