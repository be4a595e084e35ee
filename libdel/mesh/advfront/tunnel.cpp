#include "libdel/mesh/advfront/tunnel.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/geometry.hpp"
#include "libdel/mesh/advfront/node_estimate.hpp"
#include "libdel/mesh/advfront/size_field.hpp"

namespace del::advfront {

Resolution resolution_named(const std::string& name) {
  // Node counts of the issue (the published production mesh had about 62 k nodes); largest
  // edges and nominal growths as tuned before the counts were targeted (README.md).
  if (name == "tiny") return {name, 0.6, 1.2, 1300};
  if (name == "coarse") return {name, 0.55, 0.6, 8000};
  if (name == "production") return {name, 0.18, 0.3, 60000};
  DEL_FAIL(bad_input, "unknown resolution '" << name << "' (tiny, coarse, production)");
}

namespace {

// The growth rate whose mesh of the tunnel box around this wing has about `target` nodes: the
// estimate (node_estimate.hpp) of the volume, the six walls and the wing's own nodes, from the
// size field of the wing alone (the walls are sized by it). The nodes beyond the wing's fall
// with the growth about as a power of it, so the secant method on their logarithm against
// log g finds it in three or four estimates (a bisection took twelve, half a second on the
// production wing). Growth kept in [0.05, 1] (the range the estimate was fitted on; past 1
// the cells of the sheath grow by more than the front can follow): a target beyond it gets
// the nearest end, with a note.
double growth_for_target(const std::vector<Vec3>& x, const std::vector<double>& hw,
                         const std::vector<std::array<int, 3>>& wing_tris, const double lo[3], const double hi[3],
                         double h_max, double g0, long target, const Log& log) {
  const RayParity wing(x, wing_tris);
  const Box3 box{Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])};
  const double fixed = static_cast<double>(x.size());
  auto grown = [&](double g) {  // estimated nodes beyond the wing's
    const SizeField size(x, hw, g, h_max);
    double n =
        inverse_size_integral(size, box, -1, [&](const Vec3& p) { return !wing.inside(p); }) / volume_per_node(g);
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        Box3 wall = box;
        wall.lo[axis] = wall.hi[axis] = side ? hi[axis] : lo[axis];
        n += inverse_size_integral(size, wall, axis, [](const Vec3&) { return true; }) / kAreaPerNode;
      }
    return n;
  };
  const double g_lo = 0.05, g_hi = 1.0;
  const double want = std::log(std::max(1.0, static_cast<double>(target) - fixed));
  double a = std::log(std::clamp(g0, g_lo, g_hi)), fa = std::log(grown(std::exp(a))) - want;
  double b = std::clamp(a - fa / 2.5, std::log(g_lo), std::log(g_hi));  // a power 2.5 to start
  double fb = std::log(grown(std::exp(b))) - want;
  for (int it = 0; it < 12 && std::abs(fb) > 0.005 && b != a && fb != fa; ++it) {
    const double c = std::clamp(b - fb * (b - a) / (fb - fa), std::log(g_lo), std::log(g_hi));
    a = b;
    fa = fb;
    b = c;
    fb = std::log(grown(std::exp(b))) - want;
  }
  if (std::abs(fb) > 0.02) {
    std::ostringstream os;
    os << "resolution: " << target << " nodes cannot be had with growth in [" << g_lo << ", " << g_hi
       << "] at this largest edge (" << h_max << " m) and wing surface; growth " << std::exp(b) << " gives about "
       << static_cast<long>(fixed + std::exp(fb + want));
    log.note(os.str());
  }
  return std::exp(b);
}

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
struct FaceInfo {
  int nesting = -1;
  [[nodiscard]] bool in_domain() const { return nesting % 2 == 1; }
};
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using P2 = K::Point_2;

