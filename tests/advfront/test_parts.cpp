// The parts of the mesher checked on their own against numbers worked out by hand or by brute
// force: the ball octree (with removals that merge thinned subtrees), the face key map against
// std::unordered_map, the node estimate's inside test and integral against exact volumes, edge
// removal on the ring of a bipyramid, and the smoothing of a node inside a symmetric star.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "libdel/mesh/advfront/cell_set.hpp"
#include "libdel/mesh/advfront/key_map.hpp"
#include "libdel/mesh/advfront/node_estimate.hpp"
#include "libdel/mesh/advfront/size_field.hpp"
#include "libdel/mesh/advfront/octree.hpp"
#include "libdel/mesh/advfront/smooth.hpp"
#include "libdel/mesh/advfront/swaps.hpp"
#include "fixtures.hpp"

namespace {

using namespace del::advfront;

// A bipyramid: apexes a = (0,0,-h) (node 0) and b = (0,0,h) (node 1), ring of n nodes on the
// unit circle; n cells (a, b, p_i, p_{i+1}) around the edge ab, all positive.
CellSet bipyramid(int n, double h) {
  std::vector<Vec3> x{Vec3(0, 0, -h), Vec3(0, 0, h)};
  for (int i = 0; i < n; ++i) x.emplace_back(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0.0);
  std::vector<Cell> cells;
  for (int i = 0; i < n; ++i) cells.push_back({0, 1, 2 + i, 2 + (i + 1) % n});
  return CellSet(x, cells, static_cast<int>(x.size()));
}

double volume(const CellSet& m) {
  double v = 0;
  for (const Cell& c : m.live_cells()) v += signed_tet_volume(m.x[c[0]], m.x[c[1]], m.x[c[2]], m.x[c[3]]);
  return v;
}

}  // namespace

namespace {

// Random balls in a unit box at `offset`, queried against brute force while they are removed
// and inserted again.
void check_octree_against_brute_force(double offset) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 o = Vec3::Constant(offset);
  BallOctree tree({o, o + Vec3::Ones()}, 4, 20);
  const int n = 3000;
  std::vector<Vec3> c(n);
  std::vector<double> r(n);
  std::vector<char> in(n, 0);
  for (int i = 0; i < n; ++i) {
    // Mostly small balls packed near a corner (deep subtrees) and a few large ones.
    const double s = i % 50 == 0 ? 1.0 : 0.05;
    c[i] = o + s * Vec3(u(rng), u(rng), u(rng));
    r[i] = i % 50 == 0 ? 0.2 * u(rng) : 0.01 * u(rng);
    tree.insert(i, c[i], r[i]);
    in[i] = 1;
  }
  auto check = [&](int queries) {
    for (int q = 0; q < queries; ++q) {
      const Vec3 lo = o + Vec3(u(rng) * 0.06, u(rng) * 0.06, u(rng) * 0.06);
      const Vec3 hi = lo + Vec3::Constant(0.02 * u(rng));
      std::vector<int> got;
      tree.query(lo, hi, got);
      std::sort(got.begin(), got.end());
      BOOST_REQUIRE(std::adjacent_find(got.begin(), got.end()) == got.end());  // each once
      // Every stored ball that meets the box is returned; others only when they miss it by
      // less than the float rounding of the stored centres and radii (2^-24 relative to the
      // coordinates, three times over: below 1e-6 (1 + offset)).
      std::size_t k = 0;
      for (int i = 0; i < n; ++i) {
        const double gap = (c[i] - c[i].cwiseMax(lo).cwiseMin(hi)).norm() - r[i];
        const bool returned = k < got.size() && got[k] == i;
        if (returned) ++k;
        if (in[i] && gap <= 0) BOOST_REQUIRE_MESSAGE(returned, "ball " << i << " meets the box but is not returned");
        if (returned)
          BOOST_REQUIRE_MESSAGE(in[i] && gap < 1e-6 * (1 + offset),
                                "ball " << i << " returned, stored " << int(in[i]) << ", gap " << gap);
      }
      BOOST_REQUIRE(k == got.size());
    }
  };
  check(200);
  // Empty the packed corner (its subtrees collapse) and fill part of it again.
  for (int i = 0; i < n; ++i)
    if (i % 50 != 0 && i % 3 != 0) {
      tree.remove(i);
      in[i] = 0;
    }
  BOOST_CHECK_EQUAL(tree.size(), static_cast<std::size_t>(std::count(in.begin(), in.end(), 1)));
  check(200);
  for (int i = 0; i < n; i += 2)
    if (!in[i]) {
      tree.insert(i, c[i], r[i]);
      in[i] = 1;
    }
  check(200);
}

}  // namespace

