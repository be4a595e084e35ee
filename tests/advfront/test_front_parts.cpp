// The three parts of the advancing front checked on their own, on the unit cube of 12 triangles
// (8 corner nodes), where every answer can be worked out by hand: the containers (the front
// as the reversed surface, a tetrahedron added and removed, pockets, the --paranoid crossing
// test), the candidate check's refusals by reason, and the pocket fill of the whole cube.
#include <boost/test/unit_test.hpp>

#include <set>

#include "fixtures.hpp"
#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/candidate_check.hpp"
#include "libdel/mesh/advfront/front_state.hpp"
#include "libdel/mesh/advfront/pocket_fill.hpp"
#include "libdel/mesh/advfront/predicates.hpp"

namespace {

using namespace del::advfront;

const Surface& unit_cube() {
  static const Surface s = fixtures::cube(1.0);  // 2 triangles per side, outward
  return s;
}

std::vector<int> live_faces(const FrontState& f) {
  std::vector<int> out;
  for (int g = 0; g < f.n_face_ids(); ++g)
    if (f.face(g).alive) out.push_back(g);
  return out;
}

/// The first front face made from an input triangle of this tag (the front's face t is the
/// input triangle t reversed).
int face_of_tag(int tag) {
  const Surface& s = unit_cube();
  for (int t = 0; t < static_cast<int>(s.tags.size()); ++t)
    if (s.tags[t] == tag) return t;
  return -1;
}

Vec3 centroid(const FrontState& f, int face) {
  const Tri& v = f.face(face).v;
  return (f.x()[v[0]] + f.x()[v[1]] + f.x()[v[2]]) / 3.0;
}

}  // namespace

BOOST_AUTO_TEST_CASE(front_starts_as_the_reversed_surface) {
  const Surface& s = unit_cube();
  BOOST_REQUIRE_EQUAL(s.tris.rows(), 12);
  const FrontState f(s, 0.25);
  BOOST_CHECK_EQUAL(f.n_fixed(), 8);
  BOOST_CHECK_EQUAL(f.live_nodes(), 8);
  BOOST_REQUIRE_EQUAL(f.n_face_ids(), 12);
  const Vec3 mid(0.5, 0.5, 0.5);
  for (int t = 0; t < 12; ++t) {
    const Tri& v = f.face(t).v;
    BOOST_CHECK((v == Tri{s.tris(t, 0), s.tris(t, 2), s.tris(t, 1)}));
    BOOST_CHECK(f.is_input_face(v));
    // Into the domain: the cube's centre is on the positive side of every front face.
    BOOST_CHECK_GT(orient3d(f.x()[v[0]], f.x()[v[1]], f.x()[v[2]], mid), 0);
    BOOST_CHECK_EQUAL(f.find_face(v[0], v[1], v[2]), t);
    BOOST_CHECK_EQUAL(f.find_face(v[2], v[1], v[0]), t);  // either orientation
    BOOST_CHECK_EQUAL(f.tet_behind(t), -1);               // an input face has nothing behind it
  }
  BOOST_CHECK_EQUAL(f.pocket_of(0).size(), 12u);  // the closed cube is one pocket
  BOOST_CHECK(!f.queue_empty());
  for (int g = 0; g < 12; ++g) BOOST_CHECK_EQUAL(f.crossing_face(g), -1);
}

