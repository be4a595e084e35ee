#pragma once
// The `modes` stage: the plate read from wing.h5 (docs/wing.md, /structure and /material), its
// natural modes written to modes.h5 (docs/modes.md).
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"
#include "libdel/structure/modes.hpp"

namespace del::structure {

struct Plate {
  PlateMesh mesh;
  PlateMaterial material;
};

/// The plate of a del.wing/1 file: /structure/nodes, /structure/tris, /structure/clamped and the
/// /material attributes. Fails with Exit::bad_input naming the file and the dataset or attribute
/// that is missing or wrong, or when no node is clamped.
Plate read_plate(const io::InputFile& wing);

/// Writes the modes (and the mass matrix they are normalised with) into a del.modes/1 file.
void write_modes(const io::OutputFile& out, const PlateMesh& mesh, const PlateModes& modes);

/// The frequency table `modes` prints: mode, frequency (Hz), label, generalised mass, shares.
std::string modes_table(const PlateModes& modes);

struct ModesOptions {
  std::string wing;    ///< input wing.h5
  std::string output;  ///< modes.h5 to write
  int count = 8;       ///< number of modes K
};

/// The whole `modes` program: reads, computes, writes atomically (nothing is left under
/// `output` on failure), prints the table on stdout and notes through `log`.
PlateModes run_modes(const ModesOptions& options, const io::Provenance& provenance, const Log& log);

}  // namespace del::structure
