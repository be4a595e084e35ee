// modal-ke on a real structure-only run: with every mode of the plate, the modal energies add up
// to the kinetic energy (M-orthogonality of the modes) to round-off, and a run kicked in mode k
// carries its energy in mode k.
#include <boost/test/unit_test.hpp>

#include "libdel/io/product.hpp"
#include "tests/support/run_program.hpp"
#include "tests/support/temp_dir.hpp"

using del::test::run_program;

BOOST_AUTO_TEST_CASE(modal_energies_of_a_structure_only_run) {
  const del::test::TempDir d("mke-run");
  const std::string bin = DEL_BIN_DIR, w = d.file("wing.h5"), m = d.file("modes.h5");
  BOOST_REQUIRE(
      run_program(bin + "/wingmesh " DEL_SOURCE_DIR "/data/wings/fx35-tdt.toml --resolution tiny -q -o " + w) == 0);
  // Every free freedom of the tiny plate: 35 free nodes x 5.
  BOOST_REQUIRE(run_program(bin + "/modes " + w + " --count 175 -q -o " + m) == 0);
  // Kick in mode 2 (1T) with physical masses, so the run's mass is the modes' mass.
  const std::string run = d.file("run");
  BOOST_REQUIRE(run_program(bin + "/delrun --structure-only " + w + " " + m +
                            " --kick-mode 2 --kick-velocity 0.01 --duration 0.01 "
                            "--rotary-scaling 1 --in-plane-scaling 1 --state-every 50 -q -o " +
                            run) == 0);
  const std::string mk = d.file("mke.h5");
  BOOST_REQUIRE(run_program(bin + "/modal-ke " + run + "/history.h5 " + m + " --modes 175 -q -o " + mk) == 0);
  const del::io::InputFile f(mk, del::io::schema::modal_ke);
  del::h5::Dims dims;
  const auto ke = f.root().read<double>("kinetic_energy", {0, 175}, &dims);
  const auto total = f.root().read<double>("total_kinetic_energy", {dims[0], 1});
  const auto un = f.root().read<double>("uncaptured_fraction", {dims[0], 1});
  BOOST_REQUIRE(dims[0] >= 3u);
  for (std::size_t i = 0; i < dims[0]; ++i) {
    if (total[i] <= 0) continue;
    // All modes: nothing is missed but round-off of the eigensolver's M-orthonormality.
    BOOST_TEST(std::abs(un[i]) < 1e-9, "sample " << i << ": uncaptured " << un[i]);
    // The kicked mode holds the energy: the small kick keeps nonlinear transfer below 1e-4.
    BOOST_TEST(ke[i * 175 + 1] / total[i] > 0.9999, "sample " << i << ": mode 2 share " << ke[i * 175 + 1] / total[i]);
  }
}
