#include "libdel/mesh/advfront/program/run_advfront.hpp"

#include <filesystem>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/io/schemas.hpp"
#include "libdel/mesh/advfront/mesh_file.hpp"
#include "libdel/mesh/import/export.hpp"
#include "libdel/mesh/import/import_mesh.hpp"

namespace del::advfront {
namespace {

std::string xdmf_beside(const std::string& output) {
  return std::filesystem::path(output).replace_extension(".xdmf").string();
}

/// --export: a mesh.h5 written back out as Gmsh or SU2.
void run_export(const AdvfrontOptions& o, const Log& log) {
  DEL_REQUIRE(!o.import_mesh && !o.surface && !o.wing, "--export takes only the mesh.h5 to write out and -o");
  meshimport::write_volume_mesh(meshimport::read_mesh_h5(*o.export_mesh), o.output, o.msh_version, o.binary);
  log.result("wrote " + o.output);
}

/// --import: checks everything before the output file is opened, so a refused mesh leaves no
/// mesh.h5.
void run_import(const AdvfrontOptions& o, const io::Provenance& provenance, const Log& log) {
  using namespace del::meshimport;
  DEL_REQUIRE(!o.surface, "give either --import or --surface, not both");
  ImportOptions opt;
  opt.tag_rules = parse_tag_rules(o.tag_rules);
  if (o.match_tolerance) opt.match_tolerance = *o.match_tolerance;
  opt.keep_order = o.keep_order;
  const double t_start = cpu_seconds();
  std::optional<io::InputFile> wing;
  std::optional<WingSurfaceRef> ref;
  if (o.wing) {
    wing.emplace(*o.wing, io::schema::wing);
    ref = read_wing_surface(*wing);
  }
  ImportResult r = import_mesh(*o.import_mesh, opt, ref ? &*ref : nullptr, log);
  const double t_write = cpu_seconds();
  io::OutputFile out(o.output, io::schema::mesh, provenance);
  if (wing) out.add_input("wing", *wing);
  write_import_attributes(out, r);
  write_mesh(out, r.mesh, r.topology, r.quality, r.info);
  out.commit();
  const std::string xdmf = xdmf_beside(o.output);
  write_xdmf(o.output, xdmf, r.mesh, r.topology);
  const double t_end = cpu_seconds();
  std::ostringstream os;
  os << "mesh: " << r.mesh.nodes.size() << " nodes, " << r.mesh.tets.size() << " tets, " << r.topology.faces.size()
     << " faces, " << r.topology.edges.size() << " edges, " << r.topology.boundary_faces.size() << " boundary faces; "
     << r.checks.reoriented_cells << " cells re-oriented\n"
     << "CPU s: read " << r.cpu.read << ", tags " << r.cpu.tags << ", checks " << r.cpu.checks << ", wing "
     << r.cpu.wing << ", renumber " << r.cpu.renumber << ", topology " << r.cpu.topology << ", quality "
     << r.cpu.quality << ", write " << t_end - t_write << "; total " << t_end - t_start << "\n"
     << format_report(r.quality) << "\nwrote " << o.output << " and " << xdmf;
  log.result(os.str());
}

/// Tunnel and surface modes: the boundary, then mesh_domain.
void run_mesher(const AdvfrontOptions& o, const io::Provenance& provenance, const Log& log) {
  DEL_REQUIRE(o.tag_rules.empty(), "--tag is an --import option (surface mode renames tags with --tag-map)");
  DEL_REQUIRE(o.wing.has_value() != o.surface.has_value(),
              "give either a wing file or --surface FILE, not both or neither");
  DEL_REQUIRE(!o.growth || *o.growth > 0, "--growth must be positive, got " << *o.growth);
  DEL_REQUIRE(!o.h_max || *o.h_max > 0, "--h-max must be positive, got " << *o.h_max);
  Resolution res = resolution_named(o.resolution);
  // An explicit growth sizes the tunnel walls too, not only the volume (the walls used to
  // keep the named resolution's growth, so --growth changed the boundary only partly), and is
  // kept, not chosen for the node count.
  if (o.growth) {
    res.growth = *o.growth;
    res.target_nodes.reset();
  }
  MesherOptions mo;
  mo.max_nodes = o.max_nodes;
  mo.min_feature_ratio = o.min_feature_ratio;
  mo.improve_passes = o.improve_passes;
  mo.paranoid = o.paranoid;
  mo.growth = res.growth;
  mo.debug_path = o.debug_file.value_or(o.output + ".failure.vtk");
  std::filesystem::remove(mo.debug_path);
  MeshInfo info;
  info.growth = mo.growth;
  info.resolution = (o.growth || o.h_max) ? "explicit" : o.resolution;
  Surface s;
  int keep = 0;
  std::optional<io::InputFile> wing;
  if (o.surface) {
    s = read_surface(*o.surface);
    if (o.tag_map) remap_tags(s, parse_tag_map(*o.tag_map));
    mo.h_max = o.h_max.value_or(1e30);
    keep = static_cast<int>(s.nodes.rows());
    info.fixed_block = "surface";
  } else {
    wing.emplace(*o.wing, io::schema::wing);
    TunnelSurface ts = tunnel_surface(*wing, o.tunnel, res, o.h_max, log);
    s = std::move(ts.surface);
    mo.h_max = ts.h_max;
    mo.growth = info.growth = ts.growth;
    keep = ts.n_wing_nodes;
    info.fixed_block = "wing";
  }
  if (o.export_surface) write_medit(s, *o.export_surface);
  info.h_max = mo.h_max;
  info.n_fixed_nodes = keep;
  MeshResult r = mesh_domain(s, keep, mo, log);
  io::OutputFile out(o.output, io::schema::mesh, provenance);
  if (wing)
    out.add_input("wing", *wing);
  else
    out.root().set_attr("input.surface.path", *o.surface);
  write_mesh(out, r.mesh, r.topology, r.quality, info);
  out.commit();
  const std::string xdmf = xdmf_beside(o.output);
  write_xdmf(o.output, xdmf, r.mesh, r.topology);
  std::ostringstream os;
  os << "mesh: " << r.mesh.nodes.size() << " nodes, " << r.mesh.tets.size() << " tets, " << r.topology.faces.size()
     << " faces, " << r.topology.edges.size() << " edges, " << r.topology.boundary_faces.size() << " boundary faces; "
     << r.seconds_total << " s (front " << r.seconds_front << " s, improvement " << r.seconds_improve << " s)\n"
     << format_report(r.quality) << "\nwrote " << o.output << " and " << xdmf;
  log.result(os.str());
}

}  // namespace

std::vector<std::pair<int, int>> parse_tag_map(const std::string& text) {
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

void run_advfront(const AdvfrontOptions& o, const io::Provenance& provenance, const Log& log) {
  if (o.export_mesh) return run_export(o, log);
  if (o.import_mesh) return run_import(o, provenance, log);
  run_mesher(o, provenance, log);
}

}  // namespace del::advfront
