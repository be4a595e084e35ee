#include "libdel/mesh/import/import_mesh.hpp"

#include <algorithm>
#include <ctime>
#include <map>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/predicates.hpp"

namespace del::meshimport {
namespace {

constexpr int kWingTag = 1;  // docs/wings.md

std::array<int, 3> sorted3(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

/// Rows of the file's nodes in their output order: the matched wing nodes first, in wing.h5
/// order, then every other node in file order. Returns new index of each file row.
std::vector<int> wing_first(std::size_t n, const WingMatch* wm) {
  std::vector<int> new_of(n, -1);
  int next = 0;
  if (wm)
    for (int q : wm->mesh_node) new_of[q] = next++;
  for (auto& k : new_of)
    if (k < 0) k = next++;
  return new_of;
}

}  // namespace

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

WingSurfaceRef read_wing_surface(const io::InputFile& wing) {
  WingSurfaceRef w;
  w.source = wing.path();
  const auto x = wing.root().read<double>("surface/nodes", {0, 3});
  const auto t = wing.root().read<std::int32_t>("surface/tris", {0, 3});
  w.nodes.resize(x.size() / 3);
  for (std::size_t i = 0; i < w.nodes.size(); ++i) w.nodes[i] = Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  w.tris.resize(t.size() / 3);
  for (std::size_t i = 0; i < w.tris.size(); ++i) w.tris[i] = {t[3 * i], t[3 * i + 1], t[3 * i + 2]};
  return w;
}

ImportResult import_mesh(const std::string& path, const ImportOptions& opt, const WingSurfaceRef* wing,
                         const Log& log) {
  ImportResult r;
  double t0 = cpu_seconds();
  VolumeMesh m = read_volume_mesh(path);
  r.cpu.read = cpu_seconds() - t0;
  r.source = m.source;
  r.format = m.format;
  r.sha256 = m.sha256;
  {
    std::ostringstream os;
    os << path << " (" << m.format << "): " << m.nodes.size() << " nodes, " << m.tets.size() << " tetrahedra, "
       << m.tris.size() << " boundary triangles in " << m.group_names.size() << " groups";
    log.note(os.str());
  }
  t0 = cpu_seconds();
  r.tags = map_tags(m, opt.tag_rules);
  for (const auto& l : r.tags.lines) log.note("  " + l);
  r.cpu.tags = cpu_seconds() - t0;

  t0 = cpu_seconds();
  r.checks = check_and_orient(m, r.tags.tri_tags, opt.checks);
  r.cpu.checks = cpu_seconds() - t0;
  {
    std::ostringstream os;
    os << "checks passed: " << r.checks.reoriented_cells << " cells re-oriented (negative in the file), "
       << r.checks.flipped_triangles << " boundary triangles turned outward; volume " << r.checks.volume
       << " m^3 (boundary encloses " << r.checks.enclosed_volume << "); edges " << r.checks.min_edge << " .. "
       << r.checks.max_edge << " m";
    log.note(os.str());
  }

  t0 = cpu_seconds();
  if (wing) {
    const double tol = opt.match_tolerance > 0 ? opt.match_tolerance : default_match_tolerance(*wing);
    r.wing = match_wing(m, r.tags.tri_tags, *wing, tol);
    // Take wing.h5's coordinates exactly; moving a node by <= tol must leave every cell positive.
    for (std::size_t i = 0; i < wing->nodes.size(); ++i) m.nodes[r.wing->mesh_node[i]] = wing->nodes[i];
    for (std::size_t c = 0; c < m.tets.size(); ++c) {
      const auto& t = m.tets[c];
      DEL_REQUIRE(advfront::orient3d(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]) > 0,
                  path << ": tetrahedron " << c + 1 << " becomes flat or inverted when its wing nodes take the "
                       << wing->source << " positions (lower --match-tol?)");
    }
    std::ostringstream os;
    os << "wing: " << wing->nodes.size() << " wing-tagged nodes match " << wing->source << " within "
       << r.wing->worst_distance << " m (tolerance " << tol << " m); triangles "
       << (r.wing->same_triangles ? "identical" : "differ (only the nodes are required to match)");
    log.note(os.str());
  }
  r.cpu.wing = cpu_seconds() - t0;