BOOST_AUTO_TEST_CASE(octree_queries_match_brute_force) {
  // On a unit box at the origin and far from it (where the float rounding of centres is 1e4
  // times coarser, and routes some centres across a split plane).
  for (const double offset : {0.0, 1e4}) {
    BOOST_TEST_CONTEXT("box offset " << offset) { check_octree_against_brute_force(offset); }
  }
}

BOOST_AUTO_TEST_CASE(octree_keeps_coincident_balls_past_its_depth_limit) {
  // 30 balls at one centre cannot be split apart: the deepest leaf holds them past its bucket.
  BallOctree tree({Vec3::Zero(), Vec3::Ones()}, 4, 6);
  const Vec3 p(0.3, 0.3, 0.3);
  for (int i = 0; i < 30; ++i) tree.insert(i, p, 0.001 * i);
  std::vector<int> got;
  tree.query(p, p, got);
  BOOST_CHECK_EQUAL(got.size(), 30u);
  for (int i = 0; i < 30; i += 2) tree.remove(i);
  got.clear();
  tree.query(p + Vec3::Constant(0.01), p + Vec3::Constant(0.02), got);  // gap 0.0173: balls r > 0.0173
  std::sort(got.begin(), got.end());
  const std::vector<int> want{19, 21, 23, 25, 27, 29};
  BOOST_CHECK_EQUAL_COLLECTIONS(got.begin(), got.end(), want.begin(), want.end());
  BOOST_CHECK_EQUAL(tree.size(), 15u);
}

BOOST_AUTO_TEST_CASE(octree_collapse_into_a_leaf_that_needs_a_new_slab) {
  // Bucket 4: three balls near the low corner and two near the high one split the root; three
  // removals leave two balls, and the children merge back into the root while no slab is free,
  // so the root's new slab grows the pool the merged balls are read from. The balls must come
  // through intact (positions and radii: each query below finds exactly its own ball).
  BallOctree tree({Vec3::Zero(), Vec3::Ones()}, 4, 10);
  const std::vector<Vec3> c{Vec3(0.1, 0.1, 0.1), Vec3(0.2, 0.1, 0.1), Vec3(0.1, 0.2, 0.1), Vec3(0.9, 0.9, 0.9),
                            Vec3(0.8, 0.9, 0.9)};
  for (int i = 0; i < 5; ++i) tree.insert(i, c[i], 0.01);
  for (int i : {0, 1, 3}) tree.remove(i);
  BOOST_CHECK_EQUAL(tree.size(), 2u);
  for (int i : {2, 4}) {
    std::vector<int> got;
    tree.query(c[i] - Vec3::Constant(0.005), c[i] + Vec3::Constant(0.005), got);
    BOOST_CHECK_EQUAL(got.size(), 1u);
    if (!got.empty()) BOOST_CHECK_EQUAL(got[0], i);
  }
  // Inserting again splits the root once more: the merged balls must be routed by their centres.
  for (int i = 5; i < 9; ++i) tree.insert(i, Vec3(0.6, 0.6, 0.1 * i), 0.0);
  std::vector<int> got;
  tree.query(Vec3::Zero(), Vec3::Constant(0.3), got);
  BOOST_CHECK_EQUAL(got.size(), 1u);
  if (!got.empty()) BOOST_CHECK_EQUAL(got[0], 2);
}

BOOST_AUTO_TEST_CASE(key_map_matches_unordered_map) {
  // Random emplace / erase / find on a small key range (many collisions, many erased slots,
  // several rehashes), every answer compared with std::unordered_map.
  std::mt19937_64 rng(11);
  KeyMap map;
  std::unordered_map<std::uint64_t, int> ref;
  for (int step = 0; step < 200000; ++step) {
    // Keys spread like face keys (three 21-bit fields), drawn from a pool of 5000.
    const std::uint64_t k = rng() % 5000;
    const std::uint64_t key = (k << 42) | ((k * 7) << 21) | (k * 13 % 2097152);
    switch (rng() % 3) {
      case 0: {
        const int v = static_cast<int>(rng() % 1000000);
        const auto [it, fresh] = ref.emplace(key, v);
        BOOST_REQUIRE_EQUAL(map.emplace(key, v), fresh ? -1 : it->second);
        break;
      }
      case 1:
        ref.erase(key);
        map.erase(key);
        break;
      default: {
        const auto it = ref.find(key);
        BOOST_REQUIRE_EQUAL(map.find(key), it == ref.end() ? -1 : it->second);
      }
    }
    BOOST_REQUIRE_EQUAL(map.size(), ref.size());
  }
}

