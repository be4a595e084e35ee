// The cantilever square plate on converged meshes (docs/verification.md Structure 3): the first five
// frequency parameters within 1 % of the converged thin-plate values at 32 x 32 cells, errors
// falling with refinement (until below the reference's last digit), labels 1B, 1T, 2B, 1C, 2T.
#include <boost/test/unit_test.hpp>

#include "leissa.hpp"

BOOST_AUTO_TEST_CASE(leissa_cantilever_square_plate_converged) {
  const auto rows = leissa::run({8, 16, 24, 32});
  for (std::size_t i = 0; i < leissa::reference.size(); ++i) {
    BOOST_TEST_CONTEXT("mode " << i + 1 << " (" << leissa::labels[i] << ")") {
      BOOST_TEST(std::abs(rows.back().error[i]) < 0.01);
      for (std::size_t r = 1; r < rows.size(); ++r)
        BOOST_TEST(leissa::converging(rows[r - 1].error[i], rows[r].error[i], i));
      for (const auto& row : rows) BOOST_TEST(row.label[i] == leissa::labels[i]);
    }
  }
}