BOOST_AUTO_TEST_CASE(a_tet_opens_and_closes_faces) {
  FrontState f(unit_cube(), 0.25);
  const int base = face_of_tag(6);  // floor, z = 0
  const Tri v = f.face(base).v;
  const int apex = f.add_node({0.5, 0.5, 0.5});
  f.add_tet({v[0], v[1], v[2], apex});
  // The base closes, the three sides of the tet open: 12 - 1 + 3 live faces, appended.
  BOOST_CHECK(!f.face(base).alive);
  const std::vector<int> live = live_faces(f);
  BOOST_CHECK_EQUAL(live.size(), 14u);
  for (int g = 12; g < 15; ++g) {
    BOOST_REQUIRE(f.face(g).alive);
    BOOST_CHECK(!f.is_input_face(f.face(g).v));
    BOOST_CHECK_EQUAL(f.tet_behind(g), 0);
    // Each new face points away from the tet, into the unmeshed region.
    const Tri& w = f.face(g).v;
    const int opposite = v[0] + v[1] + v[2] + apex - w[0] - w[1] - w[2];
    BOOST_CHECK_LT(orient3d(f.x()[w[0]], f.x()[w[1]], f.x()[w[2]], f.x()[opposite]), 0);
  }
  BOOST_CHECK_EQUAL(f.tets_at(apex).size(), 1u);
  BOOST_CHECK_EQUAL(f.pocket_of(12).size(), 14u);
  // Removing it gives the input face back (under a new id) and leaves the apex orphaned.
  f.remove_tet(0);
  BOOST_CHECK_EQUAL(live_faces(f).size(), 12u);
  BOOST_CHECK_GE(f.find_face(v[0], v[1], v[2]), 0);
  BOOST_CHECK(f.tets_at(apex).empty());
  BOOST_CHECK_EQUAL(f.tets_removed(), 1);
  f.drop_orphans({apex, v[0]});
  BOOST_CHECK(!f.node_alive(apex));
  BOOST_CHECK(f.node_alive(v[0]));  // boundary nodes are never dropped
  BOOST_CHECK_EQUAL(f.live_nodes(), 8);
}

BOOST_AUTO_TEST_CASE(an_island_tet_is_removed) {
  FrontState f(unit_cube(), 0.25);
  // A tet floating inside the cube: all four faces on the front.
  const int a = f.add_node({0.4, 0.4, 0.4}), b = f.add_node({0.6, 0.4, 0.4}), c = f.add_node({0.5, 0.6, 0.4}),
            d = f.add_node({0.5, 0.5, 0.6});
  BOOST_REQUIRE_GT(orient3d(f.x()[a], f.x()[b], f.x()[c], f.x()[d]), 0);
  f.add_tet({a, b, c, d});
  BOOST_CHECK_EQUAL(live_faces(f).size(), 16u);
  std::vector<int> touched{a};
  f.remove_islands(touched);
  BOOST_CHECK(!f.tet_alive(0));
  BOOST_CHECK_EQUAL(live_faces(f).size(), 12u);
}