BOOST_AUTO_TEST_CASE(ray_parity_and_size_integral_of_a_sphere_in_a_box) {
  // The closed surface of the box [-1, 1]^3 with a level-3 icosphere of radius 0.4 inside: the
  // domain is the space between them.
  const Surface s = fixtures::sphere_in_box(0.5, 3);
  std::vector<Vec3> x(s.nodes.rows());
  for (Eigen::Index i = 0; i < s.nodes.rows(); ++i) x[i] = s.nodes.row(i).transpose();
  std::vector<std::array<int, 3>> t(s.tris.rows());
  for (Eigen::Index i = 0; i < s.tris.rows(); ++i) t[i] = {s.tris(i, 0), s.tris(i, 1), s.tris(i, 2)};
  const RayParity domain(x, t);
  // Points clearly in the air, in the sphere (the icosphere's inradius is above 0.39), outside.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.99, 0.99);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const double r = p.norm();
    if (r > 0.38 && r < 0.41) continue;  // between the icosphere and its sphere
    BOOST_REQUIRE_MESSAGE(domain.inside(p) == (r >= 0.41), "point " << p.transpose() << " at r = " << r);
  }
  BOOST_CHECK(!domain.inside(Vec3(1.5, 0, 0)));
  BOOST_CHECK(!domain.inside(Vec3(0, -3, 0.2)));
  // A constant size h (growth 1e-12): the integral of 1/h^3 is the domain volume / h^3, the
  // cells at the sphere being counted by their centres (cells of side up to 2h: a shell of
  // about a cell's width, so a few per cent at h = 0.025 and r = 0.4).
  const double h = 0.025;
  const SizeField size(x, std::vector<double>(x.size(), h), 1e-12, 1.0);
  const Box3 box{Vec3::Constant(-1), Vec3::Constant(1)};
  const double vol = 8.0 - 4.0 / 3.0 * M_PI * 0.4 * 0.4 * 0.4;
  const double in = inverse_size_integral(size, box, -1, [&](const Vec3& p) { return domain.inside(p); });
  BOOST_CHECK_CLOSE(in * h * h * h, vol, 1.0);
  // All of the box, and a wall (flat along z): exactly volume / h^3 and area / h^2.
  const double all = inverse_size_integral(size, box, -1, [](const Vec3&) { return true; });
  BOOST_CHECK_CLOSE(all * h * h * h, 8.0, 1e-7);
  const Box3 wall{Vec3(-1, -1, 1), Vec3(1, 1, 1)};
  BOOST_CHECK_CLOSE(inverse_size_integral(size, wall, 2, [](const Vec3&) { return true; }) * h * h, 4.0, 1e-7);
  // A graded field: h = h0 + g r about a point source; the integral of 1/(h0 + g r)^3 over the
  // ball of radius R is 4 pi / g^3 (ln(1 + a) - a (3a + 2) / (2 (1 + a)^2)), a = gR/h0. At
  // g = 0.2 (the production range) the midpoint rule on cells of up to 2h is within 5 %; it
  // under-counts more as g grows (17 % at g = 0.5: 1/h^3 is convex), which the fit of
  // volume_per_node() absorbs.
  const double h0 = 0.01, g = 0.2;
  const SizeField graded({Vec3::Zero()}, {h0}, g, 10.0);
  const double ball = inverse_size_integral(graded, box, -1, [](const Vec3& p) { return p.norm() <= 1.0; });
  const double a = g * 1.0 / h0;
  const double exact = 4 * M_PI / (g * g * g) * (std::log(1 + a) - a * (3 * a + 2) / (2 * (1 + a) * (1 + a)));
  BOOST_CHECK_CLOSE(ball, exact, 5.0);
}

BOOST_AUTO_TEST_CASE(edge_removal_of_a_tall_triangular_bipyramid) {
  // Ring of 3 on the unit circle, apexes at +-1: the 3 cells around the axis have mean ratio
  // 12 (3V)^(2/3) / sum l^2 with V = (1/6) 2 sin(120 deg) and sum l^2 = 4 + 4 * 2 + 3, i.e.
  // 0.727; the 2 cells of the removal (the equilateral ring triangle, side sqrt 3, joined to
  // each apex) have V = (3 sqrt3 / 4) / 3 and sum l^2 = 3 * 3 + 3 * 2, i.e. 0.953.
  CellSet m = bipyramid(3, 1.0);
  const double q_ring = 12 * std::pow(3 * 2 * std::sin(2 * M_PI / 3) / 6, 2.0 / 3.0) / 15.0;
  const double q_pair = 12 * std::pow(3 * (3 * std::sqrt(3.0) / 4) / 3, 2.0 / 3.0) / 15.0;
  BOOST_CHECK_CLOSE_FRACTION(m.worst(), q_ring, 1e-12);
  const double v0 = volume(m);
  EdgeMemo memo;
  BOOST_REQUIRE(remove_an_edge(m, 0, memo));
  const auto cells = m.live_cells();
  BOOST_CHECK_EQUAL(cells.size(), 2u);
  for (const Cell& c : cells) {
    BOOST_CHECK(m.orientation(c) > 0);
    BOOST_CHECK_CLOSE_FRACTION(m.quality(c), q_pair, 1e-12);
  }
  // Same polyhedron: the volume (two pyramids over the ring triangle) is kept to rounding.
  BOOST_CHECK_CLOSE_FRACTION(volume(m), v0, 1e-12);
  BOOST_CHECK_CLOSE_FRACTION(v0, 2.0 * (3 * std::sqrt(3.0) / 4) / 3, 1e-12);
}

