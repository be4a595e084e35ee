// Large deflection: the cantilever strip under an end shear force of K. Y. Sze, X. H. Liu and
// S. H. Lo, "Popular benchmark problems for geometric nonlinear analysis of shells", Finite
// Elements in Analysis and Design 40 (2004) 1551-1569, section 3.1 (docs/verification.md Structure 5).
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "libdel/structure/corotational/static_path.hpp"
#include "tests/structure/plate_cases.hpp"

using namespace del;
using namespace del::corotational;

namespace {

// Length 10 along +y from the clamped root, width 1, thickness 0.1, E = 1.2e6, nu = 0 (EI = 100),
// P_max = 4 along +z (fixed direction) spread equally over the tip nodes. Reference tip
// displacements from the paper's table (vertical W, axial shortening -U).
struct Reference {
  double factor, W, U;
};
constexpr Reference sze[] = {{0.25, 3.015, 0.563}, {0.5, 4.933, 1.604}, {1.0, 6.698, 3.286}};

void check_strip(int n_length, int n_width) {
  const auto mesh = structure::testing::rectangle(1.0, 10.0, n_width, n_length);
  structure::PlateMaterial m;
  m.youngs_modulus = 1.2e6;
  m.poisson_ratio = 0.0;
  m.density = 1.0;
  m.thickness = 0.1;
  const CorotationalPlate plate(mesh, m);
  std::vector<Index> tip;
  for (Index i = 0; i < mesh.n_nodes(); ++i)
    if (std::abs(mesh.nodes(i, 1) - 10.0) < 1e-9) tip.push_back(i);
  // The tip nodes share P equally: for one cell across (two nodes) this is also the consistent
  // load of a uniform edge shear; with more cells it differs only in the tip's twist, which
  // nu = 0 and the symmetric strip do not excite.
  const StaticLoad load = [&](const Eigen::VectorXd&, Eigen::VectorXd& f) {
    f.setZero(mesh.n_dofs());
    for (const Index i : tip) f(5 * i + 2) = 4.0 / static_cast<double>(tip.size());
  };
  std::vector<double> factors;
  for (int k = 1; k <= 20; ++k) factors.push_back(0.05 * k);
  const auto path = static_path(plate, load, factors);
  for (const auto& ref : sze) {
    const auto& pt = *std::find_if(path.begin(), path.end(),
                                   [&](const StaticPoint& p) { return std::abs(p.load_factor - ref.factor) < 1e-12; });
    double W = 0, U = 0;
    for (const Index i : tip) {
      W += pt.q(5 * i + 2) / static_cast<double>(tip.size());
      U -= pt.q(5 * i + 1) / static_cast<double>(tip.size());
    }
    BOOST_TEST_MESSAGE(n_length << " x " << n_width << " x 2 triangles, P/Pmax = " << ref.factor << ": W = " << W
                                << " (ref " << ref.W << ", " << 100 * (W / ref.W - 1) << " %), -U = " << U << " (ref "
                                << ref.U << ", " << 100 * (U / ref.U - 1) << " %), Newton iterations "
                                << pt.iterations);
    // docs/verification.md: W within 1 %, U within 2 % (the table's 4 digits and the mesh's
    // discretisation error, measured below 0.5 % at 16 cells).
    BOOST_TEST(std::abs(W / ref.W - 1) < 0.01);
    BOOST_TEST(std::abs(U / ref.U - 1) < 0.02);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(sze_liu_lo_cantilever_strip_16_x_1) { check_strip(16, 1); }

BOOST_AUTO_TEST_CASE(sze_liu_lo_cantilever_strip_32_x_2) { check_strip(32, 2); }
