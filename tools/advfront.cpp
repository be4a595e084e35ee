// advfront: the tetrahedral mesh of the air in the tunnel around the wing (tunnel mode, from
// wing.h5), or of the domain bounded by any closed tagged surface (--surface FILE.mesh|.msh),
// or a tetrahedral mesh made elsewhere (--import FILE.msh|.su2 [wing.h5], docs/mesh-import.md).
// Writes mesh.h5 (schema del.mesh/1, docs/mesh.md) and mesh.xdmf beside it. --export writes a
// mesh.h5 back out as Gmsh or SU2. The modes are run_advfront's (libdel/mesh/advfront/program).
#include "libdel/mesh/advfront/program/run_advfront.hpp"
#include "tools/common/cli.hpp"

int main(int argc, char** argv) {
  using namespace del::advfront;
  del::cli::Tool tool(
      "advfront",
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
  AdvfrontOptions o;
  app.add_option("wing", o.wing, "wing.h5 (del.wing/1): tunnel mode, or the wing of an --import");
  app.add_option("--surface", o.surface, "closed tagged surface (MEDIT .mesh or Gmsh 2.2 .msh) instead of a wing");
  app.add_option("-o,--output", o.output, "mesh file to write (mesh.h5)")->required();
  app.add_option("--resolution", o.resolution,
                 "named sizing: tiny (~1.3 k nodes), coarse (~8 k), production (~60 k); in tunnel mode the growth "
                 "rate is chosen for that node count on the given wing (surface mode: nominal growth 0.6, 0.55, 0.18)")
      ->check(CLI::IsMember({"tiny", "coarse", "production"}))
      ->capture_default_str();
  app.add_option("--growth", o.growth,
                 "size growth rate away from the surface (size gained per unit distance; "
                 "default from --resolution)");
  app.add_option("--h-max", o.h_max,
                 "largest edge length, m (default from --resolution; surface mode: unlimited); with a named "
                 "resolution and no --growth, the growth is still chosen for its node count");
  app.add_option("--max-nodes", o.max_nodes, "refuse (exit 3) a mesh estimated to need more nodes")
      ->capture_default_str();
  app.add_option("--min-feature-ratio", o.min_feature_ratio,
                 "smallest gap across the domain, as a fraction of the local surface size")
      ->capture_default_str();
  app.add_option("--improve-passes", o.improve_passes, "smoothing + swap rounds")->capture_default_str();
  app.add_option("--tag-map", o.tag_map, "surface mode: rename face tags, FROM:TO[,FROM:TO...]");
  app.add_option("--export-surface", o.export_surface,
                 "also write the closed tagged boundary (MEDIT .mesh) that is meshed "
                 "(for other meshers, pipelines/bench_mesh.sh)");
  app.add_option("--import", o.import_mesh,
                 "import a tetrahedral volume mesh (Gmsh .msh 2.2/4.1 ASCII or binary, SU2 .su2); the positional "
                 "file, if given, is its wing.h5: the wing-tagged nodes must be its surface nodes")
      ->group("Import / export");
  app.add_option("--tag", o.tag_rules,
                 "import: face tag of a physical group / marker, NAME=TAG (NAME a name or group "
                 "number); the names wing inflow outflow root_wall far_wall floor ceiling are known")
      ->group("Import / export");
  app.add_option("--match-tol", o.match_tolerance,
                 "import: wing-node matching tolerance, m [1e-9 of the wing's bounding-box diagonal]")
      ->group("Import / export");
  app.add_flag("--keep-order", o.keep_order,
               "import: keep the file's node and cell order (wing nodes still first) instead of renumbering")
      ->group("Import / export");
  app.add_option("--export", o.export_mesh, "write this mesh.h5 as -o FILE.msh (Gmsh) or FILE.su2 (SU2)")
      ->group("Import / export");
  app.add_option("--msh-version", o.msh_version, "export: Gmsh format version")
      ->check(CLI::IsMember({"2.2", "4.1"}))
      ->capture_default_str()
      ->group("Import / export");
  app.add_flag("--binary", o.binary, "export: binary Gmsh file")->group("Import / export");
  app.add_option("--debug-file", o.debug_file, "where the failing neighbourhood goes (default: OUTPUT.failure.vtk)");
  app.add_option("--box-x", o.tunnel.box_x, "tunnel x range in root chords (inflow, outflow)")->capture_default_str();
  app.add_option("--box-z", o.tunnel.box_z, "tunnel z range in root chords (floor, ceiling)")->capture_default_str();
  app.add_option("--box-y-factor", o.tunnel.y_factor,
                 "far wall at this times the semispan, rounded up to whole root chords")
      ->capture_default_str();
  app.add_flag("--paranoid", o.paranoid,
               "test every new front face against the faces near it (about twice the run "
               "time); a front that crosses itself stops with exit 1 naming the place");
  return tool.run(argc, argv, [&](const del::cli::Context& ctx) { run_advfront(o, ctx.provenance, ctx.log); });
}
