#include "libdel/mesh/advfront/pipeline.hpp"

#include <cmath>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/size_field.hpp"

namespace del::advfront {

long estimate_nodes(const Surface& s, double domain_volume, const SizeField& size) {
  const Vec3 lo = s.nodes.colwise().minCoeff().transpose(), hi = s.nodes.colwise().maxCoeff().transpose();
  const int n = 24;
  const Vec3 step = (hi - lo) / n;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 p = lo + Vec3((i + 0.5) * step.x(), (j + 0.5) * step.y(), (k + 0.5) * step.z());
        const double h = size(p);
        sum += 1.0 / (h * h * h);
      }
  const double box = step.prod() * n * n * n;
  // A mesh of edge h has about one node per 0.55 h^3 (measured on the test meshes of
  // tests/advfront and the tiny tunnel meshes; a regular tet has volume h^3/8.5).
  const double inside = sum * step.prod() * (domain_volume / box) / 0.55;
  return static_cast<long>(inside) + s.nodes.rows();
}

MeshResult mesh_domain(Surface& s, int keep, const MesherOptions& opt, const Log& log) {
  Timer total;
  MeshResult res;
  res.surface = check_and_orient(s, {opt.min_feature_ratio}, log);
  const int nb = static_cast<int>(s.nodes.rows());
  std::vector<Vec3> pts(nb);
  for (int i = 0; i < nb; ++i) pts[i] = s.nodes.row(i).transpose();
  const SizeField size(pts, res.surface.node_size, opt.growth, opt.h_max);
  res.estimated_nodes = estimate_nodes(s, res.surface.domain_volume, size);
  DEL_REQUIRE(res.estimated_nodes <= opt.max_nodes,
              s.source << ": these sizes need about " << res.estimated_nodes << " nodes, more than the limit of "
                       << opt.max_nodes << " (--max-nodes); coarsen the surface, raise --growth or lower --h-max");
  {
    std::ostringstream os;
    os << "surface: " << nb << " nodes, " << s.tris.rows() << " triangles, " << res.surface.components
       << " closed pieces, domain volume " << res.surface.domain_volume << " m^3, sizes " << size.h_min()
       << " .. " << opt.h_max << " m, growth " << opt.growth << "; about " << res.estimated_nodes << " nodes expected";
    log.note(os.str());
  }
  FrontOptions fo;
  fo.max_nodes = std::min<long>(2 * opt.max_nodes + 1000, (1L << 21) - 1);
  fo.debug_path = opt.debug_path;
  res.mesh = advance_front(s, size, fo, log, &res.front);
  res.seconds_front = res.front.seconds;
  {
    std::ostringstream os;
    os << "advancing front: " << res.mesh.nodes.size() << " nodes, " << res.mesh.tets.size() << " tets in "
       << res.front.seconds << " s (" << res.front.recoveries << " cavity recoveries removing " << res.front.tets_removed
       << " tets; " << res.front.pockets_filled << " pockets filled from a kernel point with "
       << res.front.pocket_tets << " tets; " << res.front.refronts << " pockets handed back to the front)";
    log.note(os.str());
  }
  Timer t_imp;
  improve(res.mesh, opt.improve_passes, &res.improve);
  res.seconds_improve = t_imp.seconds();
  {
    std::ostringstream os;
    os << "improvement: " << res.improve.edge_removals << " edge removals and " << res.improve.swaps23 << " 2-3 swaps, "
       << res.improve.moves << " node moves; worst mean ratio " << res.improve.worst_before << " -> "
       << res.improve.worst_after << " in " << res.seconds_improve << " s";
    log.note(os.str());
  }
  const std::vector<int> new_of = renumber(res.mesh, keep);
  std::vector<std::array<int, 3>> tris(s.tris.rows());
  for (Index t = 0; t < s.tris.rows(); ++t) tris[t] = {new_of[s.tris(t, 0)], new_of[s.tris(t, 1)], new_of[s.tris(t, 2)]};
  res.topology = build_topology(res.mesh, tris, s.tags);
  res.quality = quality_report(res.mesh.nodes, res.mesh.tets);
  res.seconds_total = total.seconds();
  return res;
}

}  // namespace del::advfront
