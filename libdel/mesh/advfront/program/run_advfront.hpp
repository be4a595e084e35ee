#pragma once
// The whole `advfront` program behind its command line (tools/advfront.cpp): one of four modes,
// chosen by the inputs given.
//   tunnel   wing.h5                the air in the tunnel box around the wing (tunnel.hpp)
//   surface  --surface FILE         the domain inside a closed tagged surface (.mesh or .msh)
//   import   --import FILE [wing]   a tetrahedral mesh made elsewhere (docs/mesh-import.md)
//   export   --export mesh.h5       a mesh.h5 written back out as Gmsh or SU2
// The first three write mesh.h5 (docs/mesh.md) atomically and its XDMF companion beside it, and
// print the counts and the quality report.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/pipeline.hpp"
#include "libdel/mesh/advfront/tunnel.hpp"

namespace del::advfront {

/// What the command line asks; "not given" is an empty optional.
struct AdvfrontOptions {
  std::string output;                      ///< -o: mesh.h5 (or the .msh / .su2 of --export)
  std::optional<std::string> wing;         ///< wing.h5: tunnel mode, or the wing of an --import
  std::optional<std::string> surface;      ///< --surface FILE.mesh|FILE.msh
  std::optional<std::string> import_mesh;  ///< --import FILE.msh|FILE.su2
  std::optional<std::string> export_mesh;  ///< --export mesh.h5

  // Sizing (tunnel and surface modes).
  std::string resolution = "coarse";  ///< tiny, coarse or production
  std::optional<double> growth;       ///< kept as given (not chosen for the node count)
  std::optional<double> h_max;        ///< m; surface mode: unlimited when not given
  long max_nodes = MesherOptions{}.max_nodes;
  double min_feature_ratio = MesherOptions{}.min_feature_ratio;
  int improve_passes = MesherOptions{}.improve_passes;
  bool paranoid = false;                      ///< FrontOptions::paranoid
  std::optional<std::string> debug_file;      ///< failure neighbourhood; default OUTPUT.failure.vtk
  std::optional<std::string> tag_map;         ///< surface mode: FROM:TO[,FROM:TO...]
  std::optional<std::string> export_surface;  ///< also write the meshed boundary (MEDIT .mesh)
  TunnelOptions tunnel;

  // Import and export.
  std::vector<std::string> tag_rules;     ///< import: NAME=TAG
  std::optional<double> match_tolerance;  ///< import: m; default from the wing's size
  bool keep_order = false;                ///< import: keep the file's node and cell order
  std::string msh_version = "4.1";        ///< export: Gmsh version
  bool binary = false;                    ///< export: binary Gmsh
};

/// Runs the mode the options name. Bad input (a combination of modes, a file refused, sizes
/// out of range) is del::Error(bad_input); a mesher failure del::Error(compute). Nothing is
/// left under `output` on failure.
void run_advfront(const AdvfrontOptions& o, const io::Provenance& provenance, const Log& log);

/// "FROM:TO,FROM:TO" as pairs of tags (--tag-map); exit 3 for an item that is not FROM:TO.
std::vector<std::pair<int, int>> parse_tag_map(const std::string& text);

}  // namespace del::advfront
