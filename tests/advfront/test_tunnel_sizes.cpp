// Tunnel mode at the named sizes of WINGS.md (slow: label validation, about a minute of CPU):
// coarse (about 8 k nodes) on the wingmesh coarse files and production (about 60 k) on the
// fine ones, FX-35 and F-Wing, with the checks of tunnel_check.hpp (contract, volume, topology,
// the quality goals of issue 3). F-Wing production is the case whose last pocket used to stay
// open (exit 1): it must close. The node ranges: FX-35 within 25 % of the WINGS.md counts;
// F-Wing's wing has 1.5x FX-35's triangles and a 1.44x larger semispan, so its bounds are
// those of FX-35 scaled by 1.5.
#include "tunnel_check.hpp"

BOOST_AUTO_TEST_CASE(fx35_coarse) { tunnel_check::check_wing("fx35-tdt", 0.832, "coarse", "coarse", 6000, 10000); }
BOOST_AUTO_TEST_CASE(fwing_coarse) { tunnel_check::check_wing("fwing-tdt", 1.2, "coarse", "coarse", 9000, 15000); }
BOOST_AUTO_TEST_CASE(fx35_production) {
  tunnel_check::check_wing("fx35-tdt", 0.832, "fine", "production", 45000, 75000);
}
BOOST_AUTO_TEST_CASE(fwing_production) {
  tunnel_check::check_wing("fwing-tdt", 1.2, "fine", "production", 67500, 112500);
}
