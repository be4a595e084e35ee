#include "libdel/coupling/dunavant.hpp"

namespace del::coupling {
namespace {

TriangleRule make_rule() {
  // Orbit generators (Dunavant 1985, Table I, degree 7).
  const double a1 = 0.260345966079038, w1 = 0.175615257433204;  // (a1, a1, 1 - 2 a1), x3
  const double a2 = 0.065130102902216, w2 = 0.053347235608839;  // (a2, a2, 1 - 2 a2), x3
  const double b1 = 0.048690315425316, b2 = 0.312865496004875;  // (b1, b2, 1 - b1 - b2), x6
  const double w3 = 0.077113760890257;
  const double w0 = -0.149570044467670;  // centroid, negative
  TriangleRule r{};
  int k = 0;
  auto add = [&](double l1, double l2, double w) {
    r.area_coords[static_cast<std::size_t>(k)] = {l1, l2, 1 - l1 - l2};
    r.weights[static_cast<std::size_t>(k)] = w;
    ++k;
  };
  add(1.0 / 3, 1.0 / 3, w0);
  for (const auto& [a, w] : {std::pair{a1, w1}, std::pair{a2, w2}}) {
    const double c = 1 - 2 * a;
    add(a, a, w);
    add(a, c, w);
    add(c, a, w);
  }
  const double b3 = 1 - b1 - b2;
  add(b1, b2, w3);
  add(b2, b1, w3);
  add(b1, b3, w3);
  add(b3, b1, w3);
  add(b2, b3, w3);
  add(b3, b2, w3);
  return r;
}

}  // namespace

const TriangleRule& dunavant13() {
  static const TriangleRule rule = make_rule();  // immutable after first use
  return rule;
}

}  // namespace del::coupling