/// Nesting levels by flood fill across constrained edges (faces inside the wall: odd level).
void mark_domains(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::deque<CDT::Face_handle> border{cdt.infinite_face()};
  int level = 0;
  std::deque<CDT::Face_handle> next;
  while (!border.empty()) {
    std::deque<CDT::Face_handle> queue;
    for (auto f : border)
      if (f->info().nesting == -1) {
        f->info().nesting = level;
        queue.push_back(f);
      }
    border.clear();
    while (!queue.empty()) {
      auto f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        auto n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(CDT::Edge(f, i))) {
          border.push_back(n);
        } else {
          n->info().nesting = level;
          queue.push_back(n);
        }
      }
    }
    ++level;
  }
}

struct Wall {
  int axis;  // normal axis
  int side;  // 0 min, 1 max
  int tag;
};

}  // namespace

TunnelSurface tunnel_surface(const io::InputFile& wing, const TunnelOptions& opt, const Resolution& res,
                             std::optional<double> h_max, const Log& log) {
  const auto& root = wing.root();
  const auto planform = root.open_group("planform");
  const double cr = planform.attr_double("root_chord");
  const double semispan = planform.attr_double("semispan");
  DEL_REQUIRE(cr > 0 && semispan > 0, wing.path() << ": root_chord and semispan must be positive");
  const auto surf = root.open_group("surface");
  h5::Dims nd;
  const auto xyz = surf.read<double>("nodes", {0, 3}, &nd);
  const auto tri = surf.read<std::int32_t>("tris", {0, 3});
  const auto loop = surf.read<std::int32_t>("root_loop");
  const int nw = static_cast<int>(nd[0]);
  const int ntw = static_cast<int>(tri.size() / 3);
  DEL_REQUIRE(loop.size() >= 3, wing.path() << ": /surface/root_loop has " << loop.size() << " nodes");

  TunnelSurface out;
  out.root_chord = cr;
  out.n_wing_nodes = nw;
  out.h_max = h_max.value_or(res.h_max_chords * cr);
  const double lo[3] = {opt.box_x[0] * cr, 0.0, opt.box_z[0] * cr};
  const double hi[3] = {opt.box_x[1] * cr, std::ceil(opt.y_factor * semispan / cr - 1e-9) * cr, opt.box_z[1] * cr};
  DEL_REQUIRE(lo[0] < hi[0] && lo[2] < hi[2] && hi[1] > semispan,
              "tunnel box x " << lo[0] << ".." << hi[0] << ", y 0.." << hi[1] << ", z " << lo[2] << ".." << hi[2]
                              << " m does not hold the wing (semispan " << semispan << " m)");
  std::vector<Vec3> x;
  x.reserve(nw * 2);
  for (int i = 0; i < nw; ++i) {
    x.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    for (int k = 0; k < 3; ++k)
      DEL_REQUIRE((k == 1 ? x[i][k] >= -1e-9 * cr : x[i][k] > lo[k]) && x[i][k] < hi[k],
                  wing.path() << ": wing node " << i << " lies outside the tunnel box");
  }
  for (int k : loop) {
    DEL_REQUIRE(k >= 0 && k < nw, wing.path() << ": root loop names node " << k);
    DEL_REQUIRE(std::abs(x[k].y()) <= 1e-9 * cr,
                wing.path() << ": root-loop node " << k << " is at y = " << x[k].y() << ", not on the root wall y = 0");
  }

  // Surface sizes of the wing (mean incident edge length) seed the size field of the walls.
  std::vector<double> hsum(nw, 0.0);
  std::vector<int> hcnt(nw, 0);
  for (int t = 0; t < ntw; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = tri[3 * t + k], b = tri[3 * t + (k + 1) % 3];
      DEL_REQUIRE(a >= 0 && a < nw && b >= 0 && b < nw, wing.path()
                                                            << ": surface triangle " << t << " names a missing node");
      const double l = (x[a] - x[b]).norm();
      hsum[a] += l;
      hsum[b] += l;
      ++hcnt[a];
      ++hcnt[b];
    }
  std::vector<double> hw(nw);
  for (int i = 0; i < nw; ++i) {
    DEL_REQUIRE(hcnt[i] > 0, wing.path() << ": wing node " << i << " is used by no triangle");
    hw[i] = hsum[i] / hcnt[i];
  }
  out.growth = res.growth;
  if (res.target_nodes) {
    std::vector<std::array<int, 3>> wt(ntw);
    for (int t = 0; t < ntw; ++t) wt[t] = {tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]};
    out.growth = growth_for_target(x, hw, wt, lo, hi, out.h_max, res.growth, *res.target_nodes, log);
    std::ostringstream os;
    os << "resolution " << res.name << ": growth " << out.growth << " (chosen for about " << *res.target_nodes
       << " nodes)";
    log.note(os.str());
  }
  const SizeField size(std::vector<Vec3>(x.begin(), x.end()), hw, out.growth, out.h_max);

  // Corners and the 12 box edges, discretised with equal steps of the integral of 1/h.
  auto corner_point = [&](int c) {
    return Vec3((c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]);
  };
  std::map<int, int> corner_id;
  for (int c = 0; c < 8; ++c) {
    corner_id[c] = static_cast<int>(x.size());
    x.push_back(corner_point(c));
  }
  std::map<std::pair<int, int>, std::vector<int>> edge_nodes;  // (c0 < c1) -> node ids from c0 to c1
  for (int c0 = 0; c0 < 8; ++c0)
    for (int bit = 0; bit < 3; ++bit) {
      if (c0 & (1 << bit)) continue;
      const int c1 = c0 | (1 << bit);
      const Vec3 p = corner_point(c0), q = corner_point(c1);
      const int samples = 400;
      std::vector<double> cum(samples + 1, 0.0);
      for (int s = 0; s < samples; ++s) {
        const Vec3 m = p + (q - p) * ((s + 0.5) / samples);
        cum[s + 1] = cum[s] + (q - p).norm() / samples / size(m);
      }
      const int n = std::max(1, static_cast<int>(std::lround(cum[samples])));
      std::vector<int> ids{corner_id[c0]};
      for (int k = 1; k < n; ++k) {
        const double target = cum[samples] * k / n;
        const int s = static_cast<int>(std::lower_bound(cum.begin(), cum.end(), target) - cum.begin());
        const double f = (s - 1 + (target - cum[s - 1]) / (cum[s] - cum[s - 1])) / samples;
        ids.push_back(static_cast<int>(x.size()));
        x.push_back(p + (q - p) * f);
      }
      ids.push_back(corner_id[c1]);
      edge_nodes[{c0, c1}] = ids;
    }

  std::vector<std::array<int, 3>> tris;
  std::vector<int> tags;
  // Wing triangles first, in wing.h5 order, reversed: wing.h5 points them into the air, the
  // mesher's boundary points out of the domain.
  for (int t = 0; t < ntw; ++t) {
    tris.push_back({tri[3 * t], tri[3 * t + 2], tri[3 * t + 1]});
    tags.push_back(1);
  }

  const Wall walls[6] = {{0, 0, 2}, {0, 1, 3}, {1, 0, 4}, {1, 1, 5}, {2, 0, 6}, {2, 1, 7}};
  long wall_tris = 0;
  for (const Wall& w : walls) {
    const int u = (w.axis + 1) % 3, v = (w.axis + 2) % 3;  // (u, v, axis) right-handed
    const double plane = w.side ? hi[w.axis] : lo[w.axis];
    CDT cdt;
    std::vector<CDT::Vertex_handle> handles;
    auto add = [&](int id) {
      auto vh = cdt.insert(P2(x[id][u], x[id][v]));
      vh->info() = id;
      return vh;
    };
    // The wall's four box edges, as constraints between consecutive nodes.
    const int fixed_bit = 1 << w.axis;
    for (const auto& [key, ids] : edge_nodes) {
      const int c0 = key.first, c1 = key.second;
      if (((c0 & fixed_bit) != 0) != (w.side == 1) || ((c1 & fixed_bit) != 0) != (w.side == 1)) continue;
      for (std::size_t k = 0; k + 1 < ids.size(); ++k) cdt.insert_constraint(add(ids[k]), add(ids[k + 1]));
    }
    if (w.axis == 1 && w.side == 0) {
      // The root wall: the wing's root loop is a hole, constrained edge for edge.
      for (std::size_t k = 0; k < loop.size(); ++k)
        cdt.insert_constraint(add(loop[k]), add(loop[(k + 1) % loop.size()]));
    }
    mark_domains(cdt);
    // Refinement: insert interior points only (constraints are never split, so the box edges
    // stay shared with the neighbouring walls and the root loop stays the wing's).
    auto h_at = [&](const P2& p) {
      Vec3 q;
      q[w.axis] = plane;
      q[u] = p.x();
      q[v] = p.y();
      return size(q);
    };
    for (int round = 0; round < 200; ++round) {
      std::vector<P2> fresh;
      for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->info().in_domain()) continue;
        const P2 &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
        const double l = std::sqrt(
            std::max({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c), CGAL::squared_distance(c, a)}));
        const P2 g = CGAL::centroid(a, b, c);
        const double h = h_at(g);
        // Bad: too long for the local size, or a poor shape (smallest angle under ~25 deg via
        // circumradius / shortest edge > 1.2) that is not forced by the boundary.
        const double R = std::sqrt(CGAL::squared_radius(a, b, c));
        const double smin = std::sqrt(
            std::min({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c), CGAL::squared_distance(c, a)}));
        if (l < 1.3 * h && !(R / smin > 1.2 && smin > 0.5 * h)) continue;
        P2 p = CGAL::circumcenter(a, b, c);
        auto lf = cdt.locate(p);
        if (cdt.is_infinite(lf) || !lf->info().in_domain()) p = g;
        fresh.push_back(p);
      }
      if (fresh.empty()) break;
      std::size_t added = 0;
      for (const P2& p : fresh) {
        auto lf = cdt.locate(p);
        if (cdt.is_infinite(lf) || !lf->info().in_domain()) continue;
        const double h = h_at(p);
        bool near = false;
        for (int k = 0; k < 3; ++k) near |= CGAL::squared_distance(lf->vertex(k)->point(), p) < 0.25 * h * h;
        // Points close to a constrained edge would make slivers against it: keep off.
        for (int k = 0; k < 3 && !near; ++k)
          if (cdt.is_constrained(CDT::Edge(lf, k))) {
            const K::Segment_2 s(lf->vertex((k + 1) % 3)->point(), lf->vertex((k + 2) % 3)->point());
            near = CGAL::squared_distance(s, p) < 0.09 * h * h;
          }
        if (near) continue;
        auto vh = cdt.insert(p, lf);
        vh->info() = -1;
        ++added;
        mark_domains(cdt);
      }
      if (added == 0) break;
    }
    // Number the new interior vertices and collect the wall triangles.
    for (auto vh = cdt.finite_vertices_begin(); vh != cdt.finite_vertices_end(); ++vh) {
      if (vh->info() < 0) {
        Vec3 q;
        q[w.axis] = plane;
        q[u] = vh->point().x();
        q[v] = vh->point().y();
        vh->info() = static_cast<int>(x.size());
        x.push_back(q);
      }
    }
    // (u, v) counter-clockwise has normal +axis; the outward normal is +axis on the max side.
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (!f->info().in_domain()) continue;
      const int a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
      tris.push_back(w.side ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b});
      tags.push_back(w.tag);
      ++wall_tris;
    }
  }
  Surface& s = out.surface;
  s.source = wing.path() + " (tunnel surface)";
  s.nodes.resize(static_cast<Eigen::Index>(x.size()), 3);
  for (std::size_t i = 0; i < x.size(); ++i) s.nodes.row(static_cast<Eigen::Index>(i)) = x[i].transpose();
  s.tris.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) s.tris(static_cast<Eigen::Index>(t), k) = tris[t][k];
  s.tags = tags;
  std::ostringstream os;
  os << "tunnel: box x " << lo[0] << ".." << hi[0] << " y 0.." << hi[1] << " z " << lo[2] << ".." << hi[2]
     << " m; wing " << nw << " nodes, " << ntw << " triangles; walls " << x.size() - nw << " nodes, " << wall_tris
     << " triangles";
  log.note(os.str());
  return out;
}

}  // namespace del::advfront
