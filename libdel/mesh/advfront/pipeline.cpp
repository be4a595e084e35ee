#include "libdel/mesh/advfront/pipeline.hpp"

#include <cmath>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/node_estimate.hpp"
#include "libdel/mesh/advfront/size_field.hpp"

namespace del::advfront {

long estimate_nodes(const Surface& s, const SizeField& size) {
  std::vector<Vec3> x(s.nodes.rows());
  for (Index i = 0; i < s.nodes.rows(); ++i) x[i] = s.nodes.row(i).transpose();
  std::vector<std::array<int, 3>> t(s.tris.rows());
  for (Index i = 0; i < s.tris.rows(); ++i) t[i] = {s.tris(i, 0), s.tris(i, 1), s.tris(i, 2)};
  const RayParity domain(std::move(x), std::move(t));
  return estimate_nodes(size, domain.box(), s.nodes.rows(), [&](const Vec3& p) { return domain.inside(p); });
}

MeshResult mesh_domain(Surface& s, int keep, const MesherOptions& opt, const Log& log) {
  Timer total;
  MeshResult res;
  res.surface = check_and_orient(s, {opt.min_feature_ratio}, log);
  const int nb = static_cast<int>(s.nodes.rows());
  std::vector<Vec3> pts(nb);
  for (int i = 0; i < nb; ++i) pts[i] = s.nodes.row(i).transpose();
  const SizeField size(pts, res.surface.node_size, opt.growth, opt.h_max);
  res.estimated_nodes = estimate_nodes(s, size);
  DEL_REQUIRE(res.estimated_nodes <= opt.max_nodes,
              s.source << ": these sizes need about " << res.estimated_nodes << " nodes, more than the limit of "
                       << opt.max_nodes << " (--max-nodes); coarsen the surface, raise --growth or lower --h-max");
  {
    std::ostringstream os;
    os << "surface: " << nb << " nodes, " << s.tris.rows() << " triangles, " << res.surface.components
       << " closed pieces, domain volume " << res.surface.domain_volume << " m^3, sizes " << size.h_min() << " .. "
       << opt.h_max << " m, growth " << opt.growth << "; about " << res.estimated_nodes << " nodes expected";
    log.note(os.str());
  }
  FrontOptions fo;
  fo.max_nodes = std::min<long>(2 * opt.max_nodes + 1000, (1L << 21) - 1);
  fo.debug_path = opt.debug_path;
  fo.paranoid = opt.paranoid;
  res.mesh = advance_front(s, size, fo, log, &res.front);
  res.seconds_front = res.front.seconds;
  {
    std::ostringstream os;
    os << "advancing front: " << res.mesh.nodes.size() << " nodes, " << res.mesh.tets.size() << " tets in "
       << res.front.seconds << " s (" << res.front.recoveries << " cavity recoveries removing "
       << res.front.tets_removed << " tets; " << res.front.pockets_filled << " pockets filled from a kernel point with "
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
  for (Index t = 0; t < s.tris.rows(); ++t)
    tris[t] = {new_of[s.tris(t, 0)], new_of[s.tris(t, 1)], new_of[s.tris(t, 2)]};
  res.topology = build_topology(res.mesh, tris, s.tags);
  res.quality = quality_report(res.mesh.nodes, res.mesh.tets);
  res.seconds_total = total.seconds();
  return res;
}

}  // namespace del::advfront
