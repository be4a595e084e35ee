// docs/verification.md Structure 4, full length: total energy of the free nonlinear plate over 100
// first-mode periods at the flow solver's step (label validation: ~1.5e6 steps).
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "libdel/structure/corotational/dynamics.hpp"
#include "libdel/structure/corotational/mass.hpp"
#include "libdel/structure/modes.hpp"
#include "tests/structure/plate_cases.hpp"

using namespace del;
using namespace del::corotational;

BOOST_AUTO_TEST_CASE(energy_over_100_first_mode_periods) {
  // FX-35 (4 mm) on 3 x 3 cells, rotary inertia x6 (delrun's default remedy), kick in 1B with a peak
  // w_dot of 0.5 m/s (tip amplitude ~1 cm: nonlinear terms active), dt = 1e-5 s. The five-stage
  // scheme damps each mode by ~0.031 (omega dt)^4 per step; over 1.5e6 steps that is ~1e-9 for 1B
  // and larger for the higher modes the kick excites a little; bound 1e-6.
  structure::PlateMaterial m;
  m.youngs_modulus = 71e9;
  m.poisson_ratio = 0.3;
  m.density = 2700;
  m.thickness = 0.004;
  const auto mesh = structure::testing::wing(structure::testing::fx35, 3, 3);
  const auto modes = structure::plate_modes(mesh, m, 1);
  const CorotationalPlate plate(mesh, m);
  ExplicitDynamics dyn(plate, scaled_mass(mesh, m, {6.0, 1.0}));
  PlateState s = dyn.rest();
  double wmax = 0;
  for (Index i = 0; i < mesh.n_nodes(); ++i) wmax = std::max(wmax, std::abs(modes.shapes(5 * i + 2, 0)));
  s.v = (0.5 / wmax) * modes.shapes.col(0);
  Energies e;
  const double e0 = dyn.kinetic_energy(s.v);
  const double dt = 1e-5, end = 100 / modes.frequency(0);
  double drift = 0, final_drift = 0;
  while (s.time < end) {
    dyn.step(s, dt, {}, e);
    final_drift = (e.kinetic + e.strain) / e0 - 1;
    drift = std::max(drift, std::abs(final_drift));
  }
  BOOST_TEST_MESSAGE("100 periods of 1B (" << modes.frequency(0) << " Hz) at dt 1e-5 s: max |drift| " << drift
                                           << ", final " << final_drift);
  BOOST_TEST(drift < 1e-6);
}
