#pragma once
// Tunnel mode: the closed boundary of the air in the tunnel box around the wing (docs/wings.md).
// The wing surface comes from wing.h5 unchanged (not a node moved, added or dropped); the six
// box faces are meshed in 2-D with sizes graded from the wing, and the root wall y = 0 gets a
// hole whose edges are exactly the wing's root-loop edges.
#include <array>
#include <optional>
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/surface.hpp"

namespace del::advfront {

/// A named sizing of docs/wings.md. In tunnel mode the growth rate is chosen for the node count
/// (node_estimate.hpp), so that a named resolution means the same budget on any wing; in
/// surface mode, and as the start of that search, the nominal growth is used.
struct Resolution {
  std::string name;
  double growth;                     ///< size growth rate (1), nominal
  double h_max_chords;               ///< largest edge, root chords
  std::optional<long> target_nodes;  ///< node count the growth is chosen for in tunnel mode; none: keep `growth`
};
/// tiny (~1.3 k nodes), coarse (~8 k), production (~60 k); exit 3 for another name.
Resolution resolution_named(const std::string& name);

struct TunnelOptions {
  std::array<double, 2> box_x{-2.0, 4.0};  ///< root chords
  std::array<double, 2> box_z{-2.0, 2.0};  ///< root chords
  double y_factor = 2.0;                   ///< far wall at ceil(y_factor * semispan / c_r) root chords
};

struct TunnelSurface {
  Surface surface;  ///< wing nodes and triangles first (wing.h5 order), then the walls
  int n_wing_nodes = 0;
  double h_max = 0;       ///< m
  double root_chord = 0;  ///< m
  double growth = 0;      ///< the growth rate the walls were sized with (for the volume too)
};

/// Builds the closed tagged tunnel surface. `h_max`, when given (m), replaces the resolution's.
TunnelSurface tunnel_surface(const io::InputFile& wing, const TunnelOptions& opt, const Resolution& res,
                             std::optional<double> h_max, const Log& log);

}  // namespace del::advfront