  t0 = cpu_seconds();
  const int keep = r.wing ? static_cast<int>(wing->nodes.size()) : 0;
  const std::vector<int> first = wing_first(m.nodes.size(), r.wing ? &*r.wing : nullptr);
  r.mesh.nodes.resize(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) r.mesh.nodes[first[i]] = m.nodes[i];
  r.mesh.tets.resize(m.tets.size());
  for (std::size_t c = 0; c < m.tets.size(); ++c)
    for (int k = 0; k < 4; ++k) r.mesh.tets[c][k] = first[m.tets[c][k]];
  r.mesh.n_boundary_nodes = keep;
  // Boundary triangles: file order, except that the wing comes first in wing.h5 order when its
  // triangles are wing.h5's (as a generated mesh has them).
  std::vector<int> tri_order;
  if (r.wing && r.wing->same_triangles) {
    std::map<std::array<int, 3>, int> row_of;
    for (std::size_t t = 0; t < m.tris.size(); ++t)
      if (r.tags.tri_tags[t] == kWingTag)
        row_of[sorted3({first[m.tris[t][0]], first[m.tris[t][1]], first[m.tris[t][2]]})] = static_cast<int>(t);
    for (const auto& f : wing->tris) tri_order.push_back(row_of.at(sorted3(f)));
    for (std::size_t t = 0; t < m.tris.size(); ++t)
      if (r.tags.tri_tags[t] != kWingTag) tri_order.push_back(static_cast<int>(t));
  } else {
    for (std::size_t t = 0; t < m.tris.size(); ++t) tri_order.push_back(static_cast<int>(t));
  }
  std::vector<int> new_of(m.nodes.size());
  for (std::size_t i = 0; i < new_of.size(); ++i) new_of[i] = static_cast<int>(i);
  if (!opt.keep_order) new_of = advfront::renumber(r.mesh, keep);
  std::vector<std::array<int, 3>> tris;
  std::vector<int> tags;
  tris.reserve(tri_order.size());
  for (int t : tri_order) {
    tris.push_back({new_of[first[m.tris[t][0]]], new_of[first[m.tris[t][1]]], new_of[first[m.tris[t][2]]]});
    tags.push_back(r.tags.tri_tags[t]);
  }
  r.cpu.renumber = cpu_seconds() - t0;

  t0 = cpu_seconds();
  r.topology = advfront::build_topology(r.mesh, tris, tags);
  r.cpu.topology = cpu_seconds() - t0;
  t0 = cpu_seconds();
  r.quality = advfront::quality_report(r.mesh.nodes, r.mesh.tets);
  r.cpu.quality = cpu_seconds() - t0;

  r.info.n_fixed_nodes = keep;
  r.info.fixed_block = r.wing ? "wing" : "none";
  r.info.growth = 0;
  r.info.h_max = r.checks.max_edge;
  r.info.resolution = "imported";
  return r;
}

void write_import_attributes(const io::OutputFile& out, const ImportResult& r) {
  const auto& root = out.root();
  root.set_attr("input.mesh.path", r.source);
  root.set_attr("input.mesh.sha256", r.sha256);
  root.set_attr("input.mesh.format", r.format);
  root.set_attr("import.reoriented_cells", static_cast<std::int64_t>(r.checks.reoriented_cells));
  root.set_attr("import.flipped_triangles", static_cast<std::int64_t>(r.checks.flipped_triangles));
  if (r.wing) {
    root.set_attr("import.wing_match_distance", r.wing->worst_distance);
    root.set_attr("import.wing_match_tolerance", r.wing->tolerance);
  }
}

}  // namespace del::meshimport
