// The selective in-plane mass remedy on the FX-35 tunnel plate at default resolution (wing.h5 from
// `wingmesh data/wings/fx35-tdt.toml`): large-amplitude 1B free vibration with and without it.
// Validation label: ~95 s CPU (two runs of 3 periods at 4.7 and 10.8 us, plus a small one).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "libdel/io/product.hpp"
#include "libdel/structure/corotational/dynamics.hpp"
#include "libdel/structure/corotational/mass.hpp"
#include "libdel/structure/modes.hpp"
#include "libdel/structure/modes_file.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

using namespace del;
using namespace del::corotational;

namespace {

// 1B frequency from the zero crossings of the tip w over 3 periods, after a kick in the linear 1B
// shape with peak transverse velocity `w_dot` (m/s); also the peak tip |w|.
struct Result {
  double frequency_hz = 0, peak = 0, drift = 0;
};

Result first_bending(const structure::Plate& plate, const structure::PlateModes& modes, double w_dot,
                     const MassScaling& scaling) {
  const auto& mesh = plate.mesh;
  const Eigen::VectorXd phi = modes.shapes.col(0);
  Index tip = 0;
  for (Index i = 0; i < mesh.n_nodes(); ++i)
    if (std::abs(phi(5 * i + 2)) > std::abs(phi(5 * tip + 2))) tip = i;
  const CorotationalPlate model(mesh, plate.material);
  const auto mass = scaled_mass(mesh, plate.material, scaling);
  ExplicitDynamics dyn(model, mass);
  const double dt = stable_step(
      highest_frequencies(structure::assemble_stiffness(mesh, plate.material), mass, dyn.dofs()).max(), 0.9);
  PlateState s = dyn.rest();
  s.v = (w_dot / std::abs(phi(5 * tip + 2))) * phi;
  const double e0 = dyn.kinetic_energy(s.v);
  Energies e;
  std::vector<double> crossings;
  double prev = 0, t_prev = 0;
  Result r;
  for (long step = 1; crossings.size() < 7; ++step) {
    dyn.step(s, dt, {}, e);
    const double w = s.q(5 * tip + 2);
    if (step > 1 && prev * w < 0) crossings.push_back(t_prev + dt * prev / (prev - w));
    prev = w;
    t_prev = s.time;
    r.peak = std::max(r.peak, std::abs(w));
    r.drift = std::max(r.drift, std::abs((e.kinetic + e.strain) / e0 - 1));
  }
  r.frequency_hz = 0.5 * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(selective_mass_keeps_the_large_amplitude_first_bending_of_the_fx35) {
  // Expected (docs/structure-method.md): the added mass acts only on velocity differences across an
  // element, O(beta (h_e/L)^2) of the shortening inertia; on the 4 x 4 test plate (h_e/L = 1/4) it
  // moved the large-amplitude 1B by -0.15 %, so on this plate (~15 cells along the span) it must be
  // well below 0.05 % (measured -0.004 %), while the hardening itself (+3 % at a 0.105 m tip
  // amplitude) is far larger; the small-amplitude 1B matches the linear modes within 0.1 % (the
  // rotary remedy's < 0.07 % and the scheme's phase error).
  const test::TempDir dir("selective_long");
  const std::string wing = dir.file("wing.h5");
  const std::string cmd =
      std::string(DEL_BIN_DIR) + "/wingmesh -q " + DEL_SOURCE_DIR + "/data/wings/fx35-tdt.toml -o " + wing;
  BOOST_REQUIRE(test::run_program(cmd) == 0);
  const io::InputFile file(wing, del::io::schema::wing);
  const structure::Plate plate = structure::read_plate(file);
  const auto modes = structure::plate_modes(plate.mesh, plate.material, 1);
  const MassScaling rotary{6.0, 1.0}, selective{6.0, 1.0, 2.5};
  const Result small = first_bending(plate, modes, 3e-3, selective);
  const Result large_rot = first_bending(plate, modes, 4.7, rotary);
  const Result large_sel = first_bending(plate, modes, 4.7, selective);
  BOOST_TEST_MESSAGE("FX-35 default plate ("
                     << plate.mesh.n_nodes() << " nodes): 1B linear " << modes.frequency(0) << " Hz, small amplitude "
                     << small.frequency_hz << " Hz; tip " << large_rot.peak << " m: rotary x6 "
                     << large_rot.frequency_hz << " Hz, + selective 2.5 " << large_sel.frequency_hz << " Hz ("
                     << 100 * (large_sel.frequency_hz / large_rot.frequency_hz - 1) << " %), energy drift "
                     << large_sel.drift);
  BOOST_TEST(std::abs(small.frequency_hz / modes.frequency(0) - 1) < 1e-3);
  BOOST_TEST(large_rot.frequency_hz > 1.02 * small.frequency_hz);
  BOOST_TEST(std::abs(large_sel.frequency_hz / large_rot.frequency_hz - 1) < 5e-4);
  BOOST_TEST(large_sel.drift < 1e-5);
}
