// The 13-point rule against exact integrals: integral over the unit triangle of x^p y^q is
// p! q! / (p + q + 2)! (e.g. Zienkiewicz and Taylor, The Finite Element Method, vol. 1,
// area-coordinate integration formula), for every p + q <= 7.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "libdel/coupling/dunavant.hpp"

using del::coupling::dunavant13;

namespace {
double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
}  // namespace

BOOST_AUTO_TEST_CASE(weights_sum_to_one_and_one_is_negative) {
  const auto& r = dunavant13();
  double sum = 0;
  int negative = 0;
  for (double w : r.weights) {
    sum += w;
    negative += w < 0;
  }
  // The tabulated weights carry 15 decimals: their sum is 1 to a few 1e-15.
  BOOST_TEST(std::abs(sum - 1) < 5e-15);
  BOOST_TEST(negative == 1);
  BOOST_TEST(r.weights[0] < 0);  // the centroid
  for (const auto& l : r.area_coords) {
    BOOST_TEST(std::abs(l[0] + l[1] + l[2] - 1) < 1e-15);
    for (double c : l) BOOST_TEST(c > 0);  // all points strictly inside
  }
}

BOOST_AUTO_TEST_CASE(integrates_every_monomial_up_to_degree_seven_exactly) {
  const auto& r = dunavant13();
  // Unit triangle (0,0), (1,0), (0,1): x = L2, y = L3, area 1/2.
  for (int p = 0; p <= 7; ++p)
    for (int q = 0; p + q <= 7; ++q) {
      double s = 0;
      for (int k = 0; k < 13; ++k)
        s += r.weights[static_cast<std::size_t>(k)] * std::pow(r.area_coords[static_cast<std::size_t>(k)][1], p) *
             std::pow(r.area_coords[static_cast<std::size_t>(k)][2], q);
      s *= 0.5;
      const double exact = factorial(p) * factorial(q) / factorial(p + q + 2);
      // Exact up to the 15-digit tabulation: relative error a few 1e-14 at most.
      BOOST_TEST(std::abs(s - exact) <= 5e-14 * exact, "x^" << p << " y^" << q << ": " << s << " vs " << exact);
    }
}

BOOST_AUTO_TEST_CASE(degree_eight_is_not_exact) {
  // A rule that is exact beyond its degree would mean the test above proves nothing about
  // the digits; degree 8 must show an O(1e-4) error.
  const auto& r = dunavant13();
  double s = 0;
  for (int k = 0; k < 13; ++k)
    s += r.weights[static_cast<std::size_t>(k)] * std::pow(r.area_coords[static_cast<std::size_t>(k)][1], 8);
  s *= 0.5;
  const double exact = factorial(8) / factorial(10);
  BOOST_TEST(std::abs(s - exact) > 1e-8 * exact);
}
