// The two wing plates of docs/wings.md (tunnel-model thickness, aluminium, c_r = 1 m) on structured
// meshes of their trapezoids at two resolutions (16 x 16 and 24 x 24 cells, 289 and 625 nodes):
// the first four frequencies move by less than 1 % between them, and the first four modes are
// first bending, first torsion, second bending, second torsion.
#include <boost/test/unit_test.hpp>
#include <cstdio>

#include "libdel/core/log.hpp"
#include "libdel/structure/modes.hpp"
#include "plate_cases.hpp"

using namespace del::structure;

namespace {
void check_wing(const testing::Planform& p) {
  const PlateMaterial mat = testing::aluminium(p.tunnel_thickness);
  std::vector<PlateModes> runs;
  for (const int n : {16, 24}) {
    const del::Timer timer;
    const PlateMesh mesh = testing::wing(p, n, n);
    runs.push_back(plate_modes(mesh, mat, 4));
    std::string line;
    for (int i = 0; i < 4; ++i) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "  %s %.3f Hz", runs.back().classes[i].label.c_str(), runs.back().frequency(i));
      line += buf;
    }
    BOOST_TEST_MESSAGE(p.name << " " << n << " x " << n << " cells (" << mesh.n_nodes() << " nodes, " << timer.seconds()
                              << " s):" << line);
  }
  const char* expected[4] = {"1B", "1T", "2B", "2T"};
  for (int i = 0; i < 4; ++i) {
    BOOST_TEST_CONTEXT(p.name << " mode " << i + 1) {
      BOOST_TEST(std::abs(runs[1].frequency(i) / runs[0].frequency(i) - 1) < 0.01);
      for (const auto& r : runs) BOOST_TEST(r.classes[i].label == expected[i]);
    }
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(fx35_first_four_frequencies_converge) { check_wing(testing::fx35); }

BOOST_AUTO_TEST_CASE(fwing_first_four_frequencies_converge) { check_wing(testing::fwing); }
