#pragma once
// The wing product, wing.h5 (schema del.wing/1, docs/wing.md), and its XDMF companion that lets
// ParaView open the plate and the surface straight from the HDF5 datasets.
#include <string>

#include "libdel/coupling/wing_model.hpp"
#include "libdel/io/product.hpp"

namespace del::coupling {

/// Writes every dataset of docs/wing.md into `out` (not committed here).
/// `wing_text`: the wing definition file as read, kept for reproducibility.
void write_wing_file(const WingModel& model, const std::string& wing_text, const io::OutputFile& out);

/// XDMF 3 file describing /structure and /surface of the HDF5 file `h5_name` (a path relative
/// to the XDMF file's folder, normally the bare file name). Written atomically.
void write_wing_xdmf(const WingModel& model, const std::string& h5_name, const std::string& xdmf_path);

}  // namespace del::coupling