BOOST_AUTO_TEST_CASE(paranoid_front_stops_at_the_first_crossing) {
  // A tet hanging from the ceiling, then one standing on the floor whose apex is inside the
  // first: the second's new faces cross the first's.
  auto build = [](FrontState& f) {
    const int top = face_of_tag(7), bottom = face_of_tag(6);
    const Vec3 c = centroid(f, top);
    const Tri t = f.face(top).v, b = f.face(bottom).v;
    const int p = f.add_node({c.x(), c.y(), 0.5});
    f.add_tet({t[0], t[1], t[2], p});
    const int q = f.add_node({c.x(), c.y(), 0.9});
    f.add_tet({b[0], b[1], b[2], q});
  };
  FrontState plain(unit_cube(), 0.25);
  build(plain);  // not paranoid: nothing notices
  bool crossed = false;
  for (int g : live_faces(plain)) crossed = crossed || plain.crossing_face(g) >= 0;
  BOOST_CHECK(crossed);

  FrontState paranoid(unit_cube(), 0.25, true);
  try {
    build(paranoid);
    BOOST_FAIL("the paranoid front accepted a crossing");
  } catch (const del::Error& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_CHECK(e.code() == del::Exit::compute);  // an internal failure, not bad input
    BOOST_CHECK(std::string(e.what()).find("crosses itself") != std::string::npos);
    BOOST_CHECK(std::string(e.what()).find("nearest boundary tag") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(candidate_check_names_its_reasons) {
  FrontState f(unit_cube(), 0.25);
  CandidateCheck check(f);
  const int floor = face_of_tag(6);
  const Tri v = f.face(floor).v;
  const Vec3 c = centroid(f, floor);
  const double h = 0.5, clearance = 0.3;  // a new point keeps 0.15 from the front
  auto try_point = [&](const Vec3& p) {
    const int d = f.stage_point(p);
    const auto why = check.check(floor, {v[0], v[1], v[2], d}, true, h, clearance);
    f.unstage_point();
    return why;
  };
  BOOST_CHECK(!try_point({c.x(), c.y(), 0.5}));                             // into the middle
  BOOST_CHECK(try_point({c.x(), c.y(), -0.2}) == Reject::not_positive);     // below the floor
  BOOST_CHECK(try_point({c.x(), c.y(), 0.95}) == Reject::point_near_face);  // under the ceiling
  // Through the ceiling: its edges cross the ceiling's faces (or the ceiling's edges its
  // faces, by the order the faces are met).
  const auto through = try_point({c.x(), c.y(), 1.3});
  BOOST_CHECK(through == Reject::edge_crosses_front || through == Reject::front_crosses_face);
  BOOST_CHECK_EQUAL(f.x().size(), 8u);  // staged points leave nothing behind
  BOOST_CHECK_EQUAL(check.tally()[static_cast<int>(Reject::not_positive)], 1);
  BOOST_CHECK_EQUAL(check.tally()[static_cast<int>(Reject::point_near_face)], 1);
  long total = 0;
  for (long n : check.tally()) total += n;
  BOOST_CHECK_EQUAL(total, 3);
  check.reset_tally();
  total = 0;
  for (long n : check.tally()) total += n;
  BOOST_CHECK_EQUAL(total, 0);
  std::set<std::string> names;
  for (int k = 0; k < kRejectReasons; ++k) names.insert(reject_name(static_cast<Reject>(k)));
  BOOST_CHECK_EQUAL(names.size(), static_cast<std::size_t>(kRejectReasons));
  BOOST_CHECK(!names.count("?"));
}

BOOST_AUTO_TEST_CASE(pocket_fill_cones_the_convex_cube) {
  FrontState f(unit_cube(), 0.25);
  PocketFill fill(f);
  // The cone of the floor face to a point above the ceiling crosses the ceiling; to the
  // centre it crosses nothing and holds no node.
  const int floor = face_of_tag(6);
  const Vec3 c = centroid(f, floor);
  BOOST_CHECK_GE(fill.cone_crosses_front(floor, {c.x(), c.y(), 1.5}), 0);
  BOOST_CHECK_EQUAL(fill.cone_crosses_front(floor, {0.5, 0.5, 0.5}), -1);
  BOOST_CHECK_EQUAL(fill.cone_holds_node(f.face(floor).v, {0.5, 0.5, 0.5}), -1);
  BOOST_CHECK_EQUAL(f.x().size(), 8u);
  // The whole cube is one convex pocket: one view point, one cone per face.
  const auto stuck = fill.run();
  BOOST_CHECK(!stuck);
  BOOST_CHECK_EQUAL(fill.stats().filled, 1);
  BOOST_CHECK_EQUAL(fill.stats().tets, 12);
  BOOST_CHECK(live_faces(f).empty());
  BOOST_CHECK(f.queue_empty());
  double volume = 0;
  for (int t = 0; t < f.n_tet_ids(); ++t) {
    const Tet& k = f.tet(t);
    const double v = signed_tet_volume(f.x()[k[0]], f.x()[k[1]], f.x()[k[2]], f.x()[k[3]]);
    BOOST_CHECK_GT(v, 0.0);
    volume += v;
  }
  BOOST_CHECK_CLOSE_FRACTION(volume, 1.0, 1e-12);
}
