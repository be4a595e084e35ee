#pragma once
// The advancing-front volume mesher (Lohner & Parikh, "Generation of three-dimensional
// unstructured grids by the advancing-front method", Int. J. Numer. Meth. Fluids 8, 1988;
// Peraire, Peiro & Morgan 1992 for the point-placement rule). The front starts as the boundary
// triangulation oriented into the domain. Repeatedly the smallest active face takes an apex:
// either an existing front node near the ideal point or the ideal point itself, placed at the
// local size of the background field; a tetrahedron is accepted only if it is positive (exact
// orientation), crosses no front face or edge, contains no front node and passes a quality
// threshold that is relaxed stepwise for faces that keep failing. Faces that fail at every
// level trigger the cavity recovery: the tetrahedra near the face are removed (the cavity grows
// with each attempt at the same place) and the enlarged cavity is meshed again. Recoveries are
// few (FrontOptions::max_recoveries, a few per place): a face still stuck is parked, the front
// closes around it, and each pocket of parked faces left at the end is made star-shaped with
// respect to one new point by removing the tetrahedra behind the faces that see it badly, then
// filled from that point (star_fill.hpp); a pocket that does not become star-shaped is handed
// back to the front, a few times, with another perturbation and more recoveries. The mesher therefore ends with a valid mesh or a
// del::Error (Exit::compute) naming the place, never a hang.
// The parts: front_state.hpp (the nodes, tetrahedra and front faces and the operations that
// keep them consistent), candidate_check.hpp (is a tetrahedron acceptable), pocket_fill.hpp
// (the fill at the end); front.cpp holds the policy that drives them.
#include <array>
#include <string>
#include <vector>

#include "libdel/core/log.hpp"
#include "libdel/mesh/advfront/geometry.hpp"
#include "libdel/mesh/advfront/size_field.hpp"
#include "libdel/mesh/advfront/surface.hpp"

namespace del::advfront {

struct FrontOptions {
  long max_nodes = 2'000'000;  ///< hard cap while meshing (a packing key needs < 2^21)
  int max_recoveries = 5;      ///< cavity recoveries; later stuck faces are parked for the pocket fill
  std::string debug_path;      ///< legacy VTK of the failing neighbourhood ("" = none)
  /// Tests every new front face exactly against the live faces near it when it is made (about
  /// twice the run time): a front that crosses itself ends in del::Error(compute) naming the
  /// first step that broke it, with the neighbourhood in debug_path (front_state.hpp).
  bool paranoid = false;
};

struct TetMesh {
  std::vector<Vec3> nodes;               ///< boundary nodes first (surface order), then new ones
  std::vector<std::array<int, 4>> tets;  ///< positively oriented
  int n_boundary_nodes = 0;
};

struct FrontStats {
  long recoveries = 0;      ///< cavity recoveries run
  long tets_removed = 0;    ///< tetrahedra removed by them
  long face_attempts = 0;   ///< front faces taken from the queue
  long pockets_filled = 0;  ///< pockets left by parked faces, filled from a kernel point (star_fill.hpp)
  long pocket_tets = 0;     ///< tetrahedra made by those fills
  long refronts = 0;        ///< pockets handed back to the front (not star-shaped after growing)
  double seconds = 0;
};

/// Fills the domain bounded by `s` (outward oriented, checked by check_and_orient).
TetMesh advance_front(const Surface& s, const SizeField& size, const FrontOptions& opt, const Log& log,
                      FrontStats* stats = nullptr);

/// Legacy-VTK file of some triangles and tetrahedra (debug output ParaView opens).
void write_debug_vtk(const std::string& path, const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& tris,
                     const std::vector<std::array<int, 4>>& tets);

}  // namespace del::advfront
