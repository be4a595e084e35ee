#pragma once
// Independent checks of a finished tetrahedral mesh against its input surface (written for the
// tests; they share nothing with the mesher but the data types).
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "libdel/mesh/advfront/pipeline.hpp"
#include "fixtures.hpp"

namespace checks {

using del::advfront::MeshResult;
using del::advfront::Surface;

struct Summary {
  double volume = 0;
  long interior_faces = 0, boundary_faces = 0;
};

/// Every tet positive (volume > 0 in double: a negative or zero one fails), face sharing,
/// boundary = input triangulation, no duplicate or unused node, Euler characteristic.
inline Summary check_valid(const MeshResult& r, const Surface& input_outward, int inner_bodies) {
  Summary s;
  const auto& x = r.mesh.nodes;
  const auto& tets = r.mesh.tets;
  std::vector<int> used(x.size(), 0);
  for (const auto& t : tets) {
    const Eigen::Vector3d a = x[t[0]], b = x[t[1]], c = x[t[2]], d = x[t[3]];
    const double v = (b - a).cross(c - a).dot(d - a) / 6.0;
    BOOST_REQUIRE_GT(v, 0.0);
    s.volume += v;
    for (int k : t) used[k] = 1;
  }
  BOOST_CHECK(std::all_of(used.begin(), used.end(), [](int u) { return u == 1; }));
  // No duplicate nodes: sort coordinates.
  std::vector<std::array<double, 3>> sorted;
  for (const auto& p : x) sorted.push_back({p.x(), p.y(), p.z()});
  std::sort(sorted.begin(), sorted.end());
  BOOST_CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
  // Faces: count the cells on each (sorted triple), remember the oriented boundary ones.
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;
  static const int out[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::set<std::array<int, 2>> edges;
  for (const auto& t : tets) {
    for (const auto& f : out) {
      std::array<int, 3> o{t[f[0]], t[f[1]], t[f[2]]}, k = o;
      std::sort(k.begin(), k.end());
      auto& e = faces[k];
      ++e.first;
      e.second = o;
    }
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.insert({std::min(t[i], t[j]), std::max(t[i], t[j])});
  }
  std::map<std::array<int, 3>, std::array<int, 3>> boundary;
  for (const auto& [k, e] : faces) {
    BOOST_REQUIRE(e.first == 1 || e.first == 2);
    if (e.first == 2)
      ++s.interior_faces;
    else {
      ++s.boundary_faces;
      boundary[k] = e.second;
    }
  }
  // Boundary faces equal the input triangles, same nodes (input nodes keep their numbers and
  // coordinates in surface mode) and outward orientation (a rotation of the input triangle).
  BOOST_REQUIRE_EQUAL(static_cast<long>(boundary.size()), static_cast<long>(input_outward.tris.rows()));
  for (Eigen::Index t = 0; t < input_outward.tris.rows(); ++t) {
    std::array<int, 3> o{input_outward.tris(t, 0), input_outward.tris(t, 1), input_outward.tris(t, 2)}, k = o;
    std::sort(k.begin(), k.end());
    auto it = boundary.find(k);
    BOOST_REQUIRE(it != boundary.end());
    const auto& f = it->second;
    const bool rot = (f[0] == o[0] && f[1] == o[1]) || (f[0] == o[1] && f[1] == o[2]) || (f[0] == o[2] && f[1] == o[0]);
    BOOST_CHECK(rot);
  }
  for (Eigen::Index i = 0; i < input_outward.nodes.rows(); ++i)
    BOOST_REQUIRE(x[i] == Eigen::Vector3d(input_outward.nodes.row(i).transpose()));
  // Euler characteristic of the domain: a ball with `inner_bodies` cavities has chi = 1 + bodies.
  const long chi = static_cast<long>(x.size()) - static_cast<long>(edges.size()) + static_cast<long>(faces.size()) -
                   static_cast<long>(tets.size());
  BOOST_CHECK_EQUAL(chi, 1 + inner_bodies);
  // The mesher's own edge and face lists agree with these counts.
  BOOST_CHECK_EQUAL(r.topology.edges.size(), edges.size());
  BOOST_CHECK_EQUAL(r.topology.faces.size(), faces.size());
  return s;
}

}  // namespace checks
