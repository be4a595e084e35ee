#pragma once
// The whole volume-meshing job on a closed tagged surface: checks, size field, advancing front,
// improvement, renumbering, topology, quality. Used by the advfront program in both modes.
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/mesh/advfront/front.hpp"
#include "libdel/mesh/advfront/improve.hpp"
#include "libdel/mesh/advfront/quality.hpp"
#include "libdel/mesh/advfront/surface.hpp"
#include "libdel/mesh/advfront/surface_check.hpp"
#include "libdel/mesh/advfront/topology.hpp"

namespace del::advfront {

struct MesherOptions {
  double growth = 0.25;             ///< size gained per unit distance from the surface (1)
  double h_max = 1e30;              ///< largest edge length wanted, m
  double min_feature_ratio = 0.15;  ///< see SurfaceCheckOptions
  long max_nodes = 1'000'000;       ///< refuse (Exit 3) a job estimated to need more nodes
  int improve_passes = 3;           ///< smoothing + swapping rounds
  std::string debug_path;           ///< VTK neighbourhood written on a meshing failure
  bool paranoid = false;            ///< FrontOptions::paranoid
};

struct MeshResult {
  TetMesh mesh;
  Topology topology;
  QualityReport quality;
  SurfaceReport surface;
  FrontStats front;
  ImproveStats improve;
  long estimated_nodes = 0;
  double seconds_front = 0, seconds_improve = 0, seconds_total = 0;
};

/// Estimated node count of a mesh that follows `size` inside the surface's domain
/// (node_estimate.hpp; the domain by ray parity).
long estimate_nodes(const Surface& s, const class SizeField& size);

/// Meshes the domain bounded by `s` (its first `keep` nodes stay first, in order; the rest is
/// renumbered by reverse Cuthill-McKee). `s` is checked and oriented outward in place.
MeshResult mesh_domain(Surface& s, int keep, const MesherOptions& opt, const Log& log);

}  // namespace del::advfront
