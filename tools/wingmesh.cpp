// wingmesh: wing definition (TOML) -> wing.h5 (schema del.wing/1, docs/wing.md).
//
// Reads data/wings/<wing>.toml (planform in root chords, root chord in metres, airfoil, plate,
// material, named resolutions) and the airfoil table (data/airfoils/), and writes, in SI units:
// the planform, the airfoil as used, the plate triangle mesh (root clamped), the flow-surface
// triangulation (upper and lower skins, tip closed by a thickness band, root loop open), and
// the DEL coupling data (surface-node hosts; 13 Dunavant points per plate triangle with their
// host surface triangles). Also writes <output>.xdmf beside the HDF5 file for ParaView, and
// on request the surface as a MEDIT .mesh (face tag 1).
//
// Sample runs:
//   wingmesh data/wings/fx35-tdt.toml -o wing.h5
//   wingmesh data/wings/fwing-atm.toml --resolution tiny -o wing.h5 --export-surface wing-surface.mesh
#include <filesystem>
#include <fstream>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/core/log.hpp"
#include "libdel/coupling/wing_file.hpp"
#include "libdel/coupling/wing_model.hpp"
#include "libdel/mesh/medit.hpp"
#include "tools/common/cli.hpp"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream os;
  os << f.rdbuf();
  return os.str();
}

std::string xdmf_path_for(const std::string& h5) {
  std::filesystem::path p(h5);
  return p.replace_extension(".xdmf").string();
}

}  // namespace

int main(int argc, char** argv) {
  del::cli::Tool tool(
      "wingmesh",
      "Builds the wing product wing.h5 from a wing definition: planform and airfoil, the plate\n"
      "triangle mesh (root chord clamped), the flow-surface triangulation (upper and lower skins,\n"
      "tip closed by a thickness band, root section open) and the DEL coupling data. SI units in\n"
      "the output; lengths in the wing file and the size options are in root chords.\n"
      "Also writes <output>.xdmf (open it in ParaView).",
      "  wingmesh data/wings/fx35-tdt.toml -o wing.h5\n"
      "  wingmesh data/wings/fwing-atm.toml --resolution tiny -o wing.h5 --export-surface surface.mesh\n"
      "  wingmesh data/wings/fx35-atm.toml --plate-size 0.05 --surface-max-size 0.04 -o wing.h5");
  auto& app = tool.app();
  std::string input, output, export_surface;
  del::coupling::WingMeshOptions opt;
  double plate_size = 0, edge_size = 0, max_size = 0;
  app.add_option("wing", input, "Wing definition file (TOML), e.g. data/wings/fx35-tdt.toml")->required();
  app.add_option("-o,--output", output, "Output file (HDF5, schema del.wing/1)")->required();
  app.add_option("--resolution", opt.resolution, "Named mesh resolution of the wing file: tiny (tests), coarse, fine")
      ->check(CLI::IsMember({"tiny", "coarse", "fine"}))
      ->capture_default_str();
  app.add_option("--plate-size", plate_size, "Longest plate triangle edge, root chords (default: the resolution's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--surface-edge-size", edge_size,
                 "Surface triangle size at the leading edge and tip (twice at the trailing edge), root chords")
      ->check(CLI::PositiveNumber);
  app.add_option("--surface-max-size", max_size, "Surface triangle size away from the edges, root chords")
      ->check(CLI::PositiveNumber);
  app.add_option("--airfoils", opt.airfoil_dir,
                 "Folder of airfoil tables (default: ../airfoils beside the wing file's folder)");
  app.add_option("--export-surface", export_surface, "Also write the flow surface as a MEDIT .mesh file (face tag 1)");

  return tool.run(argc, argv, [&](const del::cli::Context& ctx) {
    const del::Timer timer;
    if (plate_size > 0) opt.plate_size = plate_size;
    if (edge_size > 0) opt.surface_edge_size = edge_size;
    if (max_size > 0) opt.surface_max_size = max_size;
    const auto def = del::geometry::read_wing_definition(input);
    const auto model = del::coupling::build_wing_model(def, opt);

    del::io::OutputFile out(output, del::io::schema::wing, ctx.provenance);
    del::coupling::write_wing_file(model, read_text(input), out);
    out.commit();
    const std::string xdmf = xdmf_path_for(output);
    del::coupling::write_wing_xdmf(model, std::filesystem::path(output).filename().string(), xdmf);
    if (!export_surface.empty())
      del::mesh::write_medit_surface(export_surface, model.surface.nodes, model.surface.tris, 1);

    std::istringstream summary(del::coupling::wing_summary(model));
    for (std::string line; std::getline(summary, line);) ctx.log.result(line);
    std::ostringstream os;
    os << "wrote " << output << " and " << xdmf << (export_surface.empty() ? "" : " and " + export_surface) << " in "
       << timer.seconds() << " s";
    ctx.log.result(os.str());
  });
}
