// advfront: the tetrahedral mesh of the air in the tunnel around the wing (tunnel mode, from
// wing.h5), or of the domain bounded by any closed tagged surface (--surface FILE.mesh|.msh),
// or a tetrahedral mesh made elsewhere (--import FILE.msh|.su2 [wing.h5], docs/mesh-import.md).
// Writes mesh.h5 (schema del.mesh/1, docs/mesh.md) and mesh.xdmf beside it. --export writes a
// mesh.h5 back out as Gmsh or SU2.
#include <filesystem>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/mesh_file.hpp"
#include "libdel/mesh/advfront/pipeline.hpp"
#include "libdel/mesh/advfront/tunnel.hpp"
#include "libdel/mesh/import/export.hpp"
#include "libdel/mesh/import/import_mesh.hpp"
#include "tools/common/cli.hpp"

namespace {

std::vector<std::pair<int, int>> parse_tag_map(const std::string& text) {
  // "from:to,from:to"
  std::vector<std::pair<int, int>> map;
  std::istringstream is(text);
  std::string item;
  while (std::getline(is, item, ',')) {
    const auto c = item.find(':');
    DEL_REQUIRE(c != std::string::npos, "--tag-map item '" << item << "' is not FROM:TO");
    try {
      map.emplace_back(std::stoi(item.substr(0, c)), std::stoi(item.substr(c + 1)));
    } catch (const std::exception&) {
      DEL_FAIL(bad_input, "--tag-map item '" << item << "' is not FROM:TO with integers");
    }
  }
  return map;
}

/// Import mode: checks everything before the output file is opened, so a refused mesh leaves
/// no mesh.h5.
void run_import(const std::string& volume, const std::string& wing_path, const std::string& output,
                const del::meshimport::ImportOptions& opt, const del::cli::Context& ctx) {
  using namespace del::meshimport;
  const double t_start = cpu_seconds();
  std::optional<del::io::InputFile> wing;
  std::optional<WingSurfaceRef> ref;
  if (!wing_path.empty()) {
    wing.emplace(wing_path, "del.wing", 1);
    ref = read_wing_surface(*wing);
  }
  ImportResult r = import_mesh(volume, opt, ref ? &*ref : nullptr, ctx.log);
  const double t_write = cpu_seconds();
  del::io::OutputFile out(output, del::advfront::kMeshSchema, del::advfront::kMeshVersion, ctx.provenance);
  if (wing) out.add_input("wing", *wing);
  write_import_attributes(out, r);
  del::advfront::write_mesh(out, r.mesh, r.topology, r.quality, r.info);
  out.commit();
  const std::string xdmf = std::filesystem::path(output).replace_extension(".xdmf").string();
  del::advfront::write_xdmf(output, xdmf, r.mesh, r.topology);
  const double t_end = cpu_seconds();
  std::ostringstream os;
  os << "mesh: " << r.mesh.nodes.size() << " nodes, " << r.mesh.tets.size() << " tets, " << r.topology.faces.size()
     << " faces, " << r.topology.edges.size() << " edges, " << r.topology.boundary_faces.size() << " boundary faces; "
     << r.checks.reoriented_cells << " cells re-oriented\n"
     << "CPU s: read " << r.cpu.read << ", tags " << r.cpu.tags << ", checks " << r.cpu.checks << ", wing " << r.cpu.wing
     << ", renumber " << r.cpu.renumber << ", topology " << r.cpu.topology << ", quality " << r.cpu.quality << ", write "
     << t_end - t_write << "; total " << t_end - t_start << "\n"
     << del::advfront::format_report(r.quality) << "\nwrote " << output << " and " << xdmf;
  ctx.log.result(os.str());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace del::advfront;
  del::cli::Tool tool("advfront",
                      "Advancing-front tetrahedral mesh of the air around the wing in the tunnel box (docs/wings.md), "
                      "or of the domain inside any closed tagged surface. Output: mesh.h5 (del.mesh/1) and an "
                      "XDMF file beside it; the quality report is printed and stored.",
                      "  advfront wing.h5 -o mesh.h5 --resolution coarse\n"
                      "  advfront --surface box.mesh -o mesh.h5 --growth 0.3\n"
                      "  advfront --surface part.msh --tag-map 11:1,12:2 -o mesh.h5\n"
                      "  advfront --import volume.msh wing.h5 -o mesh.h5        (Gmsh 2.2/4.1 with the wing kept)\n"
                      "  advfront --import case.su2 --tag farfield=2 --tag side=5 -o mesh.h5\n"
                      "  advfront --export mesh.h5 -o mesh.su2                  (or .msh; --msh-version 2.2, --binary)");
  auto& app = tool.app();
  std::string input, surface_path, output, resolution = "coarse", tag_map, debug_path;
  MesherOptions mo;
  TunnelOptions to;
  double growth = 0, h_max = 0;
  app.add_option("wing", input, "wing.h5 (del.wing/1): tunnel mode, or the wing of an --import");
  app.add_option("--surface", surface_path, "closed tagged surface (MEDIT .mesh or Gmsh 2.2 .msh) instead of a wing");
  app.add_option("-o,--output", output, "mesh file to write (mesh.h5)")->required();
  app.add_option("--resolution", resolution, "named sizing: tiny (~1.3 k nodes), coarse (~8 k), production (~60 k); in tunnel mode the growth "
                 "rate is chosen for that node count on the given wing (surface mode: nominal growth 0.6, 0.55, 0.18)")
      ->check(CLI::IsMember({"tiny", "coarse", "production"}))
      ->capture_default_str();
  app.add_option("--growth", growth, "size growth rate away from the surface (size gained per unit distance; "
                                     "default from --resolution)");
  app.add_option("--h-max", h_max, "largest edge length, m (default from --resolution; surface mode: unlimited); with a named "
                                   "resolution and no --growth, the growth is still chosen for its node count");
  app.add_option("--max-nodes", mo.max_nodes, "refuse (exit 3) a mesh estimated to need more nodes")->capture_default_str();
  app.add_option("--min-feature-ratio", mo.min_feature_ratio,
                 "smallest gap across the domain, as a fraction of the local surface size")->capture_default_str();
  app.add_option("--improve-passes", mo.improve_passes, "smoothing + swap rounds")->capture_default_str();
  app.add_option("--tag-map", tag_map, "surface mode: rename face tags, FROM:TO[,FROM:TO...]");
  std::string export_surface;
  app.add_option("--export-surface", export_surface, "also write the closed tagged boundary (MEDIT .mesh) that is meshed "
                                                     "(for other meshers, pipelines/bench_mesh.sh)");
  std::string import_path, export_path, msh_version = "4.1";
  std::vector<std::string> tag_rules;
  del::meshimport::ImportOptions io_opt;
  bool binary = false;
  app.add_option("--import", import_path,
                 "import a tetrahedral volume mesh (Gmsh .msh 2.2/4.1 ASCII or binary, SU2 .su2); the positional "
                 "file, if given, is its wing.h5: the wing-tagged nodes must be its surface nodes")
      ->group("Import / export");
  app.add_option("--tag", tag_rules, "import: face tag of a physical group / marker, NAME=TAG (NAME a name or group "
                                     "number); the names wing inflow outflow root_wall far_wall floor ceiling are known")
      ->group("Import / export");
  app.add_option("--match-tol", io_opt.match_tolerance,
                 "import: wing-node matching tolerance, m [1e-9 of the wing's bounding-box diagonal]")
      ->group("Import / export");
  app.add_flag("--keep-order", io_opt.keep_order,
               "import: keep the file's node and cell order (wing nodes still first) instead of renumbering")
      ->group("Import / export");
  app.add_option("--export", export_path, "write this mesh.h5 as -o FILE.msh (Gmsh) or FILE.su2 (SU2)")
      ->group("Import / export");
  app.add_option("--msh-version", msh_version, "export: Gmsh format version")
      ->check(CLI::IsMember({"2.2", "4.1"}))
      ->capture_default_str()
      ->group("Import / export");
  app.add_flag("--binary", binary, "export: binary Gmsh file")->group("Import / export");
  app.add_option("--debug-file", debug_path, "where the failing neighbourhood goes (default: OUTPUT.failure.vtk)");
  app.add_option("--box-x", to.box_x, "tunnel x range in root chords (inflow, outflow)")->capture_default_str();
  app.add_option("--box-z", to.box_z, "tunnel z range in root chords (floor, ceiling)")->capture_default_str();
  app.add_option("--box-y-factor", to.y_factor, "far wall at this times the semispan, rounded up to whole root chords")
      ->capture_default_str();
  return tool.run(argc, argv, [&](const del::cli::Context& ctx) {
    if (!export_path.empty()) {
      DEL_REQUIRE(import_path.empty() && surface_path.empty() && input.empty(),
                  "--export takes only the mesh.h5 to write out and -o");
      del::meshimport::write_volume_mesh(del::meshimport::read_mesh_h5(export_path), output, msh_version, binary);
      ctx.log.result("wrote " + output);
      return;
    }
    if (!import_path.empty()) {
      DEL_REQUIRE(surface_path.empty(), "give either --import or --surface, not both");
      io_opt.tag_rules = del::meshimport::parse_tag_rules(tag_rules);
      run_import(import_path, input, output, io_opt, ctx);
      return;
    }
    DEL_REQUIRE(tag_rules.empty(), "--tag is an --import option (surface mode renames tags with --tag-map)");
    DEL_REQUIRE(input.empty() != surface_path.empty(), "give either a wing file or --surface FILE, not both or neither");
    Resolution res = resolution_named(resolution);
    // An explicit growth sizes the tunnel walls too, not only the volume (the walls used to
    // keep the named resolution's growth, so --growth changed the boundary only partly).
    if (growth > 0) {
      res.growth = growth;
      res.target_nodes = 0;  // an explicit growth is kept, not chosen for the node count
    }
    mo.growth = res.growth;
    mo.debug_path = debug_path.empty() ? output + ".failure.vtk" : debug_path;
    std::filesystem::remove(mo.debug_path);
    MeshInfo info;
    info.growth = mo.growth;
    info.resolution = (growth > 0 || h_max > 0) ? "explicit" : resolution;
    Surface s;
    int keep = 0;
    std::optional<del::io::InputFile> wing;
    if (!surface_path.empty()) {
      s = read_surface(surface_path);
      if (!tag_map.empty()) remap_tags(s, parse_tag_map(tag_map));
      mo.h_max = h_max > 0 ? h_max : 1e30;
      keep = static_cast<int>(s.nodes.rows());
      info.fixed_block = "surface";
    } else {
      wing.emplace(input, "del.wing", 1);
      TunnelSurface ts = tunnel_surface(*wing, to, res, h_max, ctx.log);
      s = std::move(ts.surface);
      mo.h_max = ts.h_max;
      mo.growth = info.growth = ts.growth;
      keep = ts.n_wing_nodes;
      info.fixed_block = "wing";
    }
    if (!export_surface.empty()) write_medit(s, export_surface);
    info.h_max = mo.h_max;
    info.n_fixed_nodes = keep;
    MeshResult r = mesh_domain(s, keep, mo, ctx.log);
    del::io::OutputFile out(output, kMeshSchema, kMeshVersion, ctx.provenance);
    if (wing) out.add_input("wing", *wing);
    else {
      out.root().set_attr("input.surface.path", surface_path);
    }
    write_mesh(out, r.mesh, r.topology, r.quality, info);
    out.commit();
    const std::string xdmf = std::filesystem::path(output).replace_extension(".xdmf").string();
    write_xdmf(output, xdmf, r.mesh, r.topology);
    std::ostringstream os;
    os << "mesh: " << r.mesh.nodes.size() << " nodes, " << r.mesh.tets.size() << " tets, " << r.topology.faces.size()
       << " faces, " << r.topology.edges.size() << " edges, " << r.topology.boundary_faces.size()
       << " boundary faces; " << r.seconds_total << " s (front " << r.seconds_front << " s, improvement "
       << r.seconds_improve << " s)\n"
       << format_report(r.quality) << "\nwrote " << output << " and " << xdmf;
    ctx.log.result(os.str());
  });
}
