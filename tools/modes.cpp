// modes: natural frequencies and mass-normalised mode shapes of the clamped wing plate.
//
// Reads   wing.h5 (del.wing/1: /structure/nodes, /structure/tris, /structure/clamped, /material)
// Writes  modes.h5 (del.modes/1, docs/modes.md)
// Sample runs:
//   modes wing.h5 -o modes.h5
//   modes wing.h5 --count 12 -o modes.h5
#include "libdel/structure/modes_file.hpp"
#include "tools/common/cli.hpp"

int main(int argc, char** argv) {
  del::cli::Tool tool(
      "modes",
      "Natural modes of the wing plate clamped along its root chord: the linear stiffness K0 (CST\n"
      "membrane + DST bending and transverse shear of Batoz and Lardeur 1989) and the consistent mass\n"
      "M (translational rho h, rotary rho h^3/12), K0 phi = omega^2 M phi by LAPACK dsygvx for the\n"
      "lowest K pairs. Writes frequencies (Hz), omega (rad/s), labels read off the shapes (1B, 1T, 2B,\n"
      "1C, ...: bending, torsion, chordwise, numbered by spanwise sign changes), mass-normalised\n"
      "shapes (phi^T M phi = 1; u, v, w in m and beta_x, beta_y in rad per node) and M itself.\n"
      "SI units throughout, as in wing.h5. Prints the frequency table on stdout.",
      "  modes wing.h5 -o modes.h5\n"
      "  modes wing.h5 --count 12 -o modes.h5");
  del::structure::ModesOptions o;
  auto& app = tool.app();
  app.add_option("wing", o.wing, "wing.h5 (schema del.wing/1) whose plate is analysed")->required();
  app.add_option("-o,--output", o.output, "modes.h5 to write (schema del.modes/1)")->required();
  app.add_option("--count", o.count, "Number of modes K, lowest first (1)")
      ->capture_default_str()
      ->check(CLI::Range(1, 2000));
  return tool.run(argc, argv,
                  [&](const del::cli::Context& ctx) { (void)del::structure::run_modes(o, ctx.provenance, ctx.log); });
}