BOOST_AUTO_TEST_CASE(edge_removal_of_rings_of_four_to_seven) {
  for (int n = 4; n <= kMaxEdgeRing; ++n) {
    // Apexes far apart (h = 4): the cells around the axis are needles. For large h the mean
    // ratio of a cell of the ring goes like 12 (2 h sin(2 pi/n) / 2)^(2/3) / (8 h^2) and that of
    // a ring triangle of area A joined to an apex like 12 (h A)^(2/3) / (3 h^2); even the
    // thinnest ring triangle (A = sin(2 pi/n)(1 - cos(2 pi/n)), two neighbouring ring edges)
    // wins for n <= 7, so the removal must happen.
    CellSet m = bipyramid(n, 4.0);
    const double before = m.worst(), v0 = volume(m);
    EdgeMemo memo;
    BOOST_REQUIRE_MESSAGE(remove_an_edge(m, 0, memo), "ring of " << n);
    const auto cells = m.live_cells();
    BOOST_CHECK_EQUAL(cells.size(), static_cast<std::size_t>(2 * (n - 2)));
    for (const Cell& c : cells) BOOST_CHECK(m.orientation(c) > 0);
    BOOST_CHECK_GT(m.worst(), before);
    // Volume of the bipyramid: 2 (1/3) h area(regular n-gon of circumradius 1).
    BOOST_CHECK_CLOSE_FRACTION(volume(m), v0, 1e-12);
    BOOST_CHECK_CLOSE_FRACTION(v0, 2.0 / 3.0 * 4.0 * 0.5 * n * std::sin(2 * M_PI / n), 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(edge_on_the_boundary_is_kept) {
  // Drop one cell of the ring: the edge ab now lies on the boundary (open ring).
  CellSet m = bipyramid(5, 1.5);
  m.replace({4}, {});
  EdgeMemo memo;
  BOOST_CHECK(!remove_an_edge(m, 0, memo));
  // Its edges are remembered as tried: a second call in the same round does not look again.
  BOOST_CHECK_EQUAL(memo.tried.size(), 6u);
  BOOST_CHECK_EQUAL(m.live_cells().size(), 4u);
}

BOOST_AUTO_TEST_CASE(smoothing_centres_the_node_of_an_octahedron) {
  // The 8 cells joining the faces of the octahedron +-e_i to a free node: by symmetry the sum
  // of inverse mean ratios is smallest with the node at the centre (all 8 cells then have
  // mean ratio 12 (3 * 1/6)^(2/3) / (3 + 3 * 2) = 0.840).
  std::vector<Vec3> x{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0),       Vec3(0, -1, 0),
                      Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(0.3, -0.2, 0.1)};
  std::vector<Cell> cells;
  for (int sx : {0, 1})
    for (int sy : {2, 3})
      for (int sz : {4, 5}) {
        Cell c{sx, sy, sz, 6};
        if (signed_tet_volume(x[c[0]], x[c[1]], x[c[2]], x[c[3]]) < 0) std::swap(c[0], c[1]);
        cells.push_back(c);
      }
  CellSet m(x, cells, 6);
  const double before = m.worst();
  for (int round = 0; round < 20; ++round) smooth_node(m, 6, 5);
  BOOST_CHECK_SMALL(m.x[6].norm(), 1e-3);
  BOOST_CHECK_GT(m.worst(), before);
  // The smallest mean ratio of the 8 changes linearly with the offset (each cell's gradient
  // there is below 1 in size), so within 1e-3 of the centre it is within 1e-3 of 0.840.
  BOOST_CHECK_CLOSE_FRACTION(m.worst(), 12 * std::pow(0.5, 2.0 / 3.0) / 9.0, 1e-3);
  // Fixed nodes never move.
  BOOST_CHECK(!smooth_node(m, 0, 5));
}
